#!/usr/bin/env bash
# Runs every Google Benchmark program and writes its JSON to out/benchmarks/REVISION/, so speed can
# be compared between revisions (e.g. with Google Benchmark's compare.py, or jq), and the same as
# Markdown tables (tables.md, scripts/benchmark_tables.py). Builds first.
#   bash scripts/benchmarks.sh [--benchmark_filter=REGEX]
#   bash scripts/benchmarks.sh --docs   # the docs' generated tables: docs/reference/benchmarks.md
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
revision=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
dir="out/benchmarks/$revision"
mkdir -p "$dir"
if [ "${1:-}" = "--docs" ]; then
  # The real STEP files from bare commands and the grid from generator to checked plan: the timings
  # docs/commands.md and docs/planning.md cite.
  build/experiments/benchmarks/realcad_benchmark --benchmark_filter=bare_step \
    --benchmark_out="$dir/realcad_benchmark.json" --benchmark_out_format=json >&2
  build/experiments/benchmarks/scale_benchmark \
    --benchmark_out="$dir/scale_benchmark.json" --benchmark_out_format=json >&2
  # Continuous cells on tessellated CAD against the mesh engine on the CAD and cube directions
  # (issue 36's targets, docs/blocking.md).
  build/experiments/benchmarks/cad_cells_benchmark \
    --benchmark_out="$dir/cad_cells_benchmark.json" --benchmark_out_format=json >&2
  python3 scripts/benchmark_tables.py docs/reference/benchmarks.md "Benchmarks (revision $revision)" \
    "$dir/realcad_benchmark.json" "$dir/scale_benchmark.json" "$dir/cad_cells_benchmark.json"
  echo "wrote docs/reference/benchmarks.md"
  exit 0
fi
for program in build/experiments/benchmarks/*_benchmark; do
  name=$(basename "$program")
  echo "benchmarks: $name" >&2
  "$program" --benchmark_out="$dir/$name.json" --benchmark_out_format=json "$@" >&2
done
python3 scripts/benchmark_tables.py "$dir/tables.md" "Benchmarks (revision $revision)" "$dir"/*_benchmark.json
echo "wrote $dir/*.json and $dir/tables.md"
