#!/bin/sh
# SPDX-License-Identifier: MIT
# Generates the small LIGGGHTS packing of in.small into OUTDIR (atoms.dump, pairs.dump,
# walls.dump, walls.stl, log.liggghts). usage: run_packing.sh OUTDIR [LIGGGHTS_BINARY]
set -eu
[ $# -ge 1 ] || { echo "usage: $0 OUTDIR [liggghts]" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
out="$1"
bin="${2:-liggghts}"
mkdir -p "$out"
cd "$out"
rm -f atoms.dump pairs.dump walls.dump walls.stl log.liggghts
cp "$here/in.small" in.small
"$here/make_walls.sh" 0.008 0.008 0.012 walls.stl
"$bin" -in in.small -log log.liggghts > liggghts.out 2>&1 || { tail -20 liggghts.out >&2; exit 1; }
for f in atoms.dump pairs.dump walls.dump; do
  [ -s "$f" ] || { echo "run_packing.sh: LIGGGHTS wrote no $f" >&2; tail -20 liggghts.out >&2; exit 1; }
done
grep '^FINAL' liggghts.out
