#!/usr/bin/env bash
# The engineer's order on the 33-part toolhead (datasets/toolhead-33: made for apart), planned with
# the joints inferred and the carriage plate fixed (beam search: 33 parts are past bnb's reach in a
# test's time):
# - every screw comes out before the part it is screwed into and before the parts it clamps
#   (the inferred threaded joints, read back from the log);
# - the nozzle (M6) is unscrewed from the heater block before the block leaves, the block before the
#   heat break (M6 into the block, M7 into the heatsink) leaves the heatsink, the heat break before
#   the heatsink; the three parts screwed in without being fasteners get the wrench;
# - the bearing after its pin; the plate stays.
# The STEP inspects valid with the inferred joints, and each of the four parts screwed in is a fit.
# usage: toolhead.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan --json "$data/toolhead-33/toolhead.yaml" --cad-directions --solver beam > "$scratch/plan.json" 2> "$scratch/plan.log"
/usr/bin/python3 - "$scratch/plan.json" "$scratch/plan.log" <<'PY'
import json, re, sys
plan = json.load(open(sys.argv[1]))
steps = plan["plan"]["steps"]
order = [s["part"] for s in steps]
at = {p: i for i, p in enumerate(order)}
tool = {s["part"]: s["tool"] for s in steps}
assert len(order) == 32 and "carriage plate-1" not in at and plan["fixed"] == ["carriage plate-1"], order
threads = re.findall(r"^joints: threaded \[(.+?), (.+?)\]", open(sys.argv[2]).read(), re.M)
assert len(threads) == 17, threads
clamps = re.findall(r"^joints: threaded \[(.+?), .+?\].*through a clearance hole of '(.+?)'", open(sys.argv[2]).read(), re.M)
assert len(clamps) == 15, clamps  # all but the grub screws pass a clearance hole
for screw, held in threads + clamps:
    if held in at:
        assert at[screw] < at[held], f"{screw} must come out before {held}: {order}"
for first, then in [("MK8 nozzle M6-1", "heater block-1"), ("heater block-1", "V6 heat break M6/M7-1"),
                    ("V6 heat break M6/M7-1", "E3D V6 heatsink-1"), ("ISO 4762 M3x8 idler pin-1", "623 idler bearing-1")]:
    assert at[first] < at[then], f"{first} before {then}: {order}"
for p in ["MK8 nozzle M6-1", "V6 heat break M6/M7-1", "PC4-M6 bowden coupler-1"]:
    assert tool[p] == "wrench", (p, tool[p])
print("toolhead: screws before what they hold and clamp, nozzle, block, heat break, heatsink in turn, plate stays:", ", ".join(order))
PY
"$apart" inspect --no-contacts --joints inferred "$data/toolhead-33/toolhead.step" > "$scratch/inspect.txt" 2>/dev/null ||
  { cat "$scratch/inspect.txt"; exit 1; }
grep -q "^valid: " "$scratch/inspect.txt"
test "$(grep -c '^  {fit: \[\(MK8 nozzle M6-1, heater block-1\|V6 heat break M6/M7-1, heater block-1\|V6 heat break M6/M7-1, E3D V6 heatsink-1\|PC4-M6 bowden coupler-1, carriage plate-1\)\]' "$scratch/inspect.txt")" -eq 4
