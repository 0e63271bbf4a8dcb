#!/usr/bin/env bash
# Rebuilds the viewer into web/dist (committed, so that `pcmdm serve` works offline with no npm):
# three.js from npm, bundled and minified by esbuild. Needs node and npm.
set -euo pipefail
cd "$(dirname "$0")"
if [ ! -d node_modules/three ] || [ ! -d node_modules/esbuild ]; then
  npm ci --no-audit --no-fund || npm install --no-audit --no-fund
fi
mkdir -p dist
npx esbuild src/main.js --bundle --minify --format=esm --target=es2020 --legal-comments=external \
  --outfile=dist/viewer.js
cp src/index.html src/style.css dist/
echo "web/build.sh: wrote $(ls dist | tr '\n' ' ')($(du -ch dist/* | tail -1 | cut -f1))"
