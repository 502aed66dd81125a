#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Stiff and extreme cases of the fluidisation column: each runs the small test column with one change
# and records its outcome (ran to the end, or stopped with which diagnostic), the DEM sub-steps per LBM
# step and the wall time. Writes OUTDIR/stability.md (a Markdown table) and one log per case.
#
# usage: studies/stability/column_stability.sh [OUTDIR [CASE...]]   (default results/stability, all cases; ~20 min)
set -u
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${1:-$root/results/stability}"
shift || true
only=" $* "
mkdir -p "$out"
script="$root/scripts/fluidisation_column.py"

# name | what it probes | arguments to the test preset
cases=(
  "E70GPa|E = 70 GPa with the paper's tau 0.56 (100 grains, 2 ms of seepage at 0.5 i_cr; a boundary layer of 0.5 d_max so that the short bed holds one analysis layer)|--set young=70e9 --set n_grains=100 --set boundary_dmax=0.5 --set dry_max_time=0.03 --set dry_check_steps=200000 --set stage_max_time=0.002 --set stage_min_time=0.002 --set ramp_time=7.2e-4 --stages 0.5"
  "tau0.51|tau = 0.51 (dt_LBM 1/6 of tau 0.56)|--set tau=0.51 --set stage_max_time=0.03 --stages 0.5,1.0"
  "tau1.5|tau = 1.5 (dt_LBM 17 x tau 0.56)|--set tau=1.5 --stages 0.5,1.0"
  "mach0.1|pore-velocity Mach ~0.1 at 0.9 i_cr (tau 0.625)|--set tau=0.625 --stages 0.5,0.9"
  "5icr|i_o = 5 i_cr: the bed is thrown against the top sieve|--stages 5.0"
  "small-grain|smallest grain 3 cells across (dx = d_min / 3), the coarsest the column accepts|--set cells_dmin=3 --stages 0.5,1.0"
)

table="$out/stability.md"
{
  echo "| case | what | outcome | n_sub | wall [s] |"
  echo "|---|---|---|---|---|"
} > "$table.tmp"
for c in "${cases[@]}"; do
  IFS='|' read -r name what args <<< "$c"
  [ "$only" != "  " ] && [[ "$only" != *" $name "* ]] && continue
  log="$out/$name.log"
  echo "[stability] $name: $what" >&2
  t0=$(date +%s)
  # shellcheck disable=SC2086
  yade -n -x "$script" --preset test --out "$out/$name" $args > "$log" 2>&1
  rc=$?
  wall=$(( $(date +%s) - t0 ))
  nsub=$(grep -o 'n_sub [0-9]*)' "$log" | tr -d ')' | awk '{print $2}' | sort -n | uniq | paste -sd/ -)
  if [ $rc -eq 0 ]; then
    outcome="ran to the end (exit 0)"
    warn=$(grep -m1 -o 'warning: .*' "$log" | head -1 | sed 's/|/\//g' | cut -c1-160)
    [ -n "$warn" ] && outcome="$outcome; $warn"
  else
    msg=$(grep -m1 -E '\[column\] (stopped|error)' "$log" | sed 's/|/\//g' | cut -c1-160)
    diag=$(grep -m1 -E '^(lbm: [^w]|Coupler)' "$log" | sed 's/|/\//g' | cut -c1-200)
    outcome="stopped (exit $rc): ${diag:-$msg}"
  fi
  echo "| $name | $what | $outcome | ${nsub:--} | $wall |" >> "$table.tmp"
  echo "[stability] $name: $outcome" >&2
done
mv "$table.tmp" "$table"
cat "$table"
