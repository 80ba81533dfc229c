#!/usr/bin/env bash
# golden/thesis-rerun/ (golden/thesis-rerun/README.md): every file there is a rerun of a
# published thesis trial with the gait measured. Each must hold the original golden's sections
# ([trials], [generations], [episodes]) row for row, as text (the cells are shortest decimals and
# hex floats, so equal text is equal bits), and a [gait] section with one row per episode.
# Usage: thesis_rerun_matches.sh SOURCE_DIR
set -euo pipefail
src=$1
rerun=$src/golden/thesis-rerun
n=0 bad=0
sections() {  # FILE: every line from the first section header on, without [gait] and below
  awk '/^\[/ { on = 1 } /^\[gait\]$/ { exit } on && NF' "$1"
}
for f in "$rerun"/*/trial_*.csv; do
  [ -e "$f" ] || continue
  rel=${f#"$rerun"/}
  orig=$src/golden/thesis/$rel
  n=$((n + 1))
  if [ ! -f "$orig" ]; then
    echo "golden/thesis-rerun/$rel: no golden/thesis/$rel: a rerun of a trial that is not published" >&2
    bad=$((bad + 1)); continue
  fi
  if ! diff -q <(sections "$orig") <(sections "$f") > /dev/null; then
    echo "golden/thesis-rerun/$rel: differs from golden/thesis/$rel outside [gait]:" >&2
    diff <(sections "$orig") <(sections "$f") | head -5 >&2
    bad=$((bad + 1)); continue
  fi
  episodes=$(awk '/^\[/ { s = $0; next } s == "[episodes]" && NF' "$f" | tail -n +2 | wc -l)
  gait=$(awk '/^\[/ { s = $0; next } s == "[gait]" && NF' "$f" | tail -n +2 | wc -l)
  if [ "$gait" -ne "$episodes" ] || [ "$gait" -eq 0 ]; then
    echo "golden/thesis-rerun/$rel: $gait [gait] rows for $episodes episodes" >&2
    bad=$((bad + 1)); continue
  fi
done
[ "$bad" -eq 0 ] || { echo "$bad of $n reruns in golden/thesis-rerun/ do not match golden/thesis/" >&2; exit 1; }
echo "$n reruns in golden/thesis-rerun/ hold their original goldens' rows exactly, with a gait row per episode"
