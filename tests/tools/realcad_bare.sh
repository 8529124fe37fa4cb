#!/usr/bin/env bash
# Issue 35: three of the real STEP assemblies added later, planned as a new user would, with no
# options (the defaults for a STEP input), each order argued from the model (datasets/realcad/README.md):
# - MiniSB ADXL mount: two M2 screws' heads tessellate open at 0.5 rad and are meshed again. The
#   M2 screws in the X carriage (kept: the largest part) come out first. The ADXL module (the mount,
#   the board, its standoffs and tapping screws, and the M3 screws through the mount) touches only
#   the strain-relief plate, which covers the board's screws from above: with connected states no
#   order of single parts exists (proven; the plate lifted first would leave the module in the
#   air), so the module slides off along +y in one piece before the plate, and on the bench, the
#   mount held: the M3 screws, then each tapping screw before its standoff, the board last; both
#   proven optimal.
# - Daylight light bar: the through-hole connectors' pins are in the PCB: each leaves along the
#   board's normal, on the side its body stands (-z), desoldered; the board (the largest part) is
#   kept; every other part (25 LEDs, 22 capacitors) leaves; proven optimal.
# - Hotend mount: the spring clips' overlap with the heater block and the nozzle is their spring
#   (a clip joint: they come off first); the heater block, the nozzle and the thermistor in it
#   interlock and leave the heatsink only together, along the nozzle's axis (+y in this model): no
#   plan of single parts exists (proven), so the defaults plan again with subassembly steps, as a
#   hot end is swapped whole; the two threaded inserts stay in the mount (a mechanic leaves them;
#   the screws in them come out first); the heatsink and the mount (touching into each other by
#   0.004 mm^3) are one unit, kept; proven optimal. On the bench, the nozzle held (the hot end's
#   largest part): the clips first, then the heater block and the thermistor.
# usage: realcad_bare.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan --json "$data/realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step" > "$scratch/minisb.json" 2> "$scratch/minisb.err"
grep -q "product 'M2x6 SHCS:2': the mesher left 1 face untriangulated at 0.5 rad; meshed again at 1 rad, closed" "$scratch/minisb.err"
grep -q "passes through 'adxl_15mm-1'" "$scratch/minisb.err"
# Single parts and connected states, both given: no plan (proven), and why: the one step there is
# would leave the module in the air.
status=0
"$apart" plan "$data/realcad/MiniSB_adxl_mount_ldo_15mm_c_c.step" --connected --subassemblies=false > "$scratch/minisb-single.txt" 2>/dev/null || status=$?
[ "$status" -eq 4 ]
grep -q "no plan keeps every state connected" "$scratch/minisb-single.txt"
grep -q "taking Strain Relief Plate:1-1 along (0, 0, 1) would leave {MiniSB_adxl_mount_ldo_15mm_c_c (1)-1, adxl_15mm-1, .*} floating" "$scratch/minisb-single.txt"
"$apart" plan --json "$data/realcad/Daylight_Disco_XXL.step" > "$scratch/daylight.json" 2> "$scratch/daylight.err"
grep -q "'JST_XH_S3B-XH-A-1_1x03_P2.50mm_Horizontal-1' overlaps the board 'PCB-1' .*: its pins, soldered through it" "$scratch/daylight.err"
"$apart" plan --json "$data/realcad/Hotend_Mount_Bambu_X1C.step" > "$scratch/hotend.json" 2> "$scratch/hotend.err"
grep -q "'5_clips-1' is named a clip and overlaps '3_riscaldatore-1'" "$scratch/hotend.err"
grep -q "defaults: no plan removes one part at a time and keeps every state connected (proven): planned again with subassembly steps" "$scratch/hotend.err"
/usr/bin/python3 - "$scratch" <<'PY'
import json, sys
d = sys.argv[1]
m = json.load(open(d + "/minisb.json"))
order = [s["part"] for s in m["plan"]["steps"]]
module = ["MiniSB_adxl_mount_ldo_15mm_c_c (1)-1", "adxl_15mm-1", "adxl_screw_spacer:1 (2)-1", "adxl_screw_spacer:2 (2)-1",
          "DIN EN ISO 7049 - ST2.2 x 6.5 - F - Z:1 (2) (1)-1", "DIN EN ISO 7049 - ST2.2 x 6.5 - F - Z:2 (2) (1)-1", "M3x12 BHCS (2)-1"]
steps = m["plan"]["steps"]
assert sorted(order[:2]) == ["M2x6 SHCS:2-1", "M2x6 SHCS:3-1"] and order[3] == "Strain Relief Plate:1-1", order
assert sorted(steps[2]["moving"]) == sorted(module) and steps[2]["motion"] == "(0, 1, 0)", steps[2]
assert m["fixed"] == ["X Carriage:1-1"] and m["stats"]["proven_optimal"] and len(order) == 4, (m["fixed"], m["stats"])
assert m["input"]["defaults"]["connected"] == ["1"] and m["input"]["defaults"]["subassemblies"] == ["1"], m["input"]["defaults"]
assert "units" not in m, m.get("units")
[bench] = m["bench"]
on_bench = [s["part"] for s in bench["plan"]["steps"]]
at = {p: i for i, p in enumerate(on_bench)}
assert bench["after_step"] == 3 and bench["held"] == module[0] and sorted(bench["parts"]) == sorted(module), bench
assert sorted(on_bench) == sorted(module[1:]) and all(len(s["moving"]) == 1 for s in bench["plan"]["steps"]), on_bench
assert at["DIN EN ISO 7049 - ST2.2 x 6.5 - F - Z:1 (2) (1)-1"] < at["adxl_screw_spacer:2 (2)-1"], on_bench  # a screw before its standoff
assert at["DIN EN ISO 7049 - ST2.2 x 6.5 - F - Z:2 (2) (1)-1"] < at["adxl_screw_spacer:1 (2)-1"], on_bench
assert on_bench[-1] == "adxl_15mm-1" and bench["stats"]["proven_optimal"] and "bench" not in bench, bench
print("MiniSB ADXL mount:", ", ".join(order[:2]), "; the module whole; the plate; on the bench:", ", ".join(on_bench))
l = json.load(open(d + "/daylight.json"))
assert "units" not in l and l["fixed"] == ["PCB-1"], (l.get("units"), l["fixed"])
steps = l["plan"]["steps"]
parts = [s["part"] for s in steps]
jst = [s for s in steps if s["part"].startswith("JST_XH")]
assert len(parts) == 49 and all(p.startswith(("LED_WS2812B", "C_0805", "JST_XH")) for p in parts) and l["stats"]["proven_optimal"], parts
assert len(jst) == 2 and all(s["motion"] == "(0, 0, -1)" for s in jst), jst  # out of the board, on the side they stand
print("Daylight: the board stays, every LED and capacitor leaves, the two connectors along the board's normal, proven optimal")
h = json.load(open(d + "/hotend.json"))
steps = h["plan"]["steps"]
at = {s["part"]: i for i, s in enumerate(steps)}
group = [s for s in steps if len(s["moving"]) > 1]
assert len(group) == 1 and sorted(group[0]["moving"]) == ["2_nozzle-1", "3_riscaldatore-1", "4_termistore-1", "5_clips-1"], steps
assert group[0]["motion"] == "(0, 1, 0)", group[0]
assert sorted(at) == ["M3x25 BHCS-1", "M3x25 BHCS-2", group[0]["part"]] and at[group[0]["part"]] == 2, list(at)
assert sorted(i["insert"] for i in h["inserts_seated"]) == ["M3 Threaded Insert-1", "M3 Threaded Insert-2"], h["inserts_seated"]
assert all(i["host"] == "1_dissipatore-1+Hotend_Mount_Bambu_X1C-1" for i in h["inserts_seated"]), h["inserts_seated"]
assert h["input"]["defaults"]["inserts"] == ["stay"], h["input"]["defaults"]
assert h["fixed"] == ["1_dissipatore-1+Hotend_Mount_Bambu_X1C-1"] and h["stats"]["proven_optimal"], (h["fixed"], h["stats"])
assert h["input"]["defaults"]["subassemblies"] == ["1"], h["input"]["defaults"]
[bench] = h["bench"]
on_bench = [s["part"] for s in bench["plan"]["steps"]]
assert bench["held"] == "2_nozzle-1" and on_bench[0] == "5_clips-1" and sorted(on_bench[1:]) == ["3_riscaldatore-1", "4_termistore-1"], bench
assert bench["stats"]["proven_optimal"], bench["stats"]
print("Hotend mount: the hot end (clips, heater block, nozzle, thermistor) leaves whole along +y; proven optimal:", [s["part"] for s in steps])
PY
