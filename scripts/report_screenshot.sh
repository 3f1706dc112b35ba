#!/usr/bin/env bash
# A screenshot of a report page for the docs (docs/pictures/report_demo.png
# is the demo's: `bash scripts/report_screenshot.sh out/demo/report.html`).
# Not part of the tests: it needs the demo's outputs (`make demo`), and the
# browser test writes its own screenshot of its own small page.
# Usage: scripts/report_screenshot.sh REPORT.html [OUT.png] [WIDTH,HEIGHT]
set -euo pipefail
html=$(realpath "${1:?report.html}")
png=${2:-docs/pictures/report_demo.png}
size=${3:-1500,2600}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# --virtual-time-budget lets the charts finish rendering before the capture
# (docs/report.md, "The browser test").
timeout 600 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars \
  --user-data-dir="$tmp/profile" --virtual-time-budget=60000 --window-size="$size" \
  --screenshot="$tmp/shot.png" "file://$html" 2>"$tmp/log" || { cat "$tmp/log" >&2; exit 1; }
mkdir -p "$(dirname "$png")"
cp "$tmp/shot.png" "$png.tmp.$$" && mv "$png.tmp.$$" "$png"  # atomically: a reader sees the old picture or the new
echo "wrote $png"
