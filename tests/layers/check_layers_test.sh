#!/usr/bin/env bash
# tools/check-layers passes on the tree, and fails naming FILE:LINE when an upward include (morph
# including exp), an include of a module not linked (viz including rl) or a library outside its
# module (evo including Box2D) is added to a copy of it.
# Usage: check_layers_test.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
src=$1 scratch=$2
check="$src/tools/check-layers"
"$check" "$src"

rm -rf "$scratch" && mkdir -p "$scratch/docs"
cp -r "$src/src" "$scratch/src"
cp "$src/docs/architecture.md" "$scratch/docs/"
"$check" "$scratch" >/dev/null  # the copy passes as it is

expect_failure() {  # FILE LINE_TEXT WHAT
  local file=$1 text=$2 what=$3
  cp "$scratch/$file" "$scratch/$file.orig"
  printf '%s\n' "$text" >>"$scratch/$file"
  local line; line=$(wc -l <"$scratch/$file")
  set +e
  out=$("$check" "$scratch" 2>&1)
  rc=$?
  set -e
  mv "$scratch/$file.orig" "$scratch/$file"
  if [ "$rc" -ne 1 ] || ! grep -qF "$file:$line: " <<<"$out" || ! grep -qF "$what" <<<"$out"; then
    echo "FAIL: adding '$text' to $file gave exit $rc and:"; echo "$out"; exit 1
  fi
  echo "ok: '$text' in $file: $(grep -F "$file:$line: " <<<"$out")"
}
expect_failure src/morph/morphology.cpp '#include "exp/config.h"' "morph may not use exp"
expect_failure src/viz/body_svg.h '#include "rl/ppo_learner.h"' "viz may not use rl"
expect_failure src/evo/generation.cpp '#include <box2d/box2d.h>' "evo may not use box2d"
"$check" "$scratch" >/dev/null  # and passes again once they are gone
rm -rf "$scratch"
