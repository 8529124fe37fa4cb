#!/usr/bin/env bash
# The engineer's order on the CAx-IF as1 assembly, planned from datasets/realcad/as1.yaml (the
# STEP file with its nut/bolt threads and the fixed plate): every nut comes off before the bolt it
# is screwed on, both rod nuts before the rod, the plate stays, and the plan is complete and
# proven optimal; the same with the joints inferred from the bare STEP (--joints inferred), and
# from the bare STEP with no options (its defaults). Then
# the user mistakes an annotation file over a STEP can hold.
# usage: realcad_as1.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
bnb=(--axes --solver bnb --param tool_bound=1 --param travel_bound=1 --param dominance=1)
"$apart" plan -q --json "$data/realcad/as1.yaml" "${bnb[@]}" > "$scratch/plan.json"
# The same from the bare STEP file, with the joints apart infers (before the clearance) in place of
# the hand-written ones: inspect's list equals the annotations of as1.yaml, one for one.
"$apart" inspect -q --json --no-contacts --strict "$data/realcad/as1-oc-214.stp" > "$scratch/inspect.json" || [ $? -eq 1 ]
/usr/bin/python3 - "$scratch/inspect.json" "$data/realcad/as1.yaml" <<'PY'
import json, re, sys
inferred = sorted(tuple(j["parts"]) for j in json.load(open(sys.argv[1]))["inferred_joints"])
written = sorted(tuple(m) for m in re.findall(r"threaded: \[([\w-]+), ([\w-]+)\]", open(sys.argv[2]).read()))
assert inferred == written and len(written) == 8, (inferred, written)
print("as1: the 8 inferred joints are the hand-written ones")
PY
"$apart" plan -q --json "$data/realcad/as1-oc-214.stp" --joints inferred --repair all --clearance 0.05 --fixed plate-1 "${bnb[@]}" \
  > "$scratch/plan-inferred.json"
# Issue 35: the bare STEP file with no options at all takes the defaults for a STEP input (joints
# inferred, the largest part kept, every repair, a clearance from the chord error, the CAD and
# cube directions) and gives the same engineer's order.
"$apart" plan -q --json "$data/realcad/as1-oc-214.stp" > "$scratch/plan-bare.json"
for p in plan plan-inferred plan-bare; do /usr/bin/python3 - "$scratch/$p.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
if sys.argv[1].endswith("plan-bare.json"):
    taken = plan["input"]["defaults"]
    assert taken == {"joints": ["inferred"], "base": ["auto"], "repair": ["all"], "clearance": ["0.026"],
                     "directions": ["cad+cube"], "overlaps": ["units"], "inserts": ["stay"], "connected": ["1"], "contact_gap": ["0.104"], "time_limit": ["15"],
                     "params": ["tool_bound=1", "travel_bound=1", "dominance=1"]}, taken
order = [s["part"] for s in plan["plan"]["steps"]]
at = {p: i for i, p in enumerate(order)}
on = {"bolt-1": ["nut-3"], "bolt-2": ["nut-4"], "bolt-3": ["nut-5"], "bolt-4": ["nut-6"], "bolt-5": ["nut-7"],
      "bolt-6": ["nut-8"], "rod-1": ["nut-1", "nut-2"]}
for held, nuts in on.items():
    for nut in nuts:
        assert at[nut] < at[held], f"{nut} must come off before {held}: {order}"
assert "plate-1" not in at and plan["fixed"] == ["plate-1"], plan["fixed"]
assert len(order) == 17 and plan["stats"]["proven_optimal"], (len(order), plan["stats"])
print("as1: every nut before its bolt and the rod, the plate stays:", ", ".join(order))
PY
done
# An annotation file written for another STEP: its part names are not in this one.
sed 's/plate-1: {fixed: true}/base-plate: {fixed: true}/' "$data/realcad/as1.yaml" > "$scratch/other.yaml"
cp "$data/realcad/as1-oc-214.stp" "$scratch/"
set +e
out=$("$apart" inspect -q "$scratch/other.yaml" 2>&1); code=$?
set -e
test $code -eq 2 && grep -q "other.yaml:13: no part 'base-plate' in .*as1-oc-214.stp (its 18 parts: " <<< "$out" \
  || { echo "unknown part: exit $code: $out"; exit 1; }
printf 'step: as1-oc-214.stp\nannotations:\n  - threaded: [nut-3, bolt-9]\n' > "$scratch/thread.yaml"
set +e
out=$("$apart" inspect -q "$scratch/thread.yaml" 2>&1); code=$?
set -e
test $code -eq 2 && grep -q "thread.yaml:3: annotation names unknown part 'bolt-9'" <<< "$out" || { echo "unknown thread: exit $code: $out"; exit 1; }
printf 'step: missing.stp\n' > "$scratch/missing.yaml"
set +e
out=$("$apart" inspect -q "$scratch/missing.yaml" 2>&1); code=$?
set -e
test $code -eq 2 && grep -q "missing.yaml:1: STEP file not found" <<< "$out" || { echo "missing STEP: exit $code: $out"; exit 1; }
printf 'step: as1-oc-214.stp\nunits: in\n' > "$scratch/units.yaml"
set +e
out=$("$apart" inspect -q "$scratch/units.yaml" 2>&1); code=$?
set -e
test $code -eq 2 && grep -q "units.yaml:2: unknown key 'units'" <<< "$out" || { echo "units: exit $code: $out"; exit 1; }
echo "annotation files over a STEP: unknown parts, missing files and keys that do not apply are refused with their line"
