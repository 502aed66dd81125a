#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's main command: installs and builds (scripts/setup.sh), then runs the built-in default case,
# the fluidisation column's demo preset (scripts/fluidisation_column.py --preset demo), into results/demo/
# (or $1): deposition, saturation, 7 seepage stages, analysis, figures and summary (~15 min on 2 cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/results/demo}"

"$root/scripts/setup.sh" >&2
mkdir -p "$out"
# -j2: YADE's own loops on both cores too (the fluid uses all cores regardless)
yade -j2 -n -x "$root/scripts/fluidisation_column.py" --preset demo --out "$out"
echo "[demo] results in $out: summary.txt, summary.json, figures/*.png, snapshots/*.h5, series.json, layers.csv, stages.csv" >&2
