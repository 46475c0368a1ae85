#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-or-later
# The same OBJ files through Blender's Export Paper Model add-on (Debian blender 3.4, headless),
# for comparison with bench_unfold. Needs `AE_SETUP_BENCH=1 scripts/setup.sh` (blender).
#   tests/bench/papercraft/blender_paper_model.sh OBJ_DIR [OUT_DIR]
# OBJ_DIR: the folder bench_unfold --write-obj wrote (every *.obj in it, by name).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
objs=${1:?usage: blender_paper_model.sh OBJ_DIR [OUT_DIR]}
out=${2:-$(mktemp -d)}
mkdir -p "$out"
command -v blender >/dev/null || { echo "blender_paper_model: blender is not installed (AE_SETUP_BENCH=1 scripts/setup.sh)" >&2; exit 2; }
# Blender prints its own banner and progress; keep only our lines.
blender -b --factory-startup --python-exit-code 1 --python "$here/blender_paper_model.py" -- "$out" "$objs"/*.obj \
  | grep '^blender_paper_model '
