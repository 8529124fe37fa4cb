#!/usr/bin/env bash
# The engineer's order on the MG17 10:1 planetary gearbox, planned from datasets/realcad/mg17.yaml
# (the STEP file at 0.03 mm, the joints inferred from the B-rep's cylinders, the housing fixed, the
# seats the simplified housing and flange leave solid stated as fits along -z):
# - the four screws clamping the input flange unscrew downwards, (0, 0, -1), before the flange;
# - the flange, the bearing and the input shaft leave downwards, the input side;
# - the four screws on the output end and the circlip on the output shaft leave upwards, (0, 0, 1)
#   (the circlip off the shaft's free end, away from the housing body);
# - the housing stays; proven optimal.
# The file inspects valid (every overlap is a stated fit or a thread); without the flange's fit
# its overlap is a defect; stated sideways, the flange leaves sideways: the plan follows the fit.
# usage: realcad_mg17.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan -q --json "$data/realcad/mg17.yaml" --cad-directions --solver bnb > "$scratch/plan.json"
/usr/bin/python3 - "$scratch/plan.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
steps = plan["plan"]["steps"]
order = [s["part"] for s in steps]
at = {p: i for i, p in enumerate(order)}
way = {s["part"]: s["direction_exact"] for s in steps}
down, up = ["0", "0", "-1"], ["0", "0", "1"]
flange_screws = [f"M3 hexagon socket screw head-{k}" for k in (2, 3, 4, 5)]
output_screws = [f"M3 hexagon socket screw head-{k}" for k in (1, 6, 7, 8)]
circlip = [p for p in order if p.endswith("Circlip-1")]
assert len(order) == 12 and len(circlip) == 1, order
for screw in flange_screws:
    assert at[screw] < at["42GN Input flange-1"], f"{screw} must come out before the flange: {order}"
    assert way[screw] == down, (screw, way[screw])
for p in ["42GN Input flange-1", "6801-1", "Input shaft-1"]:
    assert way[p] == down, (p, way[p])
for p in output_screws + circlip:
    assert way[p] == up, (p, way[p])
assert plan["fixed"] == ["MG17 output-1"], plan["fixed"]
assert plan["stats"]["proven_optimal"], plan["stats"]
print("MG17: flange screws before the flange, input side down, output screws and circlip up, housing stays:", ", ".join(order))
PY
# The file inspects valid: every overlap is a stated fit or a thread.
"$apart" inspect -q "$data/realcad/mg17.yaml" > "$scratch/inspect.txt" || { cat "$scratch/inspect.txt"; exit 1; }
grep -q "^valid: " "$scratch/inspect.txt" && grep -q "intended interference.*: MG17 output-1 - 42GN Input flange-1" "$scratch/inspect.txt"
# Left out, the flange's fit is an overlap defect again (exit 1, naming the pair).
cp "$data/realcad/MG17-G10.step" "$scratch/"
grep -v 'fit: \[42GN Input flange-1, MG17 output-1\]' "$data/realcad/mg17.yaml" > "$scratch/no-flange-fit.yaml"
set +e
out=$("$apart" inspect -q "$scratch/no-flange-fit.yaml" 2>&1); code=$?
set -e
test $code -eq 1 && grep -q "part 'MG17 output-1' solid 0: parts overlap (overlaps '42GN Input flange-1'" <<< "$out" ||
  { echo "without the flange's fit: exit $code: $out"; exit 1; }
# Between overlapping solids geometry cannot say which way is free (the flange's faces lie inside
# the housing or on its sides): the fit decides. Stated upwards, the flange leaves upwards.
sed 's/{fit: \[42GN Input flange-1, MG17 output-1\], axis: \[0, 0, -1\]}/{fit: [42GN Input flange-1, MG17 output-1], axis: [0, 1, 0]}/' \
  "$data/realcad/mg17.yaml" > "$scratch/flange-sideways.yaml"
"$apart" plan -q --json "$scratch/flange-sideways.yaml" --cad-directions --solver bnb > "$scratch/sideways.json"
/usr/bin/python3 - "$scratch/sideways.json" <<'PY'
import json, sys
steps = json.load(open(sys.argv[1]))["plan"]["steps"]
assert [s["direction_exact"] for s in steps if s["part"] == "42GN Input flange-1"] == [["0", "1", "0"]], steps
PY
echo "valid with the fits; without the flange's fit its overlap is a defect; stated sideways, the flange leaves sideways"
