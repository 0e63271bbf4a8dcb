#!/usr/bin/env bash
# The test command: installs what is missing (Debian packages, the viewer's npm packages), builds,
# and runs the whole suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --with-blender --with-chromium
if [ ! -d web/node_modules/playwright-core ] || [ ! -d web/node_modules/gltf-validator ]; then
  (cd web && npm ci --no-audit --no-fund) || echo "test.sh: warning: npm ci failed; the browser test will skip" >&2
fi
scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900
