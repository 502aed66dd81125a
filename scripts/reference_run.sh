#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The reference column (issue 12): the paper's 17,607 grains at the converged setting of the convergence
# study (scripts/fluidisation_column.py --preset reference; its estimate is printed first). Resumable:
# run it again after an interruption and it continues from the last completed stage (--resume). When the
# run has finished, its summary, stage and layer tables and figures are copied to DOCS (default
# docs/reference/) for the README.
#
# usage: nohup bash scripts/reference_run.sh [OUT] [DOCS] > reference.log 2>&1 &   (default results/reference)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/results/reference}"
docs="${2:-$root/docs/reference}"
script="$root/scripts/fluidisation_column.py"
if [ ! -f "$out/summary.json" ]; then
  if [ -f "$out/checkpoint/meta.json" ]; then
    yade -j2 -n -x "$script" --resume "$out"
  else
    rm -rf "$out"
    yade -j2 -n -x "$script" --preset reference --yes --out "$out"
  fi
fi
tmp="$docs.tmp.$$"
rm -rf "$tmp"
mkdir -p "$tmp/figures"
cp "$out"/summary.txt "$out"/summary.json "$out"/stages.csv "$out"/layers.csv "$tmp"/
cp "$out"/figures/*.png "$tmp"/figures/
rm -rf "$docs"
mv "$tmp" "$docs"
echo "[reference] done: $out; summary, tables and figures in $docs" >&2
