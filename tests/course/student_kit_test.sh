#!/usr/bin/env bash
# ctest: tools/make-student-kit writes a kit with no solution in it: no instructor folder, the
# placeholder in the solution's place, the goldens byte for byte, one git commit, and a project
# that configures without tests/course/ (the kit's build and tests: kit_full_check.sh).
# Usage: student_kit_test.sh SOURCE_DIR WORK_DIR
set -uo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "student_kit_test: $*"; exit 1; }
# The kit is made from the project's tracked files, so it needs a git checkout. A copy without
# .git (a `git archive` tarball, as a fresh-machine check unpacks) gets the tool's clear refusal
# (exit 1, naming the reason), and the rest of this test is skipped (exit 3) instead of failing.
if ! git -C "$src" rev-parse --git-dir >/dev/null 2>&1; then
  "$src/tools/make-student-kit" "$work/kit" >"$work/no-git.txt" 2>&1; rc=$?
  [ $rc -eq 1 ] && grep -q "is not a git checkout" "$work/no-git.txt" ||
    { cat "$work/no-git.txt"; fail "outside a git checkout make-student-kit should refuse with exit 1 and say why"; }
  echo "student_kit_test: skipped: $src is not a git checkout (make-student-kit refuses it, as it should)"
  exit 3
fi
"$src/tools/make-student-kit" "$work/kit" || fail "make-student-kit failed"
kit=$work/kit
for gone in tests/course docs/course/instructor docs/course/student-kit tools/make-student-kit; do
  [ ! -e "$kit/$gone" ] || fail "the kit holds $gone (instructor side)"
done
cmp -s "$kit/src/evo/plugins/tournament_selection.cpp" "$src/docs/course/student-kit/src/evo/plugins/tournament_selection.cpp" ||
  fail "the kit's src/evo/plugins/tournament_selection.cpp is not the placeholder"
# No file of the kit holds the solution's winner rule (the line that makes it a tournament).
solution_line=$(grep -F 'winner_pos = pos;' "$src/src/evo/plugins/tournament_selection.cpp") ||
  fail "the marker line is gone from the solution; update this test"
if grep -rlF --exclude-dir=.git -- "$(echo "$solution_line" | sed 's/^ *//')" "$kit"; then
  fail "the files above hold the solution's code"
fi
for f in golden/course/tournament.csv docs/course/rules/tournament.csv configs/course-assignment.toml; do
  cmp -s "$src/$f" "$kit/$f" || fail "$f differs from the project's"
done
[ "$(git -C "$kit" rev-list --count HEAD)" = 1 ] || fail "the kit should be a git repository with one commit"
[ -z "$(git -C "$kit" status --porcelain)" ] || fail "the kit's git tree is not clean"
# A second kit into the same, now non-empty, folder: refused with exit 2.
"$src/tools/make-student-kit" "$kit" >"$work/again.txt" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "not empty" "$work/again.txt" || { cat "$work/again.txt"; fail "a non-empty folder should give exit 2"; }
# The kit configures on its own (its tests/CMakeLists.txt without tests/course/).
cmake -S "$kit" -B "$work/kit-build" -DCMAKE_BUILD_TYPE=Release >"$work/configure.txt" 2>&1 ||
  { tail -n 30 "$work/configure.txt"; fail "the kit does not configure"; }
echo "student_kit_test: ok ($(git -C "$kit" ls-files | wc -l) files)"
