#!/usr/bin/env bash
# Runs every Google Benchmark program and writes its JSON to out/benchmarks/REVISION/, so speed can
# be compared between revisions (e.g. with Google Benchmark's compare.py, or jq), and the same as
# Markdown tables (tables.md, scripts/benchmark_tables.py). Builds first.
#   bash scripts/benchmarks.sh [--benchmark_filter=REGEX]
#   bash scripts/benchmarks.sh --docs   # the runs the docs cite: kept in docs/reference/data/, then
#                                       # docs/reference/benchmarks.md and every page's marked tables
#                                       # written from them (scripts/doc_tables.py); about 45 minutes
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
revision=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
# The code measured, not the docs: uncommitted changes to what is built mark the revision.
git diff --quiet HEAD -- lib tools runtime experiments python CMakeLists.txt cmake 2>/dev/null || revision="$revision+changes"
dir="out/benchmarks/$revision"
mkdir -p "$dir"
docs=0
if [ "${1:-}" = "--docs" ]; then docs=1; shift; fi
for program in build/experiments/benchmarks/*_benchmark; do
  name=$(basename "$program")
  echo "benchmarks: $name" >&2
  "$program" --benchmark_context=revision="$revision" --benchmark_out="$dir/$name.json" --benchmark_out_format=json "$@" >&2
done
if [ "$docs" = 1 ]; then
  # A stick maze's peak memory is the process's: each case again in a process of its own, which
  # the tables read in place of the whole run's (scripts/benchmark_data.py).
  for case in 4/1 4/0 8/1 16/1 32/1; do
    build/experiments/benchmarks/blocking_benchmark --benchmark_filter="^BM_Cones_StickMaze/$case/" --benchmark_context=revision="$revision" \
      --benchmark_out="$dir/blocking_benchmark.stick_maze_${case/\//_}.json" --benchmark_out_format=json >&2
  done
  rm -rf docs/reference/data
  mkdir -p docs/reference/data
  cp "$dir"/*.json docs/reference/data/
  python3 scripts/benchmark_tables.py docs/reference/benchmarks.md "Benchmarks" \
    docs/reference/data/*_benchmark.json
  python3 scripts/doc_tables.py fill docs/reference/data README.md docs/*.md
  echo "wrote docs/reference/data/, docs/reference/benchmarks.md and the docs' tables" >&2
  exit 0
fi
python3 scripts/benchmark_tables.py "$dir/tables.md" "Benchmarks (revision $revision)" "$dir"/*_benchmark.json
echo "wrote $dir/*.json and $dir/tables.md"
