#!/usr/bin/env bash
# End-to-end test of the exploded-view page: apart explode writes it, headless Chromium loads it
# from disk at a step, the page names that step's part, and a screenshot comes out non-empty.
# Skips (exit 77, shown by ctest) only where Chromium or the viewer script is missing.
# usage: viewer_e2e.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then echo "SKIPPED: headless Chromium is not installed (apt-get install chromium)"; exit 77; fi
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan --json "$data/box-stack/assembly.yaml" > "$scratch/plan.json" 2>/dev/null
"$apart" explode "$data/box-stack/assembly.yaml" "$scratch/plan.json" --out "$scratch/page" > "$scratch/explode.txt"
if ! grep -q "index.html" "$scratch/explode.txt"; then echo "SKIPPED: the viewer script was not built (npm missing)"; exit 77; fi
flags=(--headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-background-networking
       --disable-component-update --disable-sync --no-first-run --disable-default-apps --disable-extensions
       --user-data-dir="$scratch/profile" --virtual-time-budget=4000)
for step in 1 2 3; do
  expected=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['plan']['steps'][int(sys.argv[2]) - 1]['part'])" \
             "$scratch/plan.json" "$step")
  dom=$(timeout 120 "$browser" "${flags[@]}" --dump-dom "file://$scratch/page/index.html?step=$step" 2>/dev/null)
  grep -q "<span id=\"part\">$expected</span>" <<< "$dom" || { echo "step $step: the page does not name $expected"; exit 1; }
  grep -q "data-step=\"$step\"" <<< "$dom" || { echo "step $step: the page is not at step $step"; exit 1; }
  grep -q 'data-loaded="yes"' <<< "$dom" || { echo "step $step: the scene did not load"; exit 1; }
done
timeout 120 "$browser" "${flags[@]}" --window-size=800,600 --screenshot="$scratch/shot.png" "file://$scratch/page/index.html?step=2" \
  >/dev/null 2>&1
python3 - "$scratch/shot.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
width, height = struct.unpack(">II", data[16:24])
assert (width, height) == (800, 600), (width, height)
chunks, at = b"", 8
while at < len(data):
    length, kind = struct.unpack(">I4s", data[at:at + 8])
    if kind == b"IDAT":
        chunks += data[at + 8:at + 8 + length]
    at += 12 + length
pixels = zlib.decompress(chunks)
assert len(set(pixels[1:4000])) > 3 or len(set(pixels)) > 16, "the screenshot is blank"
print("page names each step's part; screenshot", width, "x", height, "with", len(set(pixels)), "distinct byte values")
PY
