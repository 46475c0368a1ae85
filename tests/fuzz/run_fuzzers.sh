#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-or-later
# Build the libFuzzer targets with clang in BUILD_DIR and run each for SECONDS (CI smoke fuzzing).
#   tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS
# Exit status is non-zero if a build fails or any target finds a crash; crash inputs are left in
# BUILD_DIR/fuzz-artifacts/<target>/ and the corpus grows in BUILD_DIR/fuzz-corpus/<target>/.
set -eu

if [ $# -ne 2 ]; then
  echo "usage: $0 BUILD_DIR SECONDS" >&2
  exit 2
fi
build_dir=$1
seconds=$2
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
cc=${CC_FUZZ:-$(command -v clang-14 || command -v clang)}
cxx=${CXX_FUZZ:-$(command -v clang++-14 || command -v clang++)}
jobs=${FUZZ_BUILD_JOBS:-2}

cmake -S "$source_dir" -B "$build_dir" -G Ninja \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DAE_BUILD_FUZZ=ON -DAE_BUILD_TESTS=ON -DAE_BUILD_BENCH=OFF >"$build_dir.configure.log" 2>&1 || {
  cat "$build_dir.configure.log" >&2
  exit 1
}
cmake --build "$build_dir" --target ae_fuzz -j "$jobs"

# The mesh readers' seeds are written here (no mesh files in the repository).
python3 "$source_dir/tests/fuzz/make_mesh_seeds.py" "$build_dir/fuzz-seeds"

status=0
for target in "$build_dir"/fuzz/fuzz_*; do
  [ -x "$target" ] || continue
  name=$(basename "$target")
  corpus="$build_dir/fuzz-corpus/$name"
  artifacts="$build_dir/fuzz-artifacts/$name/"
  mkdir -p "$corpus" "$artifacts"
  # Text decoders start from the real config files (read-only seeds; new inputs go to $corpus).
  seeds=
  case $name in
    fuzz_recipe_parse) seeds="$source_dir/configs/examples" ;;
    fuzz_show_parse) seeds="$source_dir/configs/shows" ;;
    *_parse|fuzz_dmx_fixture_profiles) seeds="$source_dir/configs/devices" ;;
  esac
  # Parsers of user files start from small examples of their format (tests/fuzz/seeds/<target>/,
  # and the meshes make_mesh_seeds.py wrote).
  for dir in "$source_dir/tests/fuzz/seeds/${name#fuzz_}" "$build_dir/fuzz-seeds/${name#fuzz_}"; do
    if [ -d "$dir" ]; then seeds="$seeds $dir"; fi
  done
  # shellcheck disable=SC2086  # $seeds is empty or paths without spaces
  if "$target" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=1024 -print_final_stats=1 \
      -artifact_prefix="$artifacts" "$corpus" $seeds >"$build_dir/fuzz-$name.log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build_dir/fuzz-$name.log")
    echo "ok    $name ($runs runs)"
  else
    echo "FAIL  $name (see $build_dir/fuzz-$name.log, artifacts in $artifacts)"
    tail -n 30 "$build_dir/fuzz-$name.log" >&2
    status=1
  fi
done
exit $status
