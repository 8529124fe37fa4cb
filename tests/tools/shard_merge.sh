#!/usr/bin/env bash
# Shard 1/2 + shard 2/2, merged, equal one run of the whole grid; the gap table is the golden one.
# usage: shard_merge.sh APART CONFIG_TEMPLATE DATA_DIR SCRATCH GOLDEN
set -euo pipefail
apart=$1 template=$2 data=$3 scratch=$4 golden=$5
rm -rf "$scratch" && mkdir -p "$scratch"
for run in one shard1 shard2; do
  sed "s|OUTDIR|$scratch/$run|; s|DATA|$data|g" "$template" > "$scratch/$run.yaml"
done
"$apart" run "$scratch/one.yaml" > /dev/null 2>&1
"$apart" run --shard 1/2 "$scratch/shard1.yaml" > /dev/null 2>&1
"$apart" run --shard 2/2 "$scratch/shard2.yaml" > /dev/null 2>&1
test "$(wc -l < "$scratch/shard1/grid/runs.jsonl")" -eq 4
"$apart" merge "$scratch/merged.jsonl" "$scratch/shard1/grid/runs.jsonl" "$scratch/shard2/grid/runs.jsonl"
for metric in cost nodes_expanded proven_optimal; do
  diff <("$apart" table "$scratch/one/grid/runs.jsonl" --metric $metric --format csv) \
       <("$apart" table "$scratch/merged.jsonl" --metric $metric --format csv)
done
"$apart" table "$scratch/merged.jsonl" --metric gap > "$scratch/gap.md"
diff "$golden" "$scratch/gap.md"
"$apart" table "$scratch/merged.jsonl" --metric cost --format latex | grep -q 'begin{tabular}'
echo "shards merged equal one run; gap table as golden"
