#!/usr/bin/env bash
# ctest: rule-level grading of the tournament selection. The solution (the project's erl2d) gets
# full marks on the rules file and writes it back unchanged; every deliberately wrong version scores below full
# marks (exit 1) and loses the points of the rule it breaks, named in the report.
# Usage: rules_test.sh SOURCE_DIR SOLUTION_ERL2D WRONG_ERL2D WORK_DIR
set -uo pipefail
src=$1 solution=$2 wrong=$3 work=$4
rules=$src/docs/course/rules/tournament.csv
rm -rf "$work" && mkdir -p "$work"
fail() { echo "rules_test: $*"; exit 1; }
. "$(dirname "$0")/lost_rules.sh"
"$solution" grade --rules "$rules" >"$work/solution.txt" 2>&1; rc=$?
cat "$work/solution.txt"
[ $rc -eq 0 ] || fail "the solution should get full marks on the rules, got exit $rc"
grep -q "^SCORE: 60/60, full marks" "$work/solution.txt" || fail "no full-marks line for the solution"
# The rules file is what the solution writes (the note line aside).
"$solution" grade --write-rules "$work/rewritten.csv" --note x >/dev/null || fail "--write-rules failed"
diff <(tail -n +2 "$rules") <(tail -n +2 "$work/rewritten.csv") >/dev/null || fail "$rules differs from what the solution writes"
ERL2D_WRONG_TOURNAMENT=none "$wrong" grade --rules "$rules" >"$work/none.txt" 2>&1 || { cat "$work/none.txt"; fail "the wrong-versions binary without a mistake should get full marks"; }
# version: the rules that must lose points
while read -r version lost; do
  ERL2D_WRONG_TOURNAMENT=$version "$wrong" grade --rules "$rules" >"$work/$version.txt" 2>&1; rc=$?
  # shellcheck disable=SC2086 # $lost: the rule names, one word each
  expect_lost "$version" $rc "$work/$version.txt" $lost
done <<'VERSIONS'
older-wins tie-age
nan-gt nan
without-replacement replacement
swap-pop removal
size-2 size
unsorted sorted
half-down count
first-drawn tie-index
age-first fitness
extra-draw size
ids fitness removal
throws count size fitness replacement removal tie-age tie-index nan sorted
nan-as-inf nan
constant size fitness replacement removal tie-age tie-index nan
ties-by-id tie-index
VERSIONS
# A crash in the student's code: tools/grade says so in words (exit 1), for the rules and the trial.
for mode in --rules-only --generations; do
  extra=(); [ $mode = --generations ] && extra=(2 --out "$work/crash-run")
  # handle_segv=0: a sanitizer build (tools/run-tests' second pass) would catch the signal and
  # exit 1 itself; the test is of what a student's plain build does.
  ERL2D_WRONG_TOURNAMENT=crash ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}handle_segv=0" \
    "$src/tools/grade" --erl2d "$wrong" $mode "${extra[@]}" >"$work/crash.txt" 2>&1; rc=$?
  [ $rc -eq 1 ] && grep -q "^FAIL: erl2d crashed (signal 11)" "$work/crash.txt" ||
    { cat "$work/crash.txt"; fail "a crash in survivors() ($mode) should give exit 1 and the crash message, got exit $rc"; }
done
# A run that fails in the trial: the rules part is still graded and shown rule by rule, then the failure.
ERL2D_WRONG_TOURNAMENT=throws "$src/tools/grade" --erl2d "$wrong" --generations 2 --out "$work/throws-run" >"$work/throws-run.txt" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -qE '^ +0/8 +count:' "$work/throws-run.txt" && grep -qE '^ +0/6 +sorted:' "$work/throws-run.txt" &&
  grep -q "^FAIL: the run stopped with an error" "$work/throws-run.txt" ||
  { cat "$work/throws-run.txt"; fail "a run that fails should still show the rules' scores, then FAIL (exit 1), got exit $rc"; }
# Bad rules files: exit 2 with the file and line named.
printf '# x\nrule,case,seed,ids,ages,fitness,survivors,next_u64\ncount,c,1,1 2,0 0,1.5 x,0,5\n' >"$work/bad.csv"
"$solution" grade --rules "$work/bad.csv" >"$work/bad.txt" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "bad.csv:3:" "$work/bad.txt" || { cat "$work/bad.txt"; fail "a malformed rules file should give exit 2 naming bad.csv:3"; }
echo "rules_test: ok"
