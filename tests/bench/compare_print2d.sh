#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The pelvis print (A4, 300 dpi, load to PDF with everything) from one or more builds, runs
# interleaved (A, B, A, B, ...) so that every build meets the same machine state, with the median
# wall time, CPU time (user + sys), peak RSS and stage times of each build.
# Usage: tests/bench/compare_print2d.sh RUNS BUILD_DIR [BUILD_DIR...]   (AE_SHARED_DATA or ../shared/data)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=${1:?usage: compare_print2d.sh RUNS BUILD_DIR [BUILD_DIR...]}
shift
(($# > 0)) || { echo "usage: compare_print2d.sh RUNS BUILD_DIR [BUILD_DIR...]" >&2; exit 2; }
[[ $runs =~ ^[1-9][0-9]*$ ]] || { echo "compare_print2d: RUNS must be a positive whole number, got '$runs'" >&2; exit 2; }
for b in "$@"; do
  [[ -x $b/bin/edutainer ]] || { echo "compare_print2d: no $b/bin/edutainer" >&2; exit 2; }
done
export AE_SHARED_DATA=${AE_SHARED_DATA:-$root/../shared/data}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

for ((r = 1; r <= runs; ++r)); do
  i=0
  for b in "$@"; do
    i=$((i + 1))
    /usr/bin/time -f "TIME %e %U %S %M" "$b/bin/edutainer" print2d "$root/configs/examples/pelvis.toml" \
      --out "$tmp/out$i" > /dev/null 2> "$tmp/log" || true  # a failed reveal check (exit 1) is still timed
    # wall cpu rss_mb render composite verify_write
    awk '/^TIME/ {w = $2; c = $3 + $4; m = $5 / 1024}
         /^rendering .*: done in/ {re = $(NF - 1)}
         /^compositing: done in/ {co = $(NF - 1)}
         /^verifying .*: done in/ {ve = $(NF - 1)}
         END {print w, c, m, re, co, ve}' "$tmp/log" >> "$tmp/build$i"
  done
done

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
printf '%-40s %8s %8s %8s %8s %9s %12s\n' build wall_s cpu_s rss_MB render_s compose_s verify_write_s
i=0
for b in "$@"; do
  i=$((i + 1))
  row=()
  for col in 1 2 3 4 5 6; do row+=("$(cut -d' ' -f$col "$tmp/build$i" | median)"); done
  printf '%-40s %8.2f %8.2f %8.0f %8.2f %9.2f %12.2f\n' "$b" "${row[@]}"
done
echo "medians of $runs interleaved runs; load average now: $(cut -d' ' -f1-3 /proc/loadavg)"
