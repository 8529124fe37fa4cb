#!/usr/bin/env bash
# Every `inspect --json`, `ndbg --json`, `plan --json` and `precedence --json` the shipped datasets give (plans,
# no plans, two-step moves, subassemblies, budget stops, 2D, a defective assembly, every graph), a table as
# JSON and the run records of a small `apart run` validate against schemas/*.schema.json.
# usage: json_schemas.sh APART SOURCE_DIR SCRATCH
set -euo pipefail
apart=$1 source=$2 scratch=$3
python=/usr/bin/python3
if ! "$python" -c "import jsonschema" 2> /dev/null; then echo "SKIPPED: python3-jsonschema is not installed"; exit 77; fi
data=$source/datasets
rm -rf "$scratch" && mkdir -p "$scratch"
printf 'units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[2,2,2]]\n  - name: b\n    box: [[1,0,0],[3,2,2]]\n' > "$scratch/overlap.yaml"
inspected=() planned=() tables=()
for f in "$data"/*/assembly.yaml "$scratch/overlap.yaml"; do
  out="$scratch/inspect-$(basename "$(dirname "$f")").json"
  "$apart" inspect --json -q "$f" > "$out" || [ $? -eq 1 ]  # 1: defects, still a report
  inspected+=("$out")
done
# Overlap classes and units (issue 35): the two boxes as a unit; a bare STEP file with its defaults.
"$apart" inspect --json -q --overlaps units "$scratch/overlap.yaml" > "$scratch/inspect-units.json"
# (STEP through OpenCASCADE: its caches read as leaks under LeakSanitizer, as scripts/sanitize.sh says;
# leak checks off for these two commands alone, ignored outside a sanitizer build.)
nostepleaks=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0
ASAN_OPTIONS=$nostepleaks "$apart" inspect --json -q "$data/step-multi-file/assembly.step" > "$scratch/inspect-step-defaults.json"
inspected+=("$scratch/inspect-units.json" "$scratch/inspect-step-defaults.json")
for f in "$data"/{box-stack,peg-blind-hole,interlocked-three,2d-peg-in-slot,l-in-slot}/assembly.yaml; do
  out="$scratch/ndbg-$(basename "$(dirname "$f")").json"
  "$apart" ndbg --json -q "$f" > "$out"
  tables+=("$out")
done
"$apart" ndbg --json -q --axes "$data/box-stack/assembly.yaml" > "$scratch/ndbg-axes.json" && tables+=("$scratch/ndbg-axes.json")
plan() {  # NAME ARGS...
  local name=$1; shift
  "$apart" plan --json -q "$@" > "$scratch/plan-$name.json" || [ $? -eq 4 ]  # 4: no plan, still a document
  planned+=("$scratch/plan-$name.json")
}
plan stack "$data/box-stack/assembly.yaml"
plan interlocked "$data/interlocked-three/assembly.yaml"
plan two-step "$data/giri2019-cylinder/assembly.yaml" --axes --two-step --solver exact --objective removals
plan subassemblies "$data/giri2019-cylinder/assembly.yaml" --axes --solver ga --seed 3
plan flat "$data/2d-peg-in-slot/assembly.yaml"
plan precedence "$data/srinivasan2000/fig03-machine-vice.yaml" --solver mwp
plan budget "$data/giri2019-cylinder/assembly.yaml" --solver bnb --node-limit 1
plan budget-exact "$data/giri2019-cylinder/assembly.yaml" --solver exact --node-limit 3
plan tool-changes "$data/box-stack/assembly.yaml" --objective tool-changes
plan units "$scratch/overlap.yaml" --overlaps units  # the two boxes as one unit
ASAN_OPTIONS=$nostepleaks plan step-defaults "$data/step-multi-file/assembly.step"  # a bare STEP input: input.defaults
graphs=()
graph() {  # NAME ARGS...
  local name=$1; shift
  "$apart" precedence --json -q "$@" > "$scratch/graph-$name.json"
  graphs+=("$scratch/graph-$name.json")
}
cyl=$data/giri2019-cylinder/assembly.yaml
graph contact "$cyl" --graph contact
graph dbg "$data/box-stack/assembly.yaml" --graph dbg --direction 0,0,1
graph ndbg "$data/interlocked-three/assembly.yaml" --graph ndbg
graph influence "$data/srinivasan2000/fig03-machine-vice.yaml" --graph influence
graph andor "$data/box-stack/assembly.yaml" --graph andor --scope local
graph interference "$cyl" --graph interference
graph subassemblies "$cyl" --graph subassemblies --axes
graph interlocked "$data/interlocked-three/assembly.yaml" --graph subassemblies
graph visibility "$cyl" --graph visibility
# A small experiment: its run records, and a table of them as JSON.
printf 'name: schemas\noutput: %s\ndatasets:\n  - {name: stack, file: %s}\n  - {name: precedence-9, generate: {family: random_precedence, parts: 9, seed: 2}}\nsolvers:\n  - {solver: exact}\n  - {solver: bnb, params: {stop_at_first: 1}}\n  - {solver: ga}\nseeds: [1, 2]\n' \
  "$scratch/run" "$data/box-stack/assembly.yaml" > "$scratch/run.yaml"
"$apart" run -q --fresh "$scratch/run.yaml" > /dev/null
"$apart" table "$scratch/run/schemas/runs.jsonl" --metric cost --format json > "$scratch/table-cost.json"
"$apart" table "$scratch/run/schemas/runs.jsonl" --metric gap --rows solver_name --cols seed --format json > "$scratch/table-gap.json"
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/inspect.schema.json" "${inspected[@]}"
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/plan.schema.json" "${planned[@]}"
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/ndbg.schema.json" "${tables[@]}"
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/precedence.schema.json" "${graphs[@]}"
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/table.schema.json" "$scratch"/table-*.json
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/run.schema.json" --lines "$scratch/run/schemas/runs.jsonl"
# A budget stop proves a lower bound no greater than the plan's cost; a finished exact run proves the cost.
"$python" - "$scratch/plan-budget-exact.json" "$scratch/plan-stack.json" <<'PY'
import json, sys
stopped, finished = (json.load(open(p)) for p in sys.argv[1:])
assert stopped["stats"]["stopped_by"] == "nodes" and "lower_bound" in stopped["stats"], stopped["stats"]
if stopped["plan"]: assert stopped["stats"]["lower_bound"] <= stopped["plan"]["cost"] + 1e-9
assert finished["stats"]["lower_bound"] == finished["plan"]["cost"], finished["stats"]
PY
# A plan of schema 2 is read back exactly by explode.
"$apart" explode -q "$data/giri2019-cylinder/assembly.yaml" "$scratch/plan-two-step.json" --out "$scratch/view" > /dev/null
