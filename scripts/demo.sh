#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's main command: installs and builds (scripts/setup.sh), then runs the built-in default case
# into results/demo/ (or $1): a real LIGGGHTS gravity-deposited packing (~300 frictional grains, made here
# by Debian's liggghts in a few seconds), converted to a schema-v1 snapshot and analysed layer by layer.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/results/demo}"

"$root/scripts/setup.sh" >&2
bin="$root/build/bin/fluidise"
mkdir -p "$out"
stage() { printf '[demo] %s\n' "$*" >&2; }

stage "1/4 LIGGGHTS gravity deposition (tests/data/liggghts/in.small)"
sh "$root/tests/data/liggghts/run_packing.sh" "$out/liggghts" liggghts >&2

stage "2/4 convert the dumps to a snapshot"
"$bin" convert liggghts "$out/liggghts/atoms.dump" "$out/liggghts/pairs.dump" "$out/liggghts/walls.dump" \
  --friction 0.3 --walls-stl "$out/liggghts/walls.stl" -o "$out/packing.h5"
"$bin" info "$out/packing.h5"

stage "3/4 analyse 5 layers"
"$bin" analyse "$out/packing.h5" --layers 5 --format json -o "$out/layers.json"
"$bin" analyse "$out/packing.h5" --layers 5 --format csv -o "$out/layers.csv"

stage "4/4 plot"
/usr/bin/python3 "$root/scripts/plot_layers.py" "$out/layers.json" "$out/layers.png" \
  --title "LIGGGHTS packing, 5 layers (layer 1 = top)"
column -s, -t < "$out/layers.csv" | cut -c1-200
stage "results in $out: packing.h5, layers.json, layers.csv, layers.png"
