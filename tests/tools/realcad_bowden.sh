#!/usr/bin/env bash
# Issue 35's golden plan of the Stealthburner bowden module, planned as a new user would, with no
# options, argued from the model (datasets/realcad/README.md):
# - the heat-set inserts that the joints seat stay in their parts (twelve: none is a step); the
#   one that touches nothing (M3 Heatset-11) is taken out;
# - the cable cover drawn into both plates makes the front plate a unit that can leave neither way:
#   no plan with the units (proven), so the defaults read the unexplained overlaps as passing
#   through, said, and record it (input.defaults.overlaps = pass, so explode reads it back);
# - every screw before the plates it clamps: the four M3x25 and the M3x30 pass through the front
#   plate into inserts behind it, the M3x8 through the spacer into a chain anchor; the M3x16 and the
#   M3x6 are screwed into the cable cover; the rear plate (the largest part) is kept; proven optimal.
# usage: realcad_bowden.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan --json "$data/realcad/Stealthburner_Bowden_Module.step" > "$scratch/bowden.json" 2> "$scratch/bowden.err"
grep -q "^defaults: no plan with the unexplained overlaps as units (proven): planned again with each pair read as passing through" "$scratch/bowden.err"
grep -q "^inserts: 'M3 Heatset-5' stays in 'Stealthburner Bowden Spacer-1'" "$scratch/bowden.err"
/usr/bin/python3 - "$scratch/bowden.json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
order = [s["part"] for s in b["plan"]["steps"]]
at = {p: i for i, p in enumerate(order)}
assert b["fixed"] == ["Stealthburner Bowden Rear Plate-1"] and b["stats"]["proven_optimal"], (b["fixed"], b["stats"])
seated = {i["insert"]: i["host"] for i in b["inserts_seated"]}
assert len(seated) == 12 and "M3 Heatset-11" not in seated, seated
assert not any("Heatset" in p for p in order if p != "M3 Heatset-11"), order
assert seated["M3 Heatset-5"] == "Stealthburner Bowden Spacer-1" and seated["M3 Heatset-10"] == "Stealthburner Bowden Front Plate-1", seated
front = at["Stealthburner Bowden Front Plate-1"]
for screw in ("M3x25 SHCS -1", "M3x25 SHCS -2", "M3x25 SHCS -3", "M3x25 SHCS -4", "M3x30 SHCS -1"):
    assert at[screw] < front, (screw, order)
assert at["M3x8 SHCS-1"] < at["Stealthburner Bowden Spacer-1"], order
for screw in ("M3x16 SHCS-1", "M3x6 BHCS-1"):
    assert at[screw] < at["Cable_Cover-1"], (screw, order)
assert b["input"]["defaults"]["overlaps"] == ["pass"] and b["input"]["defaults"]["inserts"] == ["stay"], b["input"]["defaults"]
passing = [tuple(sorted(p["parts"])) for p in b["passing_overlaps"]]
assert ("Cable_Cover-1", "Stealthburner Bowden Front Plate-1") in passing, passing
assert "units" not in b, b.get("units")
print("bowden module: inserts stay, screws before the plates they clamp, the rear plate kept, proven optimal:", ", ".join(order))
PY
