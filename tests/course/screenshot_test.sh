#!/usr/bin/env bash
# ctest (label chromium): the course pictures open in headless Chromium and give non-blank PNGs.
# Skipped (exit 3) when chromium is absent. Look at the PNGs in WORK_DIR yourself: this only
# checks that they exist and are not one plain colour.
# Usage: screenshot_test.sh SOURCE_DIR ERL2D WORK_DIR
set -euo pipefail
src=$1 erl2d=$2 work=$3
command -v chromium >/dev/null || { echo "screenshot_test: chromium not installed; skipped"; exit 3; }
rm -rf "$work" && mkdir -p "$work"
cd "$src"
# Two of the three generations: the run stops on purpose, exit 75 (stopped, resumable).
rc=0
"$erl2d" run configs/smoke.toml --trials 0 --threads 2 --stop-after 2 --out "$work/run" >/dev/null 2>&1 || rc=$?
[ $rc -eq 75 ] || { echo "screenshot_test: erl2d run --stop-after 2 exited $rc, expected 75"; exit 1; }
"$erl2d" render "$work/run" --generation 1 -o "$work/sheet.svg"
"$erl2d" replay "$work/run" --generation 1 -o "$work/episode.svg"
tools/screenshot "$work/sheet.svg" "$work/sheet.png"
tools/screenshot "$work/episode.svg" "$work/episode.png" --after 2000
for p in sheet episode; do
  size=$(stat -c %s "$work/$p.png")
  # A blank white page of this size compresses to a few hundred bytes; a drawing does not.
  [ "$size" -gt 5000 ] || { echo "screenshot_test: $p.png is $size bytes: blank?"; exit 1; }
done
echo "screenshot_test: ok ($work/sheet.png, $work/episode.png)"
