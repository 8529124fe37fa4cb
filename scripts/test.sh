#!/usr/bin/env bash
# The test command: install, build, run every test with ctest. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build -j"${APART_JOBS:-2}" --output-on-failure --timeout 900
