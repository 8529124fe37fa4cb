#!/usr/bin/env bash
# The Voron Hall-effect endstop board from datasets/realcad/hall-endstop.yaml: the board fixed, the
# file's two directions (normal to the board) in place of the STEP's axes and plane normals (which
# would let the components slide across the board): all 25 components come off along +z or -z,
# one removal each, proven optimal at the first plan (every complete plan has 25 steps).
# usage: realcad_hall_endstop.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan -q --json "$data/realcad/hall-endstop.yaml" --cad-directions --objective removals > "$scratch/plan.json"
/usr/bin/python3 - "$scratch/plan.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
steps = plan["plan"]["steps"]
assert len(steps) == 25, [s["part"] for s in steps]
ways = {tuple(s["direction_exact"]) for s in steps}
assert ways <= {("0", "0", "1"), ("0", "0", "-1")}, ways
assert plan["fixed"] == ["COMPOUND-1"], plan["fixed"]
assert plan["stats"]["proven_optimal"], plan["stats"]
print("Hall endstop: 25 components off along the board's normal, the board stays")
PY
# Without the file's directions the STEP's own include the board's plane: components slide off sideways.
"$apart" plan -q --json "$data/realcad/Hall_Effect_XY_Endstop.step" --fixed COMPOUND-1 --cad-directions --objective removals > "$scratch/cad.json"
/usr/bin/python3 -c "
import json, sys
steps = json.load(open(sys.argv[1]))['plan']['steps']
assert any(s['direction_exact'][2] == '0' for s in steps), 'no sideways step with the STEP directions'
" "$scratch/cad.json"
