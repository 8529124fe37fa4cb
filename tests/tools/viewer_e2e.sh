#!/usr/bin/env bash
# End-to-end test of the exploded-view page: apart explode writes it, headless Chromium loads it
# from disk at a step, the page names that step's part; at step 0 the assembled product fills a
# good share of the frame (the page's own measure and the screenshot's coloured pixels) and every
# label is inside it; `apart explode --png` writes a figure of the same kind.
# Skips (exit 77, shown by ctest) only where Chromium or the viewer script is missing.
# usage: viewer_e2e.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
source "$(dirname "$0")/chromium.sh"
use_chromium "$scratch/profile"
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan --json "$data/box-stack/assembly.yaml" > "$scratch/plan.json" 2>/dev/null
"$apart" explode "$data/box-stack/assembly.yaml" "$scratch/plan.json" --out "$scratch/page" > "$scratch/explode.txt"
if ! grep -q "index.html" "$scratch/explode.txt"; then echo "SKIPPED: the viewer script was not built (npm missing)"; exit 77; fi
for step in 1 2 3; do
  expected=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['plan']['steps'][int(sys.argv[2]) - 1]['part'])" \
             "$scratch/plan.json" "$step")
  dom=$(timeout 120 "$browser" "${chromium_flags[@]}" --dump-dom "file://$scratch/page/index.html?step=$step" 2>/dev/null)
  grep -q "<span id=\"part\">$expected</span>" <<< "$dom" || { echo "step $step: the page does not name $expected"; exit 1; }
  grep -q "data-step=\"$step\"" <<< "$dom" || { echo "step $step: the page is not at step $step"; exit 1; }
  grep -q 'data-loaded="yes"' <<< "$dom" || { echo "step $step: the scene did not load"; exit 1; }
done
# Step 0 as a figure: the product large in the frame, every label inside.
dom=$(timeout 120 "$browser" "${chromium_flags[@]}" --window-size=800,600 --dump-dom "file://$scratch/page/index.html?step=0&figure=1" 2>/dev/null)
share=$(grep -o 'data-product-share="[0-9.]*"' <<< "$dom" | grep -o '[0-9.]*')
labels=$(grep -o 'data-labels="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
inside=$(grep -o 'data-labels-inside="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
echo "step 0: the product spans $share of the frame; $inside of $labels labels inside"
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) >= 0.5 else 1)" "$share" || { echo "the product is too small in the frame"; exit 1; }
test "$labels" -eq 4 && test "$inside" -eq "$labels" || { echo "labels missing or outside the frame"; exit 1; }
# Assembled, labels stand beside the product, not on it: the stack and the denser 7-part cylinder.
"$apart" plan --json "$data/giri2019-cylinder/assembly.yaml" --axes --two-step --solver exact --objective removals > "$scratch/cylinder.json" 2>/dev/null
"$apart" explode "$data/giri2019-cylinder/assembly.yaml" "$scratch/cylinder.json" --out "$scratch/cylinder" > /dev/null
for page in page cylinder; do
  dom=$(timeout 120 "$browser" "${chromium_flags[@]}" --window-size=1600,1000 --dump-dom "file://$scratch/$page/index.html?step=0&figure=1" 2>/dev/null)
  over=$(grep -o 'data-labels-over-product="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
  inside=$(grep -o 'data-labels-inside="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
  labels=$(grep -o 'data-labels="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
  share=$(grep -o 'data-product-share="[0-9.]*"' <<< "$dom" | grep -o '[0-9.]*')
  echo "$page at step 0: $over of $labels labels over the product, $inside inside the frame, product spans $share"
  test -n "$over" && test "$over" -eq 0 && test "$inside" -eq "$labels" || { echo "$page: labels cover the product or leave the frame"; exit 1; }
  python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) >= 0.5 else 1)" "$share" || { echo "$page: the product is too small in the frame"; exit 1; }
done
# Part names as CAD writes them ("M2x10 self tapping screw for plastic:11-1"): three.js's glTF
# loader renames such nodes (spaces to _, no ':' or '.'), and their labels piled up in a corner.
sed 's/name: bottom/name: "bottom plate: M3.5 x 2"/; s/name: top/name: "top cap v1.2"/' "$data/box-stack/assembly.yaml" > "$scratch/cad-names.yaml"
"$apart" plan --json "$scratch/cad-names.yaml" > "$scratch/cad-names.json" 2>/dev/null
"$apart" explode "$scratch/cad-names.yaml" "$scratch/cad-names.json" --out "$scratch/cad-names" > /dev/null
for step in 0 3; do
  dom=$(timeout 120 "$browser" "${chromium_flags[@]}" --window-size=1600,1000 --dump-dom "file://$scratch/cad-names/index.html?step=$step&figure=1" 2>/dev/null)
  inside=$(grep -o 'data-labels-inside="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
  labels=$(grep -o 'data-labels="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
  # Every label placed (an unplaced one has no position and sits in the top-left corner), but
  # those of parts the framing let go beyond the frame's edge (hidden, counted in data-beyond-frame).
  beyond=$(grep -o 'data-beyond-frame="[0-9]*"' <<< "$dom" | grep -o '[0-9]*' || echo 0)
  corner=$(( $(grep -o '<div class="tag[^"]*"' <<< "$dom" | wc -l) - $(grep -o '<div class="tag[^"]*" style="left:' <<< "$dom" | wc -l) - beyond ))
  echo "CAD names at step $step: $inside of $labels labels inside, $beyond beyond the frame, $corner unplaced"
  test "$labels" -eq 4 && test $((inside + beyond)) -eq 4 && test "$corner" -eq 0 || { echo "CAD names: labels not placed"; exit 1; }
done
# Hostile part names (issue 34): "<!--<script>" stopped the page's script (empty order list, step
# 0); a quote and a backslash too. The page must load, go to its step and list every part.
sed 's/name: bottom/name: "<!--<script>alert(1)<\/script>"/; s/name: middle/name: "mid\\" onload=\\"x \\u2028 \\\\"/' \
  "$data/box-stack/assembly.yaml" > "$scratch/hostile.yaml"
"$apart" plan --json "$scratch/hostile.yaml" > "$scratch/hostile.json" 2>/dev/null
"$apart" explode "$scratch/hostile.yaml" "$scratch/hostile.json" --out "$scratch/hostile" > /dev/null
dom=$(timeout 120 "$browser" "${chromium_flags[@]}" --dump-dom "file://$scratch/hostile/index.html?step=2" 2>/dev/null)
grep -q 'data-loaded="yes"' <<< "$dom" || { echo "hostile names: the scene did not load"; exit 1; }
grep -q 'data-step="2"' <<< "$dom" || { echo "hostile names: the page is not at step 2"; exit 1; }
items=$(grep -o '<ol id="order">.*</ol>' <<< "$dom" | grep -o '<li' | wc -l)
test "$items" -eq 3 || { echo "hostile names: the order list has $items of the plan's 3 steps"; exit 1; }
grep -q '&lt;!--&lt;script&gt;alert(1)&lt;/script&gt;' <<< "$dom" || { echo "hostile names: the name is not shown as text"; exit 1; }
echo "hostile names: the page loads at step 2 and lists all $items steps, names as text"
# A line break inside a name (issue 34): three.js writes material names into its shaders, and the
# page drew no part at all though labels, steps and data-loaded were right. Look at the picture.
cat > "$scratch/newline.yaml" <<'YAML'
units: mm
parts:
  - {name: base, box: [[0, 0, 0], [10, 10, 1]]}
  - {name: "x\ny", box: [[0, 0, 1], [10, 10, 2]]}
  - {name: "lid\\", box: [[0, 0, 2], [10, 10, 3]]}
YAML
"$apart" plan --json --cube --fixed base "$scratch/newline.yaml" > "$scratch/newline.json" 2>/dev/null
"$apart" explode "$scratch/newline.yaml" "$scratch/newline.json" --out "$scratch/newline" --png "$scratch/newline.png" > /dev/null
python3 "$(dirname "$0")/png_check.py" "$scratch/newline.png" --size 1600x1000 --min-share 0.4 || { echo "a name with a line break: no parts drawn"; exit 1; }
timeout 120 "$browser" "${chromium_flags[@]}" --window-size=800,600 --screenshot="$scratch/shot0.png" \
  "file://$scratch/page/index.html?step=0&figure=1" >/dev/null 2>&1
timeout 120 "$browser" "${chromium_flags[@]}" --window-size=800,600 --screenshot="$scratch/shot.png" "file://$scratch/page/index.html?step=2" \
  >/dev/null 2>&1
"$apart" explode "$data/box-stack/assembly.yaml" "$scratch/plan.json" --out "$scratch/page" --png "$scratch/figure.png" --step 0 > /dev/null
here=$(dirname "$0")
python3 "$here/png_check.py" "$scratch/shot0.png" --size 800x600 --min-share 0.4
python3 "$here/png_check.py" "$scratch/figure.png" --size 1600x1000 --min-share 0.4
python3 "$here/png_check.py" "$scratch/shot.png" --size 800x600
echo "page names each step's part; the pictures are not blank and the product fills the frame at step 0"
