#!/usr/bin/env bash
# ctest (label chromium): the report's SVG figures open in headless Chromium and give non-blank
# PNGs the size of the figure. Skipped (exit 3) when chromium is absent. Look at the screenshots
# in WORK_DIR yourself, beside the Cairo PNGs of the same drawing code (NAME.png).
# Usage: screenshot_figures.sh SOURCE_DIR ERL2D WORK_DIR
set -euo pipefail
src=$1 erl2d=$2 work=$3
command -v chromium >/dev/null || { echo "screenshot_figures: chromium not installed; skipped"; exit 3; }
rm -rf "$work" && mkdir -p "$work"
cd "$src"
"$erl2d" report tests/data/report/run_erl tests/data/report/run_rl -o "$work" >/dev/null
for f in report_return report_fitness report_population report_body_size report_lineage; do
  tools/screenshot "$work/$f.svg" "$work/$f.chromium.png" >/dev/null
  size=$(stat -c %s "$work/$f.chromium.png")
  [ "$size" -gt 5000 ] || { echo "screenshot_figures: $f.chromium.png is $size bytes: blank?"; exit 1; }
  dims=$(od -An -tu1 -j16 -N8 "$work/$f.chromium.png" | awk '{print ($1*16777216+$2*65536+$3*256+$4) "x" ($5*16777216+$6*65536+$7*256+$8)}')
  [ "$dims" = 900x540 ] || { echo "screenshot_figures: $f.chromium.png is $dims, expected 900x540"; exit 1; }
done
echo "screenshot_figures: ok ($work/*.chromium.png beside the Cairo PNGs)"
