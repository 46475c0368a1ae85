#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# Side by side in one run: the seed paper's stack (VTK depth peeling, Debian python3-vtk9 under
# xvfb-run) and `edutainer print2d`, on the same pelvis scene, anterior view, A4 at 300 dpi.
# Usage: tests/bench/vtk_compare/run.sh BUILD_DIR [SHARED_DATA]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
build=${1:?usage: run.sh BUILD_DIR [SHARED_DATA]}
data=${2:-${AE_SHARED_DATA:-$root/../shared/data}}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export LP_NUM_THREADS=${LP_NUM_THREADS:-$(nproc)}

ours_start=$(date +%s.%N)
AE_SHARED_DATA="$data" "$build/bin/edutainer" print2d -q "$root/configs/examples/pelvis.toml" --out "$tmp/ours" > "$tmp/ours.log"
ours_end=$(date +%s.%N)
ours=$(awk -v a="$ours_start" -v b="$ours_end" 'BEGIN{print b-a}')

vtk_line=$(xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 "$here/seed_vtk_depth_peeling.py" "$data" 2480 3508 "$tmp/vtk.png")
vtk=$(echo "$vtk_line" | sed -E 's/.*vtk_depth_peeling_s=([0-9.]+).*/\1/')

printf 'edutainer_print2d_s=%.3f (load to PDF, previews and verification included)\n' "$ours"
echo "$vtk_line"
vtk_with_import=$(echo "$vtk_line" | sed -E 's/.*with_import_s=([0-9.]+).*/\1/')
awk -v v="$vtk" -v w="$vtk_with_import" -v o="$ours" \
  'BEGIN{printf "speedup=%.1f (vtk work only) speedup_with_import=%.1f (vtk work and its imports)\n", v/o, w/o}'
