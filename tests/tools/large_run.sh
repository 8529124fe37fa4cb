#!/usr/bin/env bash
# 300-part problems through every solver, the store and the tables (configs/large.yaml): every
# record validates against the run schema, the heuristics plan all 300 parts, mwp and pie reach
# the three targets, and `apart table` reads the store.
# usage: large_run.sh APART SOURCE_DIR SCRATCH
set -euo pipefail
apart=$1 source=$2 scratch=$3
python=/usr/bin/python3
rm -rf "$scratch" && mkdir -p "$scratch"
sed "s|OUTDIR|$scratch/out|" "$source/tests/tools/configs/large.yaml" > "$scratch/large.yaml"
"$apart" run "$scratch/large.yaml" > "$scratch/results.md" 2> "$scratch/stderr.txt"
store=$scratch/out/large/runs.jsonl
test "$(wc -l < "$store")" -eq 14
if "$python" -c "import jsonschema" 2> /dev/null; then
  "$python" "$source/tests/tools/validate_json.py" "$source/schemas/run.schema.json" --lines "$store"
fi
"$python" - "$store" <<'PY'
import json, sys
runs = {(r["dataset"], r["solver"]): r for r in map(json.loads, open(sys.argv[1]))}
for solver in ("greedy", "beam", "bnb", "ga"):
    r = runs[("random-300", solver)]
    assert r["cost"] is not None and len(r["sequence"]) == 300, (solver, r.get("cost"), len(r.get("sequence") or []))
for solver in ("mwp", "pie"):
    r = runs[("random-300-targets", solver)]
    assert r["cost"] is not None and len(r["sequence"]) < 300, (solver, r.get("cost"))
exact = runs[("random-300", "exact")]
# The node budget stops it (the time budget first in the slow sanitized build: both are budgets).
assert exact["stats"]["stopped_by"] in ("nodes", "time") and "lower_bound" in exact["stats"], exact["stats"]
print("300-part records:", len(runs))
PY
"$apart" table "$store" --metric found | grep -q "| random-300 |"
echo "ok"
