#!/usr/bin/env bash
# ctest: the published reports of docs/results/robots/, docs/results/future-work/,
# docs/results/upright/ and docs/results/research/ are exactly what `erl2d report` makes from the
# published runs of golden/robots/, golden/future-work/, golden/thesis-upright/ and golden/research/ (tools/same-report: the page, CSVs
# and SVGs byte for byte, PNG and PDF too or by their SVG where this machine's Cairo differs)
# (reading the goldens only: a few seconds). A report that no longer matches its runs fails here.
# Usage: published_reports_match.sh SOURCE_DIR ERL2D WORK_DIR
set -uo pipefail
src=$1 erl2d=$2 work=$3
cd "$src" || exit 1
rm -rf "$work" && mkdir -p "$work"
failed=0
check() {  # check REPORT_DIR GOLDEN...
  local dir=$1; shift
  local out="$work/$(basename "$dir")"
  if ! "$erl2d" report "$@" -o "$out" >"$out.log" 2>&1; then
    echo "FAIL: erl2d report $* exited non-zero: $(tail -n 2 "$out.log")"; failed=1; return
  fi
  "$src/tools/same-report" "$dir" "$out" || { failed=1; return; }
  echo "ok: $dir ($(ls "$dir" | wc -l) files) = erl2d report $*"
}
check docs/results/robots/hopper golden/robots/hopper.csv golden/robots/hopper-rl-only.csv
check docs/results/robots/walker2d golden/robots/walker2d.csv golden/robots/walker2d-rl-only.csv
check docs/results/future-work/course-body-edit golden/future-work/course-body-edit.csv
check docs/results/upright golden/thesis-upright
G=golden/research
check docs/results/research/inheritance --label darwinian=$G/course.csv --label lamarckian=$G/course-lamarckian.csv \
  --label rl-only=$G/course-rl-only.csv
check docs/results/research/learner --label ppo-erl=$G/course.csv --label es-erl=$G/course-es.csv \
  --label ppo-rl-only=$G/course-rl-only.csv --label es-rl-only=$G/course-es-rl-only.csv
check docs/results/research/design --label thesis-erl=$G/course.csv --label reshape=$G/course-reshape.csv \
  --label design=$G/course-design.csv
exit $failed
