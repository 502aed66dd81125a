#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Coupling benchmark: a packed bed of ~3000 spheres (the column's demo sample, 5 cells across the
# smallest grain, Hertz-Mindlin) deposited, saturated and run coupled at rest until steady; prints the
# wall-time split per LBM step (YADE DEM n_sub steps, Python gather/scatter, mapping, LBM collide +
# stream + force sums) measured in that run, and the split projected to the paper's sub-cycling ratio
# (E = 70 GPa: n_sub from the same DEM step rule) with the DEM cost per step measured here.
#
# usage: studies/performance/bench_coupling.sh [OUTDIR] [N_GRAINS] [--set KEY=VALUE ...]   (default results/bench-coupling,
#        3000; e.g. --set dem_step=pwave for the P-wave DEM step, --set young=3e7)
#        studies/performance/bench_coupling.sh --from RUN_DIR         (the hydrostatic stage of an existing column run)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
if [ "${1:-}" = "--from" ]; then
  out="$2"
else
  out="${1:-$root/results/bench-coupling}"
  n="${2:-3000}"
  shift $(( $# < 2 ? $# : 2 ))
  rm -rf "$out"
  mkdir -p "$(dirname "$out")"
  yade -j2 -n -x "$root/scripts/fluidisation_column.py" --preset demo --set n_grains="$n" --stop-after 0 \
    --out "$out" "$@" 2> "$out.log" || { tail -20 "$out.log"; exit 1; }
fi
/usr/bin/python3 - "$out" <<'PY'
import csv, json, math, sys
out = sys.argv[1]
row = next(csv.DictReader(open(out + "/stages.csv")))
meta = json.load(open(out + "/checkpoint/meta.json"))
p = meta["params"]
steps = int(row["lbm_steps"])
n_sub = int(row["n_sub"])
wall = float(row["wall"])
part = dict(dem=float(row["wall_dem_other"]), python=float(row["wall_python"]),
            mapping=float(row["wall_mapping"]), lbm=float(row["wall_lbm"]))
geo = meta["geometry"]
print("coupled bed: %d grains, lattice %d x %d x %d = %d cells, %d LBM steps at rest, n_sub = %d (E = %.3g Pa, "
      "DEM step rule %s)" % (len(meta["ids"]), geo["n_lat"], geo["n_lat"], geo["cells"] // geo["n_lat"] ** 2, geo["cells"],
                             steps, n_sub, p["young"], p["dem_step"]))
print("| per LBM step | measured [ms] | share | at the paper's n_sub [ms] | share |")
print("|---|---|---|---|---|")
# paper: E = 70 GPa. P-wave rule: the DEM step scales as sqrt(E_run / 70e9), so n_sub x sqrt(70e9 / E_run);
# stiffness rule, whose design impact dominates a bed at rest: Hertz stiffness ~ E^(4/5), step ~ E^(-2/5)
n_paper = n_sub * (70e9 / p["young"]) ** (0.5 if p["dem_step"] == "pwave" else 0.4)
dem_paper = part["dem"] / n_sub * n_paper
tot, tot_p = sum(part.values()), sum(part.values()) - part["dem"] + dem_paper
names = dict(dem="YADE DEM (n_sub steps) + stage bookkeeping", python="Python gather + scatter", mapping="sphere mapping",
             lbm="LBM collide + stream + forces")
for k in ("dem", "python", "mapping", "lbm"):
    v_p = dem_paper if k == "dem" else part[k]
    print("| %s | %.2f | %.1f %% | %.1f | %.2f %% |" % (names[k], 1e3 * part[k] / steps, 100 * part[k] / tot,
                                                     1e3 * v_p / steps, 100 * v_p / tot_p))
print("| total | %.2f | | %.1f | |" % (1e3 * tot / steps, 1e3 * tot_p / steps))
print("n_sub measured %d, at E = 70 GPa %.0f; DEM cost %.2f us per grain-step"
      % (n_sub, n_paper, 1e6 * part["dem"] / (steps * n_sub * len(meta["ids"]))))
print("targets: Python <= 10 %% of the total: %.1f %% (measured); LBM + mapping <= DEM share at the paper's "
      "ratio: %.2f %% vs %.1f %%" % (100 * part["python"] / tot, 100 * (part["lbm"] + part["mapping"]) / tot_p,
                                     100 * dem_paper / tot_p))
PY
