#!/usr/bin/env bash
# Every `inspect --json`, `ndbg --json` and `plan --json` the shipped datasets give (plans, no plans, two-step
# moves, subassemblies, 2D, a defective assembly) validates against schemas/*.schema.json.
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
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/inspect.schema.json" "${inspected[@]}"
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/plan.schema.json" "${planned[@]}"
"$python" "$source/tests/tools/validate_json.py" "$source/schemas/ndbg.schema.json" "${tables[@]}"
# A plan of schema 2 is read back exactly by explode.
"$apart" explode -q "$data/giri2019-cylinder/assembly.yaml" "$scratch/plan-two-step.json" --out "$scratch/view" > /dev/null
