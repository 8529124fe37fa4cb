#!/usr/bin/env bash
# End-to-end test of the exploded-view page: apart explode writes it, headless Chromium loads it
# from disk at a step, the page names that step's part; at step 0 the assembled product fills a
# good share of the frame (the page's own measure and the screenshot's coloured pixels) and every
# label is inside it; `apart explode --png` writes a figure of the same kind.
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
# Step 0 as a figure: the product large in the frame, every label inside.
dom=$(timeout 120 "$browser" "${flags[@]}" --window-size=800,600 --dump-dom "file://$scratch/page/index.html?step=0&figure=1" 2>/dev/null)
share=$(grep -o 'data-product-share="[0-9.]*"' <<< "$dom" | grep -o '[0-9.]*')
labels=$(grep -o 'data-labels="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
inside=$(grep -o 'data-labels-inside="[0-9]*"' <<< "$dom" | grep -o '[0-9]*')
echo "step 0: the product spans $share of the frame; $inside of $labels labels inside"
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) >= 0.5 else 1)" "$share" || { echo "the product is too small in the frame"; exit 1; }
test "$labels" -eq 4 && test "$inside" -eq "$labels" || { echo "labels missing or outside the frame"; exit 1; }
timeout 120 "$browser" "${flags[@]}" --window-size=800,600 --screenshot="$scratch/shot0.png" \
  "file://$scratch/page/index.html?step=0&figure=1" >/dev/null 2>&1
timeout 120 "$browser" "${flags[@]}" --window-size=800,600 --screenshot="$scratch/shot.png" "file://$scratch/page/index.html?step=2" \
  >/dev/null 2>&1
"$apart" explode "$data/box-stack/assembly.yaml" "$scratch/plan.json" --out "$scratch/page" --png "$scratch/figure.png" --step 0 > /dev/null
python3 - "$scratch/shot0.png" "$scratch/figure.png" <<'PY'
import struct, sys, zlib
def rgb_rows(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    assert depth == 8 and colour in (2, 6), (depth, colour)
    n = 3 if colour == 2 else 4
    chunks, at = b"", 8
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        if kind == b"IDAT":
            chunks += data[at + 8:at + 8 + length]
        at += 12 + length
    raw, rows, prev, stride = zlib.decompress(chunks), [], bytearray(width * n), width * n
    for y in range(height):  # undo the PNG filters
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - n] if i >= n else 0
            b, c = prev[i], prev[i - n] if i >= n else 0
            p = a + b - c
            pred = [0, a, b, (a + b) // 2, a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else (b if abs(p - b) <= abs(p - c) else c)][f]
            line[i] = (line[i] + pred) & 255
        rows.append(line)
        prev = line
    return width, height, n, rows
for path in sys.argv[1:]:
    width, height, n, rows = rgb_rows(path)
    # Coloured pixels (the parts; labels and leaders are grey): their bounding box.
    xs, ys = [], []
    for y in range(0, height, 2):
        r = rows[y]
        for x in range(0, width, 2):
            p = r[x * n:x * n + 3]
            if max(p) - min(p) > 40:
                xs.append(x), ys.append(y)
    assert xs, path + ": no coloured pixels: the parts are not drawn"
    share = max((max(xs) - min(xs)) / width, (max(ys) - min(ys)) / height)
    print("%s: %dx%d, the parts span %.2f of the frame" % (path, width, height, share))
    assert share >= 0.4, path + ": the assembled product is a speck in the frame"
PY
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
