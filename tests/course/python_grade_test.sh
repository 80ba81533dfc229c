#!/usr/bin/env bash
# ctest: the course's Python track (docs/course/python.md) through tools/grade --python, graded by
# the C++ grader with the C++ track's goldens. The student's stub scores below full marks (exit 1)
# with a first-divergence message; the reference solution (reference_tournament.py) scores
# 100/100 (exit 0), on a 3-generation prefix of the golden each; every deliberately wrong Python
# version (wrong_tournament.py) loses the points of the rule it breaks (rules only).
# Usage: python_grade_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -uo pipefail
src=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export ERL2D_GRADE_BUILD_DIR=$build  # this build's module; tools/grade builds nothing
fail() { echo "python_grade_test: $*"; exit 1; }
. "$(dirname "$0")/lost_rules.sh"
grade() { "$src/tools/grade" --python "$@"; }

grade "$src/docs/course/python/tournament.py" --generations 3 --threads 2 --out "$work/stub" >"$work/stub.txt" 2>&1
rc=$?
cat "$work/stub.txt"
[ $rc -eq 1 ] || fail "the stub should fail grading with exit 1, got $rc"
grep -q "FAIL: first difference in generation 1" "$work/stub.txt" || fail "no first-divergence message for the stub"
grep -q "^SCORE: [0-9]*/100 (the trial compared on a prefix" "$work/stub.txt" || fail "no score line for the stub"

grade "$src/tests/course/reference_tournament.py" --generations 3 --threads 2 --out "$work/reference" \
  >"$work/reference.txt" 2>&1
rc=$?
cat "$work/reference.txt"
[ $rc -eq 0 ] || fail "the reference should pass grading, got exit $rc"
grep -q "^PASS: generations 0-2" "$work/reference.txt" || fail "no PASS line for the reference"
grep -q "^SCORE: 100/100, full marks" "$work/reference.txt" || fail "no full marks for the reference"

ERL2D_WRONG_TOURNAMENT=none grade "$src/tests/course/wrong_tournament.py" --rules-only >"$work/none.txt" 2>&1 ||
  { cat "$work/none.txt"; fail "the wrong-versions file without a mistake should get full marks"; }
grep -q "^SCORE: 60/60, full marks" "$work/none.txt" || { cat "$work/none.txt"; fail "no 60/60 without a mistake"; }
# version: the rules that must lose points
while read -r version lost; do
  ERL2D_WRONG_TOURNAMENT=$version grade "$src/tests/course/wrong_tournament.py" --rules-only >"$work/$version.txt" 2>&1
  rc=$?
  # shellcheck disable=SC2086 # $lost: the rule names, one word each
  expect_lost "$version" $rc "$work/$version.txt" $lost
done <<'VERSIONS'
older-wins tie-age
nan-gt nan
without-replacement replacement
swap-pop removal
size-2 size
unsorted sorted
nan-as-inf nan
constant size fitness replacement removal tie-age tie-index nan
ties-by-id tie-index
VERSIONS

# Usage errors: exit 2.
grade "$work/no-such-file.py" --rules-only >"$work/usage.txt" 2>&1; rc=$?
[ $rc -eq 2 ] || { cat "$work/usage.txt"; fail "a missing FILE.py should give exit 2, got $rc"; }
grade "$src/tests/course/reference_tournament.py" --generations x >"$work/usage.txt" 2>&1; rc=$?
[ $rc -eq 2 ] || { cat "$work/usage.txt"; fail "--generations x should give exit 2, got $rc"; }
echo "python_grade_test: ok"
