#!/usr/bin/env bash
# A result store exported as OMPL benchmark logs loads with OMPL's own ompl_benchmark_statistics
# (Debian's ompl-demos) into the SQLite database Planner Arena reads: every run, every solver
# entry as a planner, apart's properties as columns. Skips (exit 77) without OMPL's script.
# usage: ompl_export.sh APART CONFIG_TEMPLATE DATA_DIR SCRATCH
set -euo pipefail
apart=$1 template=$2 data=$3 scratch=$4
command -v ompl_benchmark_statistics > /dev/null || { echo "SKIPPED: ompl_benchmark_statistics is not installed (apt-get install ompl-demos)"; exit 77; }
rm -rf "$scratch" && mkdir -p "$scratch"
sed "s|OUTDIR|$scratch/out|; s|DATA|$data|g" "$template" > "$scratch/small.yaml"
"$apart" run -q "$scratch/small.yaml" > /dev/null
"$apart" export-ompl "$scratch/out/small/runs.jsonl" "$scratch/logs"
(cd "$scratch" && ompl_benchmark_statistics -d "$scratch/bench.db" "$scratch"/logs/*.log > "$scratch/statistics.txt" 2>&1) \
  || { cat "$scratch/statistics.txt"; exit 1; }
/usr/bin/python3 - "$scratch/bench.db" "$scratch/out/small/runs.jsonl" <<'PY'
import json, sqlite3, sys
db, store = sqlite3.connect(sys.argv[1]), [json.loads(line) for line in open(sys.argv[2])]
runs = db.execute("SELECT count(*) FROM runs").fetchone()[0]
assert runs == len(store), (runs, len(store))
experiments = sorted(r[0] for r in db.execute("SELECT name FROM experiments"))
assert experiments == ["small-screw", "small-stack"], experiments
planners = sorted({r[0] for r in db.execute("SELECT name FROM plannerConfigs")})
assert planners == sorted({r["solver_name"] for r in store}), planners
# The exact solver's runs are solved, proven optimal, at gap 0; costs are the store's.
rows = db.execute("SELECT r.solved, r.proven_optimal, r.gap, r.cost FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                  "WHERE p.name = 'exact'").fetchall()
assert rows and all(s == 1 and p == 1 and g == 0 for s, p, g, _ in rows), rows
assert sorted(round(c, 9) for *_, c in rows) == sorted(round(r["cost"], 9) for r in store if r["solver_name"] == "exact"), rows
print("OMPL's parser read %d runs of %d planners in %s" % (runs, len(planners), ", ".join(experiments)))
PY
