"""Checks an exploded-view glTF 2.0 file: structure, every accessor inside its buffer view and
the buffer, POSITION min/max, strictly increasing keyframes, one node per part under one +Y-up
root, one animation channel per step.  usage: check_gltf.py FILE.gltf PARTS STEPS"""
import base64, json, struct, sys

path, parts, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
g = json.load(open(path))
assert g["asset"]["version"] == "2.0"
data = base64.b64decode(g["buffers"][0]["uri"].split(",", 1)[1])
assert len(data) == g["buffers"][0]["byteLength"]
size = {5126: 4, 5125: 4}
width = {"SCALAR": 1, "VEC3": 3}
for a in g["accessors"]:
    v = g["bufferViews"][a["bufferView"]]
    assert a["count"] * width[a["type"]] * size[a["componentType"]] <= v["byteLength"]
    assert v["byteOffset"] + v["byteLength"] <= len(data) and v["byteOffset"] % 4 == 0
# Every float finite: a direction past a double's range (1e999) once drew NaN offsets.
for a in g["accessors"]:
    if a["componentType"] != 5126:
        continue
    v = g["bufferViews"][a["bufferView"]]
    values = struct.unpack_from("<%df" % (a["count"] * width[a["type"]]), data, v["byteOffset"])
    assert all(x == x and abs(x) != float("inf") for x in values), "a non-finite float in accessor %s" % a
for m in g["meshes"]:
    pos = g["accessors"][m["primitives"][0]["attributes"]["POSITION"]]
    assert "min" in pos and "max" in pos
part_nodes = [n for n in g["nodes"] if "mesh" in n]
assert len(part_nodes) == parts, len(part_nodes)
# +Y up: the scene's one root turns the assembly's +Z to +Y (a quarter turn about x).
roots = g["scenes"][g["scene"]]["nodes"]
assert len(roots) == 1, roots
root = g["nodes"][roots[0]]
assert sorted(root["children"]) == [i for i, n in enumerate(g["nodes"]) if "mesh" in n], root
qx, qy, qz, qw = root["rotation"]
assert abs(qx + 0.5 ** 0.5) < 1e-9 and qy == 0 and qz == 0 and abs(qw - 0.5 ** 0.5) < 1e-9, root["rotation"]
channels = g.get("animations", [{"channels": []}])[0]["channels"]
assert len(channels) == steps, len(channels)
for s in g.get("animations", [{"samplers": []}])[0]["samplers"]:
    a = g["accessors"][s["input"]]
    v = g["bufferViews"][a["bufferView"]]
    times = struct.unpack_from("<%df" % a["count"], data, v["byteOffset"])
    assert all(x < y for x, y in zip(times, times[1:])), times
print("valid glTF: %d nodes, %d channels" % (parts, steps))
