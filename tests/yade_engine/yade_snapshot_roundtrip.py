# SPDX-License-Identifier: MIT
"""YADE -> snapshot -> `fluidise analyse` round trip (real YADE, run as `yade -n -x`).

A periodic Hertz-Mindlin packing (~250 spheres) is compressed isotropically to 20 kPa, written with
fluidise.yade.write_snapshot and analysed as one layer spanning the whole cell (--z-range 0 Lz).
References, on the same state, are YADE's own utils:
- utils.avgNumInteractions() = 2 C / N over real sphere-sphere interactions (no walls in a periodic cell;
  every Hertz contact has overlap > 0, hence positive normal force) -> must equal our Z.
- utils.getStress() = (1/V_cell) sum_c f_i l_j, negative in compression -> our Love-Weber sigma
  (compression positive) must equal -getStress transposed: ours is sigma_ij = -(1/V) sum l_i f_j per
  contact (l = x2 - x1, f the force on id1, via the contact point), YADE's is (1/V) sum f_i l_j. Both sum
  the same forces and branch vectors, with the minimum image across the periodic faces.
Tolerance 1e-9 relative: both sides are sums of the same doubles in a different order and grouping
(our sum goes through the contact points, x_c - x_1 and x_c - x_2), so only round-off differs.
"""
import json
import os
import subprocess
import sys
import tempfile

from yade import pack, utils
from yade.wrapper import *  # noqa: F401,F403
from math import atan

import fluidise.yade as fy

O.periodic = True
O.cell.setBox(0.01, 0.01, 0.01)
O.materials.append(FrictMat(young=5e7, poisson=0.3, frictionAngle=atan(0.3), density=2650))
sp = pack.SpherePack()
sp.makeCloud((0, 0, 0), (0.01, 0.01, 0.01), rMean=0.0006, rRelFuzz=0.3, periodic=True, seed=3)
sp.toSimulation()
O.engines = [
    ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_MindlinPhys()],
                    [Law2_ScGeom_MindlinPhys_Mindlin()]),
    PeriTriaxController(goal=(-2e4, -2e4, -2e4), stressMask=7, maxUnbalanced=0.01, relStressTol=0.01,
                        dynCell=True, maxStrainRate=(1, 1, 1), mass=0.2, doneHook='O.pause()'),
    NewtonIntegrator(damping=0.4)]
O.dt = 0.5 * utils.PWaveTimeStep()
O.run(300000, True)

z_yade = utils.avgNumInteractions()
s_yade = utils.getStress()
h = O.cell.hSize

out = tempfile.mkdtemp(prefix="fluidise-rt-")
snap = os.path.join(out, "periodic.h5")
fy.write_snapshot(snap, O)
cli = os.environ["FLUIDISE_CLI"]
res = subprocess.run([cli, "analyse", snap, "--layers", "1", "--z-range", "0", repr(h[2, 2]), "--format", "json",
                      "--metrics", "z,stress"], capture_output=True, text=True)
if res.returncode != 0:
    print(res.stderr, file=sys.stderr)
    sys.exit("fluidise analyse failed with status %d" % res.returncode)
layer = json.loads(res.stdout)["snapshots"][0]["layers"][0]

failures = []


def check(name, ours, ref, tol=1e-9):
    rel = abs(ours - ref) / max(abs(ref), 1e-300)
    print("%-10s ours %.12g  yade %.12g  rel %.2e" % (name, ours, ref, rel))
    if not rel <= tol:
        failures.append(name)


print("N", len(O.bodies), "contacts", O.interactions.countReal())
check("Z", layer["Z"], z_yade)
for k, (i, j) in {"xx": (0, 0), "yy": (1, 1), "zz": (2, 2)}.items():
    check("sigma_" + k, layer["sigma"][k], -s_yade[i, j])
for k, (i, j) in {"xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}.items():
    # off-diagonal terms are a few % of the diagonal here; compare against the diagonal scale
    ref = -s_yade[j, i]
    scale = abs(s_yade[0, 0])
    rel = abs(layer["sigma"][k] - ref) / scale
    print("sigma_%s ours %.6g yade %.6g rel(to sxx) %.2e" % (k, layer["sigma"][k], ref, rel))
    if not rel <= 1e-9:
        failures.append("sigma_" + k)
if failures:
    sys.exit("round trip mismatch: " + ", ".join(failures))
print("round trip OK")
