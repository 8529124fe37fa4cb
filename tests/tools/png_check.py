"""Looks at a PNG the way a reader would, in numbers: its size, that it is not blank, and how much
of the frame the coloured pixels (the parts; labels and leader lines are grey) span.
usage: png_check.py FILE [--size WxH] [--min-share S]   (exit 1 when a check fails)"""
import argparse, struct, sys, zlib

def rows_of(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path + ": not a PNG"
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    assert depth == 8 and colour in (2, 6), (path, depth, colour)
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
            paeth = a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else (b if abs(p - b) <= abs(p - c) else c)
            line[i] = (line[i] + [0, a, b, (a + b) // 2, paeth][f]) & 255
        rows.append(line)
        prev = line
    return width, height, n, rows

parser = argparse.ArgumentParser()
parser.add_argument("file")
parser.add_argument("--size")
parser.add_argument("--min-share", type=float)
args = parser.parse_args()
width, height, n, rows = rows_of(args.file)
if args.size and "%dx%d" % (width, height) != args.size:
    sys.exit("%s: %dx%d, expected %s" % (args.file, width, height, args.size))
distinct = {bytes(r[x * n:x * n + 3]) for r in rows[::8] for x in range(0, width, 8)}
if len(distinct) < 4:
    sys.exit(args.file + ": the picture is blank")
xs, ys = [], []
for y in range(0, height, 2):
    for x in range(0, width, 2):
        p = rows[y][x * n:x * n + 3]
        if max(p) - min(p) > 40:
            xs.append(x), ys.append(y)
share = max((max(xs) - min(xs)) / width, (max(ys) - min(ys)) / height) if xs else 0
print("%s: %dx%d, %d colours sampled, the parts span %.2f of the frame" % (args.file, width, height, len(distinct), share))
if args.min_share is not None and share < args.min_share:
    sys.exit(args.file + ": the assembled product is a speck in the frame")
