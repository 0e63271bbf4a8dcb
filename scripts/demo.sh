#!/usr/bin/env bash
# The main command: set up, build, prepare the shared Bandai data and print its summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh --target pcmdm
shared=${PCMDM_SHARED:-../shared}
mkdir -p out
build/pcmdm prepare --dataset bandai --root "$shared/data/bandai" --out out/bandai.pcd
