#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The test command (README, .ci/run): installs what is missing, builds, runs every test, then
# builds the unit tests again with address + undefined behaviour sanitizers and runs them, then
# gives each fuzz target a short bounded run.
# Environment: AE_SHARED_DATA (default ../shared/data beside the checkout), AE_SKIP_SANITIZE=1,
# AE_SKIP_FUZZ=1 to leave out the slower stages locally.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
export AE_SHARED_DATA=${AE_SHARED_DATA:-$(cd "$here/.." && pwd)/shared/data}
jobs=$(nproc)
started=$(date +%s)
stage() { printf '\n== %s (%ds)\n' "$*" $(( $(date +%s) - started )); }

stage "set-up and build"
"$here/scripts/setup.sh" "$here/build" -DAE_SHARED_DATA="$AE_SHARED_DATA"

stage "tests"
ctest --test-dir "$here/build" -j "$jobs" --output-on-failure --timeout 600

if [[ ${AE_SKIP_SANITIZE:-0} != 1 ]]; then
  stage "sanitizer build (address + undefined)"
  cmake -S "$here" -B "$here/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DAE_SANITIZE=ON \
        -DAE_BUILD_BENCH=OFF -DAE_SHARED_DATA="$AE_SHARED_DATA" > /dev/null
  cmake --build "$here/build-asan" -j "$jobs"
  stage "unit tests under sanitizers"
  # llvmpipe's own allocations are not ours to chase: leak checking stays off, everything else on.
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$here/build-asan" -j "$jobs" --output-on-failure --timeout 900 -LE slow
fi

if [[ ${AE_SKIP_FUZZ:-0} != 1 && -x "$here/tests/fuzz/run_fuzzers.sh" ]]; then
  stage "fuzzers (bounded)"
  "$here/tests/fuzz/run_fuzzers.sh" "$here/build-fuzz" 5
fi

stage "all tests passed"
