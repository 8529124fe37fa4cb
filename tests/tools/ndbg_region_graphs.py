"""apart ndbg --json: each region names its blocking graph by index, each distinct graph is listed
once, and the graphs say what the geometry does. Reads the JSON of the peg in a blind hole on stdin:
along (0, 0, 1) the peg leaves its hole (nothing in its way) and the block has the peg in its way;
along (0, 0, -1) the reverse."""
import json
import sys

out = json.load(sys.stdin)
names = [p["name"] for p in out["parts"]]
regions = out["regions"]
graphs = regions["graphs"]
assert regions["count"] == len(regions["list"]), "count and list differ"
assert len({json.dumps(g) for g in graphs}) == len(graphs), "a graph is listed twice"
assert all(0 <= r["graph"] < len(graphs) for r in regions["list"]), "a region names no listed graph"
assert {r["graph"] for r in regions["list"]} == set(range(len(graphs))), "a listed graph belongs to no region"
def blockers(direction):
    [region] = [r for r in regions["list"] if r["direction_exact"] == direction]
    return {names[p]: sorted(names[q] for q in of) for p, of in zip(range(len(names)), graphs[region["graph"]])}
assert blockers(["0", "0", "1"]) == {"block": ["peg"], "peg": []}, blockers(["0", "0", "1"])
assert blockers(["0", "0", "-1"]) == {"block": [], "peg": ["block"]}, blockers(["0", "0", "-1"])
print("ok:", len(regions["list"]), "regions,", len(graphs), "graphs")
