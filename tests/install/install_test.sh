#!/usr/bin/env bash
# The installed erl2d (cmake/Install.cmake), from a temporary prefix and other folders than the
# checkout: the installed erl2d prints the checkout erl2d's baseline hash; a consumer built with
# find_package(erl2d CONFIG), and one built with pkg-config, print the same hash; the installed
# smoke config runs from another folder and verifies against the installed golden; the installed
# layer goldens check from another folder; the installed Python module prints the hash too. About 40 s on two cores (two small compiles).
#   install_test.sh SOURCE_DIR BUILD_DIR CHECKOUT_ERL2D WORK_DIR
set -euo pipefail
src=$1 build=$2 erl2d=$3 work=$4
rm -rf "$work"
mkdir -p "$work/elsewhere"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
cd "$work/elsewhere"  # nothing below may depend on the checkout being the current folder

hash_of() { sed -n 's/.*"hash": *"\([0-9a-f]*\)".*/\1/p'; }
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }

expected=$("$erl2d" simulate "$src/morphologies/antwalker.xml" --steps 3000 --actions random --seed 7 --json | hash_of)
[ -n "$expected" ] || fail "no hash from $erl2d simulate"
echo "checkout erl2d simulate:  $expected"

body="$prefix/share/erl2d/morphologies/antwalker.xml"
got=$("$prefix/bin/erl2d" simulate "$body" --steps 3000 --actions random --seed 7 --json | hash_of)
echo "installed erl2d simulate: $got"
[ "$got" = "$expected" ] || fail "installed erl2d prints $got, the checkout's erl2d $expected"

# find_package(erl2d CONFIG)
cmake -S "$src/tests/install/consumer" -B "$work/consumer-cmake" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/consumer-cmake" >/dev/null
got=$("$work/consumer-cmake/erl2d_consumer" "$body")
echo "find_package consumer:    $got"
[ "$got" = "$expected" ] || fail "the find_package(erl2d) consumer prints $got, erl2d simulate $expected"

# pkg-config
flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs erl2d)
# shellcheck disable=SC2086
c++ -std=c++20 -O2 "$src/tests/install/consumer/main.cpp" -o "$work/erl2d_consumer_pc" $flags
got=$("$work/erl2d_consumer_pc" "$body")
echo "pkg-config consumer:      $got"
[ "$got" = "$expected" ] || fail "the pkg-config consumer prints $got, erl2d simulate $expected"

# The installed Python module (when the build has it), from this other folder.
for pydir in "$prefix"/lib/python3*/dist-packages; do
  [ -d "$pydir/erl2d" ] || continue
  got=$(PYTHONPATH="$pydir" /usr/bin/python3 -c "import erl2d; print(erl2d.simulate('$body', steps=3000, actions='random', seed=7)['hash'])")
  echo "installed Python module:  $got"
  [ "$got" = "$expected" ] || fail "the installed Python module prints $got, erl2d simulate $expected"
done

# The installed configs and goldens, from this other folder.
"$prefix/bin/erl2d" run "$prefix/share/erl2d/configs/smoke.toml" --trials 0-1 --threads 2 --out "$work/run" >/dev/null
"$prefix/bin/erl2d" verify "$work/run" --golden "$prefix/share/erl2d/golden/trial-smoke-erl.csv"
"$prefix/bin/erl2d" golden "$prefix/share/erl2d/golden" --layer physics
echo "install_test: OK"
