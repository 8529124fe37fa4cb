#!/usr/bin/env bash
# Installs the dependencies (Debian packages) and builds apart in Release mode into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"${APART_JOBS:-2}"
