#!/usr/bin/env bash
# The student kit, used as a student would (ctest -L student-kit: about 20 minutes on 2 cores, so
# not part of tools/run-tests' default run; docs/course/instructor/README.md). Makes a kit, runs
# its tools/run-tests with the placeholder (must pass), puts a correct solution in (the
# project's own file), runs its tools/run-tests again (must pass) and its tools/grade (must give
# 100/100, exit 0).
# Usage: kit_full_check.sh SOURCE_DIR WORK_DIR
set -uo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "kit_full_check: $*"; exit 1; }
git -C "$src" rev-parse --git-dir >/dev/null 2>&1 ||
  { echo "kit_full_check: skipped: $src is not a git checkout (the kit is made from its tracked files)"; exit 3; }
"$src/tools/make-student-kit" "$work/kit" >/dev/null || fail "make-student-kit failed"
cd "$work/kit" || fail "no kit"
# The project's ccache, if any, serves the kit's build too (same sources, other folder).
export CCACHE_BASEDIR=$work
s=$(date +%s)
tools/run-tests >"$work/stub-tests.txt" 2>&1 || { tail -n 40 "$work/stub-tests.txt"; fail "the kit's tools/run-tests fails with the placeholder"; }
echo "kit_full_check: tools/run-tests with the placeholder: passed in $(( $(date +%s) - s )) s"
cp "$src/src/evo/plugins/tournament_selection.cpp" src/evo/plugins/tournament_selection.cpp
s=$(date +%s)
tools/run-tests >"$work/solution-tests.txt" 2>&1 || { tail -n 40 "$work/solution-tests.txt"; fail "the kit's tools/run-tests fails with a correct solution"; }
echo "kit_full_check: tools/run-tests with a correct solution: passed in $(( $(date +%s) - s )) s"
tools/grade >"$work/grade.txt" 2>&1; rc=$?
tail -n 3 "$work/grade.txt"
[ $rc -eq 0 ] && grep -q '^SCORE: 100/100' "$work/grade.txt" || fail "tools/grade should give 100/100 with a correct solution (exit $rc)"
echo "kit_full_check: ok"
