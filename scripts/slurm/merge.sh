#!/usr/bin/env bash
# Joins the shards of a Slurm sweep (sweep.sbatch) into OUT/NAME/runs.jsonl and prints the cost
# table, as one machine's `apart run CONFIG` would have.
# usage: merge.sh CONFIG OUT [APART]
set -euo pipefail
config=$1 out=$2 apart=${3:-build/tools/apart}
name=$(sed -n 's/^name:[[:space:]]*//p' "$config" | head -n 1)
shopt -s nullglob
stores=("$out"/shard-*/"$name"/runs.jsonl)
[ "${#stores[@]}" -gt 0 ] || { echo "merge.sh: no shard stores under $out/shard-*/$name/" >&2; exit 2; }
mkdir -p "$out/$name"
"$apart" merge "$out/$name/runs.jsonl" "${stores[@]}"
"$apart" table "$out/$name/runs.jsonl"
