#!/usr/bin/env bash
# Issue 36: a part that leaves only between the finite directions (datasets/slanted-key: a key
# loose in a blind pocket slanted along (1, 1, 2), under a cover; argued in
# tests/step/slanted_key_test.cpp). From the bare STEP file, the CAD and cube directions lift the
# cover and prove that nothing more leaves along them; the defaults then plan again on continuous
# cells, say so and record it (input.defaults.directions), and the key leaves along (1, 1, 2), the
# block kept. Given a direction set, the user's set is final: exit 4, the proof said to hold
# along those directions only; so does apart ndbg.
# usage: slanted_key.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
step="$data/slanted-key/slanted-key.step"
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan --json "$step" > "$scratch/bare.json" 2> "$scratch/bare.err"
grep -q "^defaults: no plan along the CAD and cube directions (proven): planned again on continuous direction cells" "$scratch/bare.err"
set +e
"$apart" plan "$step" --directions cad+cube --base auto > "$scratch/cad.txt" 2>&1
code=$?
set -e
[ "$code" = 4 ] || { echo "expected exit 4 on the CAD directions, got $code"; cat "$scratch/cad.txt"; exit 1; }
grep -q "proven infeasible: no plan exists along these 30 directions" "$scratch/cad.txt"
grep -q "would help: a finite direction set was used: continuous direction cells (--directions continuous) try every direction" "$scratch/cad.txt"
# apart ndbg on the same directions says what holds along them, not "in every direction".
"$apart" ndbg "$step" > "$scratch/ndbg.txt" 2> /dev/null
grep -q "^slanted key-1: blocked in all 30 directions (locally free in 30)" "$scratch/ndbg.txt"
/usr/bin/python3 - "$scratch/bare.json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
assert b["input"]["defaults"]["directions"] == ["continuous"], b["input"]
assert b["fixed"] == ["block-1"], b["fixed"]
steps = [(s["part"], s["direction"]) for s in b["plan"]["steps"]]
assert [p for p, _ in steps] == ["cover-1", "slanted key-1"], steps
assert steps[1][1] == [1, 1, 2], steps
assert b["stats"]["proven_optimal"], b["stats"]
PY
