#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-or-later
# The main command (README): installs what is missing, builds, and prints the built-in example,
# a head CT (bone cyan, skin magenta, airways yellow), to out/head.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$here/out/head"}
"$here/scripts/setup.sh" "$here/build"
"$here/build/bin/edutainer" print2d "$here/configs/examples/head.toml" --out "$out"
"$here/build/bin/edutainer" verify "$out" || true
echo
echo "The example is in $out: print.pdf (print it at 100 %), previews preview-{red,green,blue}.png, report.json"
