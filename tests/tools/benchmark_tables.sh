#!/usr/bin/env bash
# The generated benchmark tables: a table per family, times in their units, counters as columns,
# aggregates left out (they repeat the runs).
# usage: benchmark_tables.sh SOURCE_DIR SCRATCH
set -euo pipefail
src=$1 out=$2/benchmarks.md
mkdir -p "$2"
python3 "$src/scripts/benchmark_tables.py" "$out" "Sample" "$src/tests/tools/benchmarks/sample.json"
cat "$out"
grep -qx '### bare_step' "$out"
grep -qx '2026-12-24T08:00:00+00:00 on ci, 2 CPUs.' "$out"
grep -qx '| benchmark | wall | CPU | parts | steps | proven | units |' "$out"
grep -qx '| bare_step/As1 | 1.52 s | 1.48 s | 18 | 17 | 1 | 0 |' "$out"
grep -qx '| bare_step/Bowden | 19.7 s | 19 s | 20 | -1 | 1 | 2 |' "$out"
grep -qx '| BM_GridToGreedyPlan/10 | 690 ms | 700 ms | 1000 |' "$out"
! grep -q '_mean' "$out"
