# SPDX-License-Identifier: MIT
"""The hydrostatic state's effective stress against the overburden, per layer (a column run's series.json,
or its hydrostatic snapshot analysed with $FLUIDISE_CLI).

Reference: the buoyant overburden at the middle of each layer, sum over the layers above of
(rho_s - rho_f) g (1 - n) x thickness, n from each layer's void ratio (the bed's own porosity profile), and
the dry one (rho_s instead of rho_s - rho_f), 1.606 x larger for quartz in water.
- ``--buoyant`` (deposition_buoyancy = True, deposited under the grains' weight in water): sigma'_zz0 of
  every layer below the top one within 10 % of the buoyant overburden (the walls carry no shear after the
  frictionless deposition, so the floor carries the weight; 10 % for the wall contacts' share of the
  Love-Weber stress and the midpoint rule; measured 0.95-1.04). The top layer is left out: its free
  surface makes its overburden ill-defined (measured 0.80).
- default (deposited in air, saturated afterwards): the wall friction switched on after the deposition
  keeps the dry stress locked in below the top layers: the bottom layer's sigma'_zz0 at least 1.3 x the
  buoyant overburden (the dry one is 1.606 x; measured 1.63 in the test column, 1.61 in the reference
  bed). A protocol that let the saturation unload the bed would fail this.

usage: /usr/bin/python3 tests/column/check_overburden.py RUN_DIR [--buoyant]
"""
import json
import os
import sys

run = sys.argv[1]
buoyant = "--buoyant" in sys.argv[2:]
with open(os.path.join(run, "checkpoint", "meta.json")) as f:
    meta = json.load(f)
if os.path.exists(os.path.join(run, "series.json")):
    with open(os.path.join(run, "series.json")) as f:
        rest = json.load(f)["snapshots"][0]
else:  # a run stopped after its hydrostatic stage (--stop-after 0): its snapshot analysed here
    import tempfile
    from fluidise import column_report
    with tempfile.TemporaryDirectory() as tmp:
        rest = column_report.analyse_series(os.environ["FLUIDISE_CLI"], meta["snapshots"][:1], meta["bed"]["plan"],
                                            tmp)["snapshots"][0]
p, top = meta["params"], meta["bed_height"]
if bool(p.get("deposition_buoyancy")) != buoyant:
    raise SystemExit("%s: deposition_buoyancy = %r, the check asked for %r" % (run, p.get("deposition_buoyancy"), buoyant))
gamma = (p["rho_s"] - p["rho_f"]) * p["g"]
layers = rest["layers"]
bad, over = [], 0.0
for l, lay in enumerate(layers):
    upper = top if l == 0 else lay["z_max"]
    mid = 0.5 * (lay["z_min"] + lay["z_max"])
    solid = 1.0 / (1.0 + lay["e"])
    half = over + gamma * solid * (upper - mid)
    over += gamma * solid * (upper - lay["z_min"])
    ratio = lay["sigma"]["zz"] / half
    print("layer %d: sigma'_zz0 %.2f Pa, buoyant overburden %.2f Pa (ratio %.3f), dry %.2f Pa"
          % (l + 1, lay["sigma"]["zz"], half, ratio, half * p["rho_s"] / (p["rho_s"] - p["rho_f"])))
    if buoyant and l > 0 and abs(ratio - 1.0) > 0.10:
        bad.append("layer %d: sigma'_zz0 / buoyant overburden = %.3f (tolerance 0.10)" % (l + 1, ratio))
    if not buoyant and l == len(layers) - 1 and ratio < 1.3:
        bad.append("bottom layer: sigma'_zz0 / buoyant overburden = %.3f, expected the dry stress locked in (>= 1.3)"
                   % ratio)
if bad:
    raise SystemExit("overburden: " + "; ".join(bad))
print("overburden: ok (%s)" % ("deposited in water" if buoyant else "deposited in air: dry stress locked in"))
