#!/usr/bin/env bash
# The aarch64 cross build under qemu-aarch64 against the x86-64 goldens (issue 21; docs/building.md):
# `tools/cross-check --arch aarch64` on one emulated CPU (cortex-a53) with 1 and 2 threads: the layer
# goldens and both smoke configs' trials 0-1. Identical bits are the promise; a line that differs
# names its first divergence (docs/goldens.md says what is known to differ and why).
# Usage: qemu_goldens.sh SOURCE_DIR ARM64_BUILD. Exit 0 identical, 1 a divergence or failure,
# 3 skipped (no qemu-aarch64, or no aarch64 build: the note says how to make one).
set -u
src=$1 arm_build=$2
cd "$src" || exit 1
command -v qemu-aarch64 >/dev/null || { echo "note: qemu-aarch64 missing (tools/install-deps installs qemu-user): skipped"; exit 3; }
if [ ! -f "$arm_build/CMakeCache.txt" ]; then
  echo "note: no aarch64 build in $arm_build: skipped. Make one (tools/install-deps --arm64, then"
  echo "      cmake -S . -B $arm_build -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake -DERL2D_BOX2D_FROM_SOURCE=ON"
  echo "      -DERL2D_BUILD_TESTS=OFF -DERL2D_MPI=OFF -DERL2D_PYTHON=OFF -DERL2D_CAIRO=OFF -DERL2D_SERVE=OFF; docs/building.md)"
  exit 3
fi
ARM64_BUILD=$arm_build ARM64_MACHINES=${ARM64_MACHINES:-a53} ARM64_THREADS=${ARM64_THREADS:-1 2} \
  tools/cross-check --arch aarch64
