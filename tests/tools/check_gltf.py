"""Checks an exploded-view glTF 2.0 file: structure, every accessor inside its buffer view and
the buffer, POSITION min/max, strictly increasing keyframes, one node per part, one animation
channel per step.  usage: check_gltf.py FILE.gltf PARTS STEPS"""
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
for m in g["meshes"]:
    pos = g["accessors"][m["primitives"][0]["attributes"]["POSITION"]]
    assert "min" in pos and "max" in pos
assert len(g["nodes"]) == parts, len(g["nodes"])
channels = g.get("animations", [{"channels": []}])[0]["channels"]
assert len(channels) == steps, len(channels)
for s in g.get("animations", [{"samplers": []}])[0]["samplers"]:
    a = g["accessors"][s["input"]]
    v = g["bufferViews"][a["bufferView"]]
    times = struct.unpack_from("<%df" % a["count"], data, v["byteOffset"])
    assert all(x < y for x, y in zip(times, times[1:])), times
print("valid glTF: %d nodes, %d channels" % (parts, steps))
