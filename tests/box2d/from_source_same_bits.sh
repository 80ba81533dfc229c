#!/usr/bin/env bash
# Box2D built from Debian's source with erl2d's flags (-DERL2D_BOX2D_FROM_SOURCE=ON) and Debian's
# binary libbox2d give the same bits. One erl2d executable of a from-source build runs twice: with
# its own libbox2d.so.2 (the build's RUNPATH) and with Debian's (LD_LIBRARY_PATH, which the dynamic
# linker searches before RUNPATH; both libraries have soname libbox2d.so.2 and the same exports).
# Each run: the two pinned `erl2d simulate` hashes (random seed 7, sine seed 1), the layer goldens
# (`erl2d golden golden`: physics, train, PPO update, ...) and both smoke configs (trials 0-1)
# verified against golden/trial-smoke-*.csv. The goldens were made with Debian's binary.
# Usage: from_source_same_bits.sh SOURCE_DIR ERL2D DEBIAN_LIBDIR. Exit 0 pass, 1 fail, 3 skipped
# (Debian's libbox2d.so.2 absent: the from-source run is still checked against the goldens).
set -u
src=$1 erl2d=$2 debian_libdir=$3
cd "$src" || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
box2d_of() {  # the libbox2d.so.2 a run with this environment loads
  env "$@" ldd "$erl2d" | awk '$1 == "libbox2d.so.2" { print $3 }'
}
check() {  # check NAME ENV...: every check of one Box2D; prints lines "NAME: what: result"
  local name=$1; shift
  local lib hash out
  lib=$(box2d_of "$@")
  echo "$name: libbox2d.so.2 => ${lib:-not found}"
  for case in "random 7" "sine 1"; do
    out=$(env "$@" "$erl2d" simulate morphologies/antwalker.xml --steps 3000 --actions ${case% *} --seed ${case#* } --json 2>&1)
    hash=$(grep -oE '"hash": *"[0-9a-f]{16}"' <<<"$out" | grep -oE '[0-9a-f]{16}')
    echo "$name: simulate ${case% *} seed ${case#* }: ${hash:-error: $out}"
  done
  out=$(env "$@" "$erl2d" golden golden 2>&1); echo "$name: layer goldens: rc $? $(tail -n1 <<<"$out")"
  for pair in smoke:smoke-erl smoke-rl-only:smoke-rl-only; do
    rm -rf "$tmp/run"
    if ! out=$(env "$@" "$erl2d" run "configs/${pair%%:*}.toml" --trials 0-1 --threads 2 --out "$tmp/run" 2>&1); then
      echo "$name: ${pair##*:}: run failed: $(tail -n1 <<<"$out")"
      continue
    fi
    out=$(env "$@" "$erl2d" verify "$tmp/run" --golden "golden/trial-${pair##*:}.csv" 2>&1)
    echo "$name: ${pair##*:} trials 0-1: rc $? $(grep -m1 -E 'identical|DIVERGES' <<<"$out")"
  done
}
own=$(box2d_of)
case $own in
  "$debian_libdir"/*|"") echo "FAIL: $erl2d does not load a from-source libbox2d.so.2 (ldd: '${own:-none}')"; exit 1 ;;
esac
check from-source >"$tmp/own.txt"
cat "$tmp/own.txt"
# Against the goldens (Debian's bits): the pinned hashes, every layer and both smoke trials.
grep -q "simulate random seed 7: df53cf08d1829bab" "$tmp/own.txt" || { echo "FAIL: from-source: the random-7 hash is not df53cf08d1829bab"; status=1; }
grep -q "layer goldens: rc 0 " "$tmp/own.txt" || { echo "FAIL: from-source: the layer goldens differ"; status=1; }
[ "$(grep -c "trials 0-1: rc 0 " "$tmp/own.txt")" = 2 ] || { echo "FAIL: from-source: a smoke trial differs from its golden"; status=1; }
if [ ! -e "$debian_libdir/libbox2d.so.2" ]; then
  echo "note: Debian's $debian_libdir/libbox2d.so.2 is absent (libbox2d2): the side-by-side run is skipped"
  [ $status -eq 0 ] && exit 3
  exit $status
fi
check debian LD_LIBRARY_PATH="$debian_libdir" >"$tmp/debian.txt"
cat "$tmp/debian.txt"
grep -q "libbox2d.so.2 => $debian_libdir/" "$tmp/debian.txt" || { echo "FAIL: the LD_LIBRARY_PATH run did not load Debian's library"; status=1; }
# The same lines, library path aside: the same hashes, the same verdicts.
if ! diff <(sed 1d "$tmp/own.txt" | cut -d: -f2-) <(sed 1d "$tmp/debian.txt" | cut -d: -f2-) >"$tmp/diff"; then
  echo "FAIL: the from-source and Debian Box2D give different results:"; cat "$tmp/diff"; status=1
else
  echo "ok: from-source Box2D and Debian's libbox2d give the same bits (hashes, layer goldens, smoke trials)"
fi
exit $status
