#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) into build-fuzz/ and runs each for SECONDS
# (default 60) on its committed seed corpus. New inputs go to build-fuzz/corpus/<target>/ (not
# committed), crashes to build-fuzz/findings/<target>/, logs to build-fuzz/logs/<target>.log.
# Prints one line per target: executions, coverage (edges), corpus size, findings. Exit 1 when any
# target found one.
# JOBS=N runs N targets at once (one core each; default 1). MERGE=1 afterwards merges what each run
# grew into the committed corpus fuzz/corpus/<target>/ with libFuzzer's -merge=1: only inputs that
# add coverage are kept (named by their SHA-1), so the corpus stays small enough to commit.
# Usage: [JOBS=N] [MERGE=1] scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 60 bvh npy
# Reproduce a finding: build-fuzz/fuzz/fuzz_<target> build-fuzz/findings/<target>/crash-...
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
all=(bvh gltf npy npz safetensors checkpoint babel_json dataset_file prompt_json http_request http_framing wordnet)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
command -v clang++ >/dev/null || { echo "fuzz.sh: needs clang++ (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }

cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DPCMDM_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz --target fuzz fuzz_make_seeds -j"$(nproc)" >/dev/null
mkdir -p build-fuzz/logs

jobs=${JOBS:-1}
fuzz_one() {
  local t=$1
  local seeds=fuzz/corpus/$t work=build-fuzz/corpus/$t findings=build-fuzz/findings/$t log=build-fuzz/logs/$t.log
  mkdir -p "$work" "$findings"
  # A single allocation over 256 MiB from an input of at most 64 KiB is a finding: sizes must be
  # checked against the bytes that are there (docs/RELIABILITY.md, "Size limits").
  local rc=0
  build-fuzz/fuzz/fuzz_"$t" "$work" "$seeds" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=256 -artifact_prefix="$findings/" -print_final_stats=1 \
    >"$log" 2>&1 || rc=$?
  if [ "${MERGE:-0}" = 1 ] && [ "$rc" -eq 0 ]; then
    build-fuzz/fuzz/fuzz_"$t" -merge=1 -max_len=65536 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=256 \
      "$seeds" "$work" >"build-fuzz/logs/$t.merge.log" 2>&1 || rc=$?
  fi
  local execs cov units found
  execs=$(awk '/stat::number_of_executed_units/ {print $NF}' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  units=$(find "$work" -type f | wc -l)
  found=$(find "$findings" -type f | wc -l)
  echo "fuzz $t: ${seconds}s, ${execs:-?} executions, coverage ${cov:-?} edges, corpus $units" \
    "(committed $(find "$seeds" -type f | wc -l)), findings $found (exit $rc)"
  [ "$rc" -eq 0 ] && [ "$found" -eq 0 ]
}

status=0
running=0
for t in "${targets[@]}"; do
  [ -d "fuzz/corpus/$t" ] || { echo "fuzz.sh: no seed corpus fuzz/corpus/$t" >&2; exit 2; }
done
for t in "${targets[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n || status=1
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
