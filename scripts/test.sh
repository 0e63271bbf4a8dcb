#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs the whole suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --with-blender
scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900
