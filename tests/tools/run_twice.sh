#!/usr/bin/env bash
# Runs an experiment config twice and checks that the records agree except for the timings.
# usage: run_twice.sh APART CONFIG_TEMPLATE DATA_DIR SCRATCH
set -euo pipefail
apart=$1 template=$2 data=$3 scratch=$4
rm -rf "$scratch" && mkdir -p "$scratch"
for run in a b; do
  sed "s|OUTDIR|$scratch/$run|; s|DATA|$data|g" "$template" > "$scratch/config-$run.yaml"
  "$apart" run "$scratch/config-$run.yaml" > "$scratch/stdout-$run.md" 2> "$scratch/stderr-$run.txt"
done
# Columns without times: everything but seconds_to_first, seconds_to_best, seconds, table_seconds.
strip() { cut -d, -f1-18,22-23,25- "$1"; }
diff <(strip "$scratch/a/small/runs.csv") <(strip "$scratch/b/small/runs.csv")
grep -q "| screw | exact | 2.000 |" "$scratch/a/small/results.md"
test "$(wc -l < "$scratch/a/small/runs.csv")" -eq 7
echo "identical records in both runs"
