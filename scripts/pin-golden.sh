#!/usr/bin/env bash
# Records what `pcmdm generate` writes for one fixed stream and seed with each sampler on the
# shipped model (one thread), as pinned by tests/cli/golden_output_test.cpp: the SHA-256 of
# joints.npy and motion.bvh per sampler, the CPU they were recorded on, and each sampler's
# joints.npy (the numeric fallback on another CPU, where OpenBLAS may pick other kernels).
# Run it only when an output is meant to change (a new shipped model, a deliberate fix), and say
# why in the commit. Usage: scripts/pin-golden.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=tests/cli/golden
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')
flags=$(grep -m1 '^flags' /proc/cpuinfo | tr ' ' '\n' | grep -E '^(avx|avx2|fma|avx512f)$' | sort | tr '\n' ' ' | sed 's/ $//')
{
  echo "# Pinned by scripts/pin-golden.sh; read by tests/cli/golden_output_test.cpp."
  echo "cpu $cpu | $flags"
  for s in independent autoregressive inpainting compositional; do
    PCMDM_THREADS=1 "$build"/pcmdm generate --model models/default --prompt 'walk forward:2' \
      --prompt 'wave right hand:1.5' --prompt 'bow:2' --sampler "$s" --steps 8 --seed 11 --quiet \
      --out "$work/$s" >/dev/null
    cp "$work/$s/joints.npy" "$out/$s-joints.npy"
    echo "$s joints.npy $(sha256sum "$work/$s/joints.npy" | cut -d' ' -f1)"
    echo "$s motion.bvh $(sha256sum "$work/$s/motion.bvh" | cut -d' ' -f1)"
  done
} > "$out/pins.txt"
cat "$out/pins.txt"
