# SPDX-License-Identifier: MIT
"""The distributed exchange against the serial engine, to round-off.

usage: exchange_roundoff.py YADE MPIEXEC SCENE_SCRIPT OUT_DIR

Runs tests/mpi/mpi_scene.py (300 frictionless grains settled, then 30 coupled LBM steps, of 10 DEM steps
for the first 15 and 20 after that: the workers' runner and DEM step must follow the master's change)
serially and with the DEM on 2 yade.mpy workers (mpiexec -n 3, oversubscribed). Frictionless grains have
no contact history, so mpy's split changes nothing but the order in which each grain's contact forces
are summed: the two runs must agree to round-off. Reference: the serial run. Tolerances: positions
within 1e-12 of the box width (measured 2e-16), velocities within 1e-9 of the largest grain speed
(measured 2e-12: round-off grows through the contact network over 460 steps) and the lattice's total
force within 1e-9 of its magnitude (measured 1e-15). A wrong exchange (loads to the wrong grains, held
one step too long or short, a missed wall contact) is off by 1e-3 or more.
"""
import json
import os
import subprocess
import sys

import numpy as np

yade, mpiexec, scene, out = sys.argv[1:5]
os.makedirs(out, exist_ok=True)
common = ["--grains", "300", "--lbm", "30", "--mu-milli", "0", "--change-step"]
runs = {"serial": [yade, "-n", "-x", scene, os.path.join(out, "serial.json")] + common,
        "mpi": [mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", "3", yade, "-n", "-x", scene,
                os.path.join(out, "mpi.json"), "--mpi"] + common}
res = {}
for name, cmd in runs.items():
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        sys.exit("%s run failed (exit %d):\n%s" % (name, r.returncode, r.stderr[-3000:]))
    with open(os.path.join(out, name + ".json")) as f:
        res[name] = json.load(f)
s, m = res["serial"], res["mpi"]
failures = []
if s["ids"] != m["ids"] or s["iter"] != m["iter"]:
    failures.append("different grains or steps: %d/%d ids, iter %d/%d" % (len(s["ids"]), len(m["ids"]), s["iter"],
                                                                          m["iter"]))
width = 5 * 0.45e-3
dpos = float(np.abs(np.array(s["pos"]) - np.array(m["pos"])).max())
vmax = float(np.abs(np.array(s["vel"])).max())
dvel = float(np.abs(np.array(s["vel"]) - np.array(m["vel"])).max())
fs, fm = np.array(s["force_sum"]), np.array(m["force_sum"])
dforce = float(np.abs(fs - fm).max() / np.abs(fs).max())
print("positions: max |serial - mpi| = %.3g m (%.3g of the width); velocities %.3g m/s (%.3g of %.3g m/s); "
      "force sum %.3g relative; %d grains per worker" % (dpos, dpos / width, dvel, dvel / vmax, vmax, dforce,
                                                        m["per_worker"][0]))
if dpos > 1e-12 * width:
    failures.append("positions differ by %.3g m" % dpos)
if dvel > 1e-9 * vmax:
    failures.append("velocities differ by %.3g m/s" % dvel)
if dforce > 1e-9:
    failures.append("lattice force sums differ by %.3g (relative)" % dforce)
if vmax < 1e-5:
    failures.append("the grains do not move (max speed %.3g m/s): the comparison would test nothing" % vmax)
if failures:
    sys.exit("FAIL: " + "; ".join(failures))
print("OK")
