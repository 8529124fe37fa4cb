#!/usr/bin/env bash
# One shard of an experiment sweep as a Slurm job-array task: task K of N runs every N-th run of
# the config's grid (apart run --shard K/N) into its own store, OUT/shard-K/NAME/runs.jsonl.
# Submit from the repository (paths in configs are relative to it), then join with merge.sh:
#
#   sbatch --array=1-8 --wait scripts/slurm/sweep.sbatch papers/shootout/shootout.yaml out/sweep
#   bash scripts/slurm/merge.sh papers/shootout/shootout.yaml out/sweep
#
# Arguments: CONFIG OUT [APART] (APART defaults to build/tools/apart). Any --array range works:
# tasks are numbered from the array's first index.
#SBATCH --job-name=apart-sweep
#SBATCH --output=slurm-apart-%A_%a.out
#SBATCH --cpus-per-task=1
set -euo pipefail
config=$1 out=$2 apart=${3:-build/tools/apart}
: "${SLURM_ARRAY_TASK_ID:?submit as a job array (sbatch --array=1-N)}"
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
n=${SLURM_ARRAY_TASK_COUNT:-1}
echo "apart sweep: task $k of $n on $(hostname -s): $config" >&2
exec "$apart" run "$config" --shard "$k/$n" --output "$out/shard-$k"
