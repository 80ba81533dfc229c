#!/usr/bin/env bash
# Configuring with ISA or fast-math flags must fail with erl2d's explanation (cmake/Determinism.cmake).
set -u
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
for flags in "-O2 -march=native" "-march=x86-64 -mfma" "-O2 -mavx2" "-ffast-math"; do
  out=$(cmake -S "$src" -B "$tmp/b" -DERL2D_BUILD_TESTS=OFF "-DCMAKE_CXX_FLAGS=$flags" 2>&1)
  rc=$?
  rm -rf "$tmp/b"
  if [ $rc -eq 0 ] || ! grep -q "erl2d: the compile flags contain" <<<"$out"; then
    echo "FAIL: configure with CMAKE_CXX_FLAGS='$flags' did not refuse (rc $rc)"
    status=1
  else
    echo "ok: '$flags' refused: $(grep -o "contain '[^']*'" <<<"$out" | head -n1)"
  fi
done
exit $status
