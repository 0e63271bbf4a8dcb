#!/usr/bin/env bash
# The main command: set up, build, and generate a 3-prompt stream with the shipped model
# (compositional sampling on the CPU), writing joints.npy, motion.bvh and pictures to out/demo.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh --target pcmdm
build/pcmdm generate --model models/default \
  --prompt "walk happily:3" --prompt "wave right hand:2.5" --prompt "bow:2.5" \
  --sampler compositional --steps 20 --seed 0 --render --out out/demo
echo "demo: see out/demo (motion.png, motion.gif, motion.bvh, joints.npy, segments.json)"
