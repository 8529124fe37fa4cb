#!/usr/bin/env bash
# The main job: install, build, then run the experiment config experiments/costa2018.yaml, the
# Costa et al. 2018 starter-motor reproduction (4 datasets x 7 solvers). Records go to
# out/costa2018/ (runs.csv, runs.jsonl, results.md); the Markdown table is printed on stdout.
# (scripts/inspect-datasets.sh runs apart inspect and apart ndbg on every shipped dataset.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/tools/apart run experiments/costa2018.yaml
