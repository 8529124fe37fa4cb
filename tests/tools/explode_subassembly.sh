#!/usr/bin/env bash
# A plan with a subassembly step (Giri's connecting rod: {p1, ..., p7} leaves in one piece) is
# checked and drawn by explode: every member of the group moves with the step, as one (one
# animation sampler), and is labelled with the step; before, explode refused "no part '{p1, ...}'".
# usage: explode_subassembly.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir"
rod=$data/giri2019-connecting-rod/assembly.yaml
"$apart" plan --json "$rod" --axes --solver exact --objective removals --subassemblies > "$dir/plan.json" 2>/dev/null
"$apart" explode "$rod" "$dir/plan.json" --out "$dir/view" > /dev/null 2> "$dir/explode.err" || { cat "$dir/explode.err"; exit 1; }
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
plan = json.load(open(d + "/plan.json"))["plan"]["steps"]
g = json.load(open(d + "/view/exploded.gltf"))
names = [n["name"] for n in g["nodes"]]
channels = g["animations"][0]["channels"]
step_of = {p["part"]: p["step"] for p in g["extras"]["parts"]}
groups = [(k, s) for k, s in enumerate(plan) if len(s["moving"]) > 1]
assert groups, plan
for k, s in groups:
    moved = sorted(names[c["target"]["node"]] for c in channels if c["sampler"] == k)
    assert moved == sorted(s["moving"]), (moved, s["moving"])
    assert all(step_of[m] == k + 1 for m in s["moving"]), step_of
assert len(channels) == sum(len(s["moving"]) for s in plan), (len(channels), plan)
print("subassembly steps drawn:", [s["part"] for _, s in groups])
PY
# A group step whose members are not all in the assembly is refused, naming the part.
python3 - "$dir/plan.json" "$dir/bad.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
for s in p["plan"]["steps"]:
    if len(s["moving"]) > 1: s["moving"][0] = "no such part"
json.dump(p, open(sys.argv[2], "w"))
PY
set +e
out=$("$apart" explode "$rod" "$dir/bad.json" --out "$dir/bad" 2>&1); code=$?
set -e
test $code -eq 2 && grep -q "no part 'no such part'" <<< "$out" || { echo "exit $code: $out"; exit 1; }
echo "ok"
