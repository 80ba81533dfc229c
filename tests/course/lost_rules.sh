# Sourced by rules_test.sh and python_grade_test.sh: the check of one deliberately wrong version's
# grading report. Needs fail() from the caller.
# expect_lost VERSION RC REPORT RULE...: RC must be 1 (below full marks) and REPORT must show 0
# points for every RULE.
expect_lost() {
  local version=$1 rc=$2 report=$3 rule
  shift 3
  echo "$version: $(grep '^SCORE' "$report")"
  [ "$rc" -eq 1 ] || { cat "$report"; fail "$version should score below full marks (exit 1), got exit $rc"; }
  for rule in "$@"; do
    grep -qE "^ +0/[0-9]+ +$rule:" "$report" || { cat "$report"; fail "$version should lose the points of rule $rule"; }
  done
}
