#!/usr/bin/env bash
# Runs every Google Benchmark program and writes its JSON to out/benchmarks/REVISION/, so speed can
# be compared between revisions (e.g. with Google Benchmark's compare.py, or jq). Builds first.
#   bash scripts/benchmarks.sh [--benchmark_filter=REGEX]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
revision=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
dir="out/benchmarks/$revision"
mkdir -p "$dir"
for program in build/experiments/benchmarks/*_benchmark; do
  name=$(basename "$program")
  echo "benchmarks: $name" >&2
  "$program" --benchmark_out="$dir/$name.json" --benchmark_out_format=json "$@" >&2
done
echo "wrote $dir/*.json"
