#!/usr/bin/env bash
# On a machine with an NVIDIA GPU and PyTorch (pip or conda) installed: builds pcmdm against that
# PyTorch's CUDA LibTorch, runs the tests that can use the GPU on it, and runs `pcmdm bench
# --device cuda` (and the CPU bench for the ratio). Results go to gpu-check/ (log + bench tables).
# Usage: scripts/gpu-check.sh [--quick]
set -euo pipefail
cd "$(dirname "$0")/.."
quick=""
for arg in "$@"; do
  case "$arg" in
    --quick) quick="--quick" ;;
    *) echo "gpu-check.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done
out=gpu-check
mkdir -p "$out"
log="$out/log.txt"
: > "$log"
say() { echo "$@" | tee -a "$log"; }

python=${PYTHON:-python3}
if ! prefix=$("$python" -c 'import torch; print(torch.utils.cmake_prefix_path)' 2>/dev/null); then
  echo "gpu-check.sh: '$python -c \"import torch\"' failed: install PyTorch with CUDA first (or set PYTHON)" >&2
  exit 1
fi
read -r torch_version cuda_version cuda_ok abi < <("$python" -c \
  'import torch; print(torch.__version__, torch.version.cuda, torch.cuda.is_available(), int(torch._C._GLIBCXX_USE_CXX11_ABI))')
say "PyTorch $torch_version, CUDA $cuda_version, GPU available: $cuda_ok, C++11 ABI: $abi"
command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee -a "$log"
if [ "$cuda_ok" != "True" ]; then
  echo "gpu-check.sh: this PyTorch sees no CUDA device" >&2
  exit 1
fi
if [ "$abi" != "1" ]; then
  # Debian's GoogleTest and the other C++ libraries are built with the C++11 ABI; a pre-cxx11 LibTorch
  # cannot link with them.
  echo "gpu-check.sh: this PyTorch uses the pre-C++11 ABI; use a cxx11-ABI build (PyTorch >= 2.7 wheels are)" >&2
  exit 1
fi

scripts/setup.sh
build=build-cuda
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" 2>&1 | tail -n 3 | tee -a "$log"
# Everything is compiled (the check that the code builds against a CUDA LibTorch); the suites whose
# tests take PCMDM_TEST_DEVICE=cuda are then run on the GPU. The whole suite: ctest in $build.
cmake --build "$build" -j"$(nproc)" 2>&1 | tail -n 2 | tee -a "$log"
say "== tests on cuda (model, diffusion)"
for suite in test_model test_diffusion; do
  (cd "$build" && PCMDM_TEST_DEVICE=cuda "./$suite" --gtest_brief=1) 2>&1 | tail -n 5 | tee -a "$log"
done

# The CPU bench only at 50 steps: its 1000-step reference loop alone takes many minutes.
say "== pcmdm bench --device cuda $quick"
"$build/pcmdm" bench --device cuda $quick 2>&1 | tee "$out/bench_cuda.md" | tee -a "$log"
say "== pcmdm bench --device cpu --steps 50 (same machine, for the ratio)"
"$build/pcmdm" bench --device cpu --steps 50 --model "" 2>&1 | tee "$out/bench_cpu.md" | tee -a "$log"

say "== generate on cuda: the README's 3-prompt stream, 50 steps"
/usr/bin/time -v "$build/pcmdm" generate --model models/default --device cuda --steps 50 --sampler compositional \
  --prompt "walk happily:3" --prompt "wave right hand:3" --prompt "bow:2" --out "$out/generate" 2>&1 | \
  grep -E "Elapsed|Maximum resident|wrote|sampled" | tee -a "$log"
say "gpu-check: done; record $out/bench_cuda.md in docs/PERFORMANCE.md with the machine's name"
