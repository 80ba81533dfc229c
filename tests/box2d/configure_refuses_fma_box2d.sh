#!/usr/bin/env bash
# Configuring erl2d against a Box2D that contains fused multiply-adds must fail with the
# explanation and the way out (cmake/Box2DFmaCheck.cmake); ERL2D_ALLOW_FMA_BOX2D=ON configures
# and marks the fingerprint; the scan is cached by path, size and mtime.
# The "Box2D" is a stand-in: a shared library named libbox2d.so.2.4.1 behind a box2dConfig.cmake,
# so that the configure stops at the check after a second or two. It is
#   x86-64:  one a*b+c compiled with -mfma -ffp-contract=fast (what an x86-64-v3 distribution does);
#   aarch64: Debian's own arm64 libbox2d.so.2.4.1 when present (ERL2D_ARM64_BOX2D, or where
#            `tools/install-deps --arm64` puts it), else one a*b+c from aarch64-linux-gnu-g++, else
#            skipped with a note.
# Usage: configure_refuses_fma_box2d.sh SOURCE_DIR. Exit 0 pass, 1 fail, 3 nothing could be tested.
set -u
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
tested=0
cache=${XDG_CACHE_HOME:-$HOME/.cache}/erl2d
arm64_lib=${ERL2D_ARM64_BOX2D:-$cache/libbox2d2-arm64/usr/lib/aarch64-linux-gnu/libbox2d.so.2.4.1}
printf 'float b2_fused(float a, float b, float c) { return a * b + c; }\n' >"$tmp/fused.cpp"

fake_box2d() {  # fake_box2d DIR LIBRARY: a box2d 2.4.1 package whose library is LIBRARY
  mkdir -p "$1"
  cat >"$1/box2dConfig.cmake" <<EOF
add_library(box2d::box2d SHARED IMPORTED)
set_target_properties(box2d::box2d PROPERTIES IMPORTED_LOCATION "$2")
EOF
  cat >"$1/box2dConfigVersion.cmake" <<'EOF'
set(PACKAGE_VERSION 2.4.1)
set(PACKAGE_VERSION_COMPATIBLE TRUE)
set(PACKAGE_VERSION_EXACT TRUE)
EOF
}
configure() {  # configure BUILD_DIR PACKAGE_DIR [cmake args]: sets out, rc
  local b=$1 p=$2; shift 2
  out=$(cmake -S "$src" -B "$b" -DERL2D_BUILD_TESTS=OFF -Dbox2d_DIR="$p" "$@" 2>&1)
  rc=$?
}
expect() {  # expect LABEL PATTERN: the last output holds PATTERN (grep -E; CMake's line wrapping undone)
  if tr '\n' ' ' <<<"$out" | tr -s ' ' | grep -qE -e "$2"; then
    echo "ok: $1"
  else
    echo "FAIL: $1: no '$2' in the configure output (rc $rc):"
    sed 's/^/    /' <<<"$out" | tail -n 30
    status=1
  fi
}
refuses() {  # refuses LABEL LIBRARY MNEMONIC: configuring against LIBRARY fails, naming MNEMONIC
  local label=$1 lib=$2 mnemonic=$3 b="$tmp/b-$1"
  fake_box2d "$tmp/pkg-$label" "$lib"
  configure "$b" "$tmp/pkg-$label"
  tested=1
  if [ $rc -eq 0 ]; then
    echo "FAIL: $label: configure against $lib succeeded"
    status=1
    return
  fi
  expect "$label refused" "contains [0-9]+ fused multiply-add \(FMA\)"
  expect "$label names the instruction" "[0-9]+ $mnemonic"
  expect "$label says why" "rounds twice"
  expect "$label names the option" "-DERL2D_BOX2D_FROM_SOURCE=ON"
  tr '\n' ' ' <<<"$out" | tr -s ' ' | grep -m1 -oE -e "library [^ ]+ contains [0-9]+ fused multiply-add[^;]*" | sed 's/^/    /'
  # Reconfiguring the same library takes the cached count; a changed mtime scans again.
  configure "$b" "$tmp/pkg-$label"
  expect "$label: a reconfigure uses the cached scan" "result cached"
  cp -p "$lib" "$tmp/lib-$label.so" && touch -d '2001-02-03' "$tmp/lib-$label.so"
  fake_box2d "$tmp/pkg-$label" "$tmp/lib-$label.so"
  configure "$b" "$tmp/pkg-$label"
  if grep -q "result cached" <<<"$out"; then
    echo "FAIL: $label: another library (path, mtime) reused the cached scan"
    status=1
  else
    expect "$label: another file is scanned again" "contains [0-9]+ fused multiply-add"
  fi
}

# x86-64: a*b+c compiled with FMA.
mkdir -p "$tmp/x86"
if c++ -O2 -mfma -ffp-contract=fast -shared -fPIC "$tmp/fused.cpp" -o "$tmp/x86/libbox2d.so.2.4.1" 2>/dev/null; then
  refuses x86-64 "$tmp/x86/libbox2d.so.2.4.1" "vfmadd[0-9]+ss"
  # The escape hatch configures, warns, and marks the build's fingerprint.
  configure "$tmp/b-allow" "$tmp/pkg-x86-64" -DERL2D_ALLOW_FMA_BOX2D=ON
  if [ $rc -ne 0 ]; then
    echo "FAIL: ERL2D_ALLOW_FMA_BOX2D=ON did not configure (rc $rc):"; tail -n 20 <<<"$out"; status=1
  else
    expect "ERL2D_ALLOW_FMA_BOX2D=ON warns" "NOT reproducible"
    if grep -q 'kFlags = ".* box2d-fma"' "$tmp/b-allow/generated/core/build_info.h"; then
      echo "ok: ERL2D_ALLOW_FMA_BOX2D=ON marks the build fingerprint (box2d-fma)"
    else
      echo "FAIL: the fingerprint of an allowed FMA Box2D lacks box2d-fma"; status=1
    fi
  fi
else
  echo "note: this compiler cannot build an x86-64 FMA sample (-mfma): x86-64 part skipped"
fi

# aarch64: Debian's arm64 library, or a compiled sample; read by binutils-aarch64-linux-gnu's
# objdump, LLVM's, or the host's on an aarch64 machine.
if ! command -v aarch64-linux-gnu-objdump >/dev/null && ! command -v llvm-objdump >/dev/null &&
   [ "$(uname -m)" != aarch64 ]; then
  echo "note: no disassembler for aarch64 (binutils-aarch64-linux-gnu): aarch64 part skipped"
elif [ -f "$arm64_lib" ]; then
  refuses debian-arm64 "$arm64_lib" "fmadd"
elif command -v aarch64-linux-gnu-g++ >/dev/null; then
  mkdir -p "$tmp/a64"
  aarch64-linux-gnu-g++ -O2 -ffp-contract=fast -shared -fPIC "$tmp/fused.cpp" -o "$tmp/a64/libbox2d.so.2.4.1"
  refuses aarch64 "$tmp/a64/libbox2d.so.2.4.1" "fmadd"
else
  echo "note: no arm64 libbox2d ($arm64_lib; tools/install-deps --arm64 fetches it) and no aarch64-linux-gnu-g++: aarch64 part skipped"
fi

if [ $tested -eq 0 ]; then
  echo "note: no FMA sample could be made here: skipped"
  exit 3
fi
exit $status
