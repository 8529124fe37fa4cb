#!/usr/bin/env bash
# Issue 35: the exploded view of a real product keeps the product (the parts still in it and
# those leaving at the step) at least half the frame at every step, as the page measures it
# (data-product-shares-by-step, one page load: ?shares=1); parts taken out long before may go beyond the frame's edge
# (their labels hidden, the caption says how many). From the bare STEP files, no options.
# Skips (77) without Chromium or the viewer script.
# usage: explode_frame.sh APART DATA_DIR SCRATCH FILE...
set -euo pipefail
apart=$1 data=$2 dir=$3
shift 3
source "$(dirname "$0")/chromium.sh"
use_chromium "$dir/profile" 1600,1000
rm -rf "$dir" && mkdir -p "$dir"
for file in "$@"; do
  name=$(basename "$file"); name=${name%.*}
  "$apart" plan --json "$data/$file" > "$dir/$name.json" 2>/dev/null || test $? -eq 4
  "$apart" explode "$data/$file" "$dir/$name.json" --out "$dir/$name" > "$dir/$name.txt" 2>/dev/null
  if ! grep -q "index.html" "$dir/$name.txt"; then echo "SKIPPED: the viewer script was not built"; exit 77; fi
  steps=$(python3 -c "import json,sys; p=json.load(open(sys.argv[1]))['plan']; print(len(p['steps']) if p else 0)" "$dir/$name.json")
  dom=$(timeout 300 "$browser" "${chromium_flags[@]}" --dump-dom "file://$dir/$name/index.html?step=0&figure=1&shares=1" 2>/dev/null)
  shares=$(grep -o 'data-product-shares-by-step="[0-9. ]*"' <<< "$dom" | sed 's/.*="//; s/"$//')
  echo "$name: the product's share of the frame at steps 0-$steps: $shares"
  low=$(python3 -c "import sys; s=[float(x) for x in sys.argv[2].split()]; print(1 if len(s) == int(sys.argv[1]) + 1 and min(s) >= 0.5 else 0)" "$steps" "$shares")
  test $low -eq 1 || exit 1
  # ?frame=all (explode --frame all): an overview, every part in view at the last step.
  dom=$(timeout 120 "$browser" "${chromium_flags[@]}" --dump-dom "file://$dir/$name/index.html?step=$steps&figure=1&frame=all" 2>/dev/null)
  grep -q 'data-beyond-frame="0"' <<< "$dom" || { echo "$name: parts beyond the frame with frame=all"; exit 1; }
done
