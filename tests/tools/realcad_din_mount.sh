#!/usr/bin/env bash
# The engineer's order on the Voron DIN-rail mount, planned from datasets/realcad/din-mount.yaml
# (the STEP file, the fins repair, the joints inferred from the B-rep's fits, a clearance, the
# bracket fixed): the two M2 self-tapping screws pass a clearance hole of the bracket and tap the
# DIN clip, so both come out before the clip; every screw unscrews along its axis (0, 1, 0), out of
# the bracket's face; the clip leaves the other way; the bracket stays; proven optimal.
# Without the joints' axes the threads the tessellation cuts into the clip keep the screws in
# (no plan), so the plan shows that unscrewing is applied.
# usage: realcad_din_mount.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan -q --json "$data/realcad/din-mount.yaml" --cad-directions --solver bnb > "$scratch/plan.json"
/usr/bin/python3 - "$scratch/plan.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
steps = plan["plan"]["steps"]
order = [s["part"] for s in steps]
at = {p: i for i, p in enumerate(order)}
tapping = [p for p in order if p.startswith("M2x10 self tapping screw")]
m3 = [p for p in order if p.startswith("M3x8 BHCS")]
assert len(tapping) == 2 and len(m3) == 4 and len(order) == 7, order
for screw in tapping:
    assert at[screw] < at["PCB DIN Clip-1"], f"{screw} must come out before the clip: {order}"
for s in steps:
    if s["part"] in tapping + m3:
        assert s["direction_exact"] == ["0", "1", "0"], s
assert [s["direction_exact"] for s in steps if s["part"] == "PCB DIN Clip-1"] == [["0", "-1", "0"]], steps
assert "SKR_E3_Bracket-1" not in at and plan["fixed"] == ["SKR_E3_Bracket-1"], plan["fixed"]
assert plan["stats"]["proven_optimal"], plan["stats"]
print("DIN mount: the tapping screws before the clip, every screw along (0, 1, 0), the bracket stays:", ", ".join(order))
PY
# The same file with the joints stated without their axes: the screws stay blocked by their threads.
cp "$data/realcad/SKR_E3_V3_Din_Mount.step" "$scratch/"
write() {  # write FILE AXIS-SUFFIX
  grep -v '^joints:' "$data/realcad/din-mount.yaml" > "$1"
  printf 'annotations:\n' >> "$1"
  for n in 11 13; do printf '  - {threaded: ["M2x10 self tapping screw for plastic:%s-1", PCB DIN Clip-1]%s}\n' $n "$2" >> "$1"; done
}
write "$scratch/no-axis.yaml" ""
set +e
out=$("$apart" plan -q "$scratch/no-axis.yaml" --cad-directions --solver bnb 2>&1); code=$?
set -e
test $code -eq 4 && grep -q "proven infeasible" <<< "$out" || { echo "without axes: exit $code: $out"; exit 1; }
# With the axis stated by hand, the plan is back.
write "$scratch/by-hand.yaml" ", axis: [0, 1, 0]"
"$apart" plan -q "$scratch/by-hand.yaml" --cad-directions --solver bnb > "$scratch/by-hand.txt"
grep -q "proven optimal" "$scratch/by-hand.txt" || { echo "axis by hand:"; cat "$scratch/by-hand.txt"; exit 1; }
echo "without the axes no plan; with them stated by hand the plan is back"
# inspect on the file says its joint list comes after the clearance (the plan's were inferred
# before it): the six applied ones are the annotations.
"$apart" inspect "$data/realcad/din-mount.yaml" > "$scratch/inspect.txt" 2>/dev/null
grep -q "here after the clearance 0.1 (--joints inferred infers before it" "$scratch/inspect.txt" || { cat "$scratch/inspect.txt"; exit 1; }
test "$(grep -c '  annotation: .* threaded into ' "$scratch/inspect.txt")" -eq 6 || { cat "$scratch/inspect.txt"; exit 1; }
echo "inspect: 6 joints applied, its own list after the clearance says so"
