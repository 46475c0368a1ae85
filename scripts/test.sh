#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The test command (README, .ci/run): installs what is missing, builds with warnings as errors,
# checks that every third-party test peer works, runs every test, lints the change, configures
# each supported build option once and builds what it changes, then builds the unit tests again with address +
# undefined behaviour sanitizers and runs them, then gives each fuzz target a short bounded run.
# Environment: AE_SHARED_DATA (default ../shared/data beside the checkout); AE_SKIP_OPTIONS=1,
# AE_SKIP_SANITIZE=1, AE_SKIP_FUZZ=1 to leave out the slower stages locally. Under CI=true a test
# whose peer (mbpoll, socat, pymodbus, poppler-utils, olad, chromium, chromedriver, selenium,
# systemd-analyze, edutainer-sim) is missing fails, not skips.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
export AE_SHARED_DATA=${AE_SHARED_DATA:-$(cd "$here/.." && pwd)/shared/data}
jobs=$(nproc)
started=$(date +%s)
stage() { printf '\n== %s (%ds)\n' "$*" $(( $(date +%s) - started )); }

# A compiler cache inside build/: the option builds below compile most files exactly as build/
# did (paths made relative to the checkout), so they take seconds instead of minutes.
export CCACHE_BASEDIR="$here" CCACHE_DIR="$here/build/.ccache" CCACHE_MAXSIZE=5G
# (setup.sh installs ccache before it configures.)
launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

stage "set-up and build (warnings are errors)"
"$here/scripts/setup.sh" "$here/build" -DAE_SHARED_DATA="$AE_SHARED_DATA" -DAE_WARNINGS_AS_ERRORS=ON "${launcher[@]}"

stage "third-party test peers"
peers_ok=1
peer() {  # peer NAME COMMAND...: the peer works when COMMAND succeeds
  local name=$1
  shift
  if "$@" > /dev/null 2>&1; then echo "peer ok: $name"; else echo "peer MISSING: $name (failed: $*)" >&2; peers_ok=0; fi
}
peer pymodbus /usr/bin/python3 -c 'import pymodbus.client, pymodbus.server'
peer mbpoll mbpoll -h
peer socat socat -V
peer poppler-utils pdfinfo -v
peer olad olad --version
peer chromium chromium --version
peer chromedriver chromedriver --version
peer selenium /usr/bin/python3 -c 'import selenium.webdriver'
peer systemd-analyze systemd-analyze --version
((peers_ok)) || { echo "test: a test peer is missing: run scripts/setup.sh as root" >&2; exit 1; }

stage "tests"
ctest --test-dir "$here/build" -j "$jobs" --output-on-failure --timeout 600

stage "lint (changed files, include rules)"
"$here/scripts/lint.sh" --build-dir "$here/build"

if [[ ${AE_SKIP_OPTIONS:-0} != 1 ]]; then
  # Every supported option off from the default once, into build-opt-GROUP: configure the whole
  # tree (no tests, no benchmarks) and build, with warnings as errors, the targets whose code the
  # options change (the rest compiles the same as in build/), so this stays cheap. Options of one
  # family are off together, since every disabled stub of the family still compiles; eight
  # separate option builds took a quarter of the CI run.
  declare -A group_options=(
    [transports]="AE_WITH_HIDAPI AE_WITH_LIBUSB AE_WITH_MODBUS AE_WITH_OLA"
    [osmesa]="AE_WITH_OSMESA"
    [sim]="AE_BUILD_SIM"
    [daemon]="AE_WITH_HTTP AE_WITH_SYSTEMD"
  )
  declare -A group_targets=(
    [transports]="edutainerctl ae_sim_devices"
    [osmesa]="ae_render"
    [sim]="edutainerctl"
    [daemon]="edutainerctl ae_daemon_api edutainerd"
  )
  for group in transports osmesa sim daemon; do
    offs=()
    for option in ${group_options[$group]}; do offs+=("-D$option=OFF"); done
    stage "build with ${group_options[$group]} OFF (build-opt-$group: ${group_targets[$group]})"
    cmake -S "$here" -B "$here/build-opt-$group" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${offs[@]}" \
          -DAE_BUILD_TESTS=OFF -DAE_BUILD_BENCH=OFF -DAE_WARNINGS_AS_ERRORS=ON "${launcher[@]}" > /dev/null
    # shellcheck disable=SC2086  # the target list is words
    cmake --build "$here/build-opt-$group" -j "$jobs" --target ${group_targets[$group]}
  done
fi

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
