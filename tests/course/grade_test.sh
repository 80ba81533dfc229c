#!/usr/bin/env bash
# ctest: tools/grade reports the student's stub as a first difference and below full marks
# (exit 1) and gives the solution (the project's own erl2d) full marks (exit 0), on a
# 3-generation prefix of the golden and the rules file.
# Usage: grade_test.sh SOURCE_DIR STUB_ERL2D SOLUTION_ERL2D WORK_DIR
set -uo pipefail
src=$1 stub=$2 solution=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$src/tools/grade" --erl2d "$stub" --generations 3 --threads 2 --out "$work/stub" >"$work/stub.txt" 2>&1
rc=$?
cat "$work/stub.txt"
[ $rc -eq 1 ] || { echo "grade_test: the stub should fail grading with exit 1, got $rc"; exit 1; }
grep -q "FAIL: first difference in generation 1" "$work/stub.txt" ||
  { echo "grade_test: no first-divergence message for the stub"; exit 1; }
grep -q "^SCORE: [0-9]*/100 (the trial compared on a prefix" "$work/stub.txt" ||
  { echo "grade_test: no score line for the stub"; exit 1; }
"$src/tools/grade" --erl2d "$solution" --generations 3 --threads 2 --out "$work/solution" >"$work/solution.txt" 2>&1
rc=$?
cat "$work/solution.txt"
[ $rc -eq 0 ] || { echo "grade_test: the solution should pass grading, got exit $rc"; exit 1; }
grep -q "^PASS: generations 0-2" "$work/solution.txt" || { echo "grade_test: no PASS line for the solution"; exit 1; }
grep -q "^SCORE: 100/100, full marks" "$work/solution.txt" || { echo "grade_test: no full marks for the solution"; exit 1; }
echo "grade_test: ok"
