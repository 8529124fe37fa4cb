#!/usr/bin/env bash
# Bundles viewer.js with three.js (npm registry, versions pinned by package-lock.json) into one
# classic script that a page opened from disk can run: OUT/apart-viewer.js, with three.js's
# license beside it (OUT/three.js-LICENSE). usage: build.sh OUT_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$1
mkdir -p "$out"
cp "$here/package.json" "$here/package-lock.json" "$here/viewer.js" "$here/validate-gltf.mjs" "$out/"
cd "$out"
npm ci --no-audit --no-fund --loglevel=error
node_modules/.bin/esbuild viewer.js --bundle --format=iife --minify --legal-comments=inline \
  --log-level=warning --outfile="$out/apart-viewer.js"
cp node_modules/three/LICENSE "$out/three.js-LICENSE"
