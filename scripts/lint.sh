#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The mechanical checks (CONTRIBUTING.md), run by scripts/test.sh:
#   1. clang-format (.clang-format) on the lines changed since BASE only, so the tree is never
#      reformatted in one go;
#   2. clang-tidy (.clang-tidy) on the C++ sources changed since BASE, with BUILD_DIR's
#      compile_commands.json;
#   3. the include rules of docs/architecture.md over the whole tree (scripts/check_includes.py).
# Usage: scripts/lint.sh [--base REV] [--build-dir DIR] [--fix] [--no-tidy]
#   REV defaults to the merge-base with origin/main, else main, else HEAD~1; DIR to build/.
#   --fix applies clang-format to the changed lines instead of failing on them; --no-tidy leaves
#   out clang-tidy (the slow step) for a quick local run.
# Exits 0 when every check passes, 1 when one fails, 2 on a usage error.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
base=""
build_dir="$here/build"
fix=0
tidy=1
while (($#)); do
  case $1 in
    --base) base=${2:?--base needs a revision}; shift 2 ;;
    --build-dir) build_dir=${2:?--build-dir needs a folder}; shift 2 ;;
    --fix) fix=1; shift ;;
    --no-tidy) tidy=0; shift ;;
    -h|--help) sed -n '3,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "lint: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [[ -z $base ]]; then
  for candidate in origin/main main; do
    if git rev-parse -q --verify "$candidate^{commit}" > /dev/null && base=$(git merge-base HEAD "$candidate"); then
      [[ $base != $(git rev-parse HEAD) ]] && break
      base=""
    fi
  done
  [[ -n $base ]] || base=HEAD~1
  # A shallow clone of one commit has no HEAD~1: nothing to compare with, only the include rules run.
  git rev-parse -q --verify "$base^{commit}" > /dev/null || base=""
  [[ -n $base ]] || echo "lint: no base commit (a shallow clone?): layout and clang-tidy checks left out"
elif ! git rev-parse -q --verify "$base^{commit}" > /dev/null; then
  echo "lint: failed to resolve base '$base'" >&2
  exit 2
fi

tool() {  # the first of the names that is installed
  local t
  for t in "$@"; do command -v "$t" > /dev/null && { echo "$t"; return 0; }; done
  return 1
}
failed=()
changed=()
untracked=()
if [[ -n $base ]]; then
  # Changed since BASE, plus new files git does not track yet (checked whole).
  mapfile -t untracked < <(git ls-files --others --exclude-standard -- '*.cpp' '*.h' '*.hpp' '*.cc')
  mapfile -t changed < <({ git diff --name-only -M --diff-filter=ACMR "$base" -- '*.cpp' '*.h' '*.hpp' '*.cc'
                           printf '%s\n' "${untracked[@]}"; } | grep -v '^$' | sort -u)
  echo "lint: ${#changed[@]} changed C++ files since $(git rev-parse --short "$base")"
fi

# 1. clang-format on the changed lines. Renames are followed (git diff -M), so a moved file is
#    checked only where its content changed.
if ((${#changed[@]})); then
  clang_format=$(tool clang-format-14 clang-format) || { echo "lint: clang-format is not installed (scripts/setup.sh)" >&2; exit 1; }
  declare -A ranges=()
  while read -r file range; do
    ranges[$file]+=" --lines=$range"
  done < <(git diff -U0 -M --no-color "$base" -- '*.cpp' '*.h' '*.hpp' '*.cc' | awk '
    /^\+\+\+ / { file = ($2 == "/dev/null") ? "" : substr($2, 3); next }
    /^@@ / && file != "" {
      split($3, a, ","); start = substr(a[1], 2) + 0; count = (a[2] == "") ? 1 : a[2] + 0
      if (count > 0) print file, start ":" (start + count - 1)
    }')
  for file in "${untracked[@]}"; do ranges[$file]=" "; done  # no --lines: the whole file
  format_failed=0
  for file in "${!ranges[@]}"; do
    [[ -f $file ]] || continue
    # shellcheck disable=SC2086  # one --lines=A:B word per changed range
    if ((fix)); then
      "$clang_format" -i ${ranges[$file]} "$file"
    elif ! "$clang_format" --dry-run --Werror ${ranges[$file]} "$file"; then
      format_failed=1
    fi
  done
  if ((format_failed)); then
    echo "lint: clang-format: changed lines above are not in the house layout (scripts/lint.sh --fix applies it)"
    failed+=(clang-format)
  fi
fi

# 2. clang-tidy on the changed sources that the build compiles.
mapfile -t sources < <(printf '%s\n' "${changed[@]}" | grep -E '\.(cpp|cc)$' || true)
if ((tidy && ${#sources[@]})); then
  clang_tidy=$(tool clang-tidy-14 clang-tidy) || { echo "lint: clang-tidy is not installed (scripts/setup.sh)" >&2; exit 1; }
  if [[ ! -f $build_dir/compile_commands.json ]]; then
    echo "lint: failed to find $build_dir/compile_commands.json (configure first, or pass --build-dir)" >&2
    exit 1
  fi
  tidy_failed=0
  for f in "${sources[@]}"; do
    grep -q "\"file\": \"$here/$f\"" "$build_dir/compile_commands.json" || continue  # not in this build
    "$clang_tidy" -p "$build_dir" --quiet --warnings-as-errors='*,-readability-function-size' "$f" 2> /dev/null || tidy_failed=1
  done
  ((tidy_failed)) && { echo "lint: clang-tidy found problems (above)"; failed+=(clang-tidy); }
fi

# 3. Which folders may include which third-party library.
/usr/bin/python3 "$here/scripts/check_includes.py" || failed+=(include-rules)

if ((${#failed[@]})); then
  echo "lint: FAILED: ${failed[*]}"
  exit 1
fi
echo "lint: ok"
