#!/usr/bin/env bash
# Without a base (every part is taken off) the exploded view keeps every part in view at every
# step: the rule that keeps a product on its base at least half the frame (explode_frame.sh) would
# leave the last part or two alone in the picture (Giri 2019's cylinder: "6 parts taken out
# earlier beyond the frame" at its last step). Skips (77) without Chromium or the viewer script.
# usage: explode_no_base.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 dir=$3
source "$(dirname "$0")/chromium.sh"
use_chromium "$dir/profile" 1600,1000
rm -rf "$dir" && mkdir -p "$dir"
file=$data/giri2019-cylinder/assembly.yaml
"$apart" plan "$file" --axes --two-step --solver exact --objective removals --json > "$dir/plan.json" 2>/dev/null
"$apart" explode "$file" "$dir/plan.json" --out "$dir/view" > "$dir/explode.txt" 2>/dev/null
if ! grep -q "index.html" "$dir/explode.txt"; then echo "SKIPPED: the viewer script was not built"; exit 77; fi
for step in 1 4 6 7; do
  dom=$(timeout 120 "$browser" "${chromium_flags[@]}" --dump-dom "file://$dir/view/index.html?step=$step&figure=1" 2>/dev/null)
  beyond=$(grep -o 'data-beyond-frame="[0-9]*"' <<< "$dom" | head -1)
  echo "step $step: $beyond"
  test "$beyond" = 'data-beyond-frame="0"'
done
