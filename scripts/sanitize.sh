#!/usr/bin/env bash
# The plain-C++ test suites (motion, io, data, render, export) built with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DPCMDM_SANITIZE=ON) into build-asan/, and run. The LibTorch suites
# are left out: an ASan build of them does not fit CI's time (docs/RELIABILITY.md, "Sanitizers").
# Usage: scripts/sanitize.sh
set -euo pipefail
cd "$(dirname "$0")/.."
suites=(motion io data render export)
targets=()
for s in "${suites[@]}"; do targets+=("test_$s"); done
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPCMDM_SANITIZE=ON >/dev/null
cmake --build build-asan --target "${targets[@]}" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for s in "${suites[@]}"; do
  start=$SECONDS
  if build-asan/test_"$s" --gtest_brief=1; then
    echo "sanitize.sh: test_$s passed under ASan + UBSan ($((SECONDS - start)) s)"
  else
    echo "sanitize.sh: test_$s FAILED under ASan + UBSan" >&2
    status=1
  fi
done
exit $status
