#!/usr/bin/env bash
# Khronos' glTF validator (npm gltf-validator, installed with the viewer) on the exploded views of
# a 3D and a two-step plan: no errors. Skips (exit 77) where the viewer was not built (no npm).
# usage: validate_gltf.sh APART DATA_DIR VIEWER_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 viewer=$3 scratch=$4
if [ ! -f "$viewer/node_modules/gltf-validator/package.json" ] || ! command -v node > /dev/null; then
  echo "SKIPPED: the glTF validator is not installed (npm missing when apart was built)"; exit 77
fi
rm -rf "$scratch" && mkdir -p "$scratch"
"$apart" plan --json "$data/box-stack/assembly.yaml" > "$scratch/stack.json" 2>/dev/null
"$apart" explode "$data/box-stack/assembly.yaml" "$scratch/stack.json" --out "$scratch/stack" > /dev/null
node "$viewer/validate-gltf.mjs" "$scratch/stack/exploded.gltf"
"$apart" plan --json "$data/giri2019-cylinder/assembly.yaml" --axes --two-step --solver exact --objective removals > "$scratch/cylinder.json" 2>/dev/null
"$apart" explode "$data/giri2019-cylinder/assembly.yaml" "$scratch/cylinder.json" --out "$scratch/cylinder" > /dev/null
node "$viewer/validate-gltf.mjs" "$scratch/cylinder/exploded.gltf"
