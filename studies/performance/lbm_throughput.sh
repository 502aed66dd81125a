#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Lattice throughput: runs an already built lbm-bench (builds nothing) as lbm/README.md quotes
# it, 200^3 cells, 20 timed steps per case, and prints its summary line last:
#   mlups_fluid_1t= mlups_fluid_2t= mlups_psm_2t= roofline_mlups_2t= bytes_per_cell= remap_static_ms=
#   step_psm_ms= remap_moving_ms=
# Wall-clock numbers: run it only on an idle machine (no build, no column run). It refuses to start when
# the 1-minute load average exceeds 0.5 unless FORCE=1.
# usage: studies/performance/lbm_throughput.sh [BUILD_DIR (default build)] [N (200)] [STEPS (20)]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
bin="$build/bin/lbm-bench"
[ -x "$bin" ] || { echo "lbm_throughput: $bin not found: build it first (cmake --build $build --target lbm-bench)" >&2; exit 2; }
load="$(cut -d' ' -f1 /proc/loadavg)"
if [ "${FORCE:-0}" != 1 ] && awk -v l="$load" 'BEGIN { exit !(l > 0.5) }'; then
  echo "lbm_throughput: load average $load > 0.5: the machine is busy, numbers would be low (FORCE=1 to run anyway)" >&2
  exit 3
fi
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
"$bin" "${2:-200}" "${3:-20}" | tee "$log" >&2
echo "load average at start: $load" >&2
grep '^mlups_fluid_1t=' "$log"
