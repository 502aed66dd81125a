# SPDX-License-Identifier: MIT
"""Coupled packed-bed benchmark: time split of one LBM step at the paper's sub-cycling ratio.

usage: yade -n -x scripts/bench_coupling.py [--grains 3000] [--lbm-steps 2] [--young 7e10] [-j THREADS]

A polydisperse bed (0.8-1.2 mm) is deposited with soft contacts, re-equilibrated at Young's modulus E
(default the paper's 70 GPa), then coupled to the PSM fluid at 5 cells per smallest diameter, tau = 0.56.
For a fixed number of LBM steps, each with its n_sub = dt_LBM / dt_DEM DEM steps, it prints the wall
time per LBM step of: YADE DEM (n_sub steps), Python gather + scatter, mapping, LBM collide + stream
(+ force sums), conversion; the Python exchange's share of the total; and LBM + mapping + forces
against the DEM share. Ends with one machine-readable line.
"""
import math
import os
import sys
import time

import numpy as np
from yade import pack, utils
from yade.wrapper import *  # noqa: F401,F403
import inspect

_here = os.path.dirname(os.path.abspath(inspect.getframeinfo(inspect.currentframe()).filename))
sys.path.insert(0, os.path.join(_here, "..", "build", "python"))
import fluidise.yade as fy  # noqa: E402

# ---- parameters (SI) ---------------------------------------------------------------------------
P = dict(grains=3000, lbm_steps=2, young=7e10, poisson=0.3, rho_s=2650.0, mu=0.3,
         d_min=0.8e-3, d_max=1.2e-3, lateral=12e-3,      # grain sizes [m], square box side [m]
         cells_per_dmin=5, tau=0.56, rho_f=1000.0, nu=1e-6,
         soft_young=7e6)                                  # deposition stiffness [Pa]
argv = sys.argv[1:]
for k, key in (("--grains", "grains"), ("--lbm-steps", "lbm_steps"), ("--young", "young")):
    if k in argv:
        P[key] = type(P[key])(float(argv[argv.index(k) + 1]))

L = P["lateral"]
r_mean = 0.25 * (P["d_min"] + P["d_max"])
fuzz = (P["d_max"] - P["d_min"]) / (P["d_max"] + P["d_min"])
h_cloud = 4.5 * P["grains"] * (math.pi / 6) * (2 * r_mean) ** 3 / L ** 2
mat = O.materials.append(FrictMat(young=P["soft_young"], poisson=P["poisson"], frictionAngle=math.atan(P["mu"]),
                                  density=P["rho_s"]))
walls = [O.bodies.append(utils.wall(0, axis=2, sense=1)), O.bodies.append(utils.wall(0, axis=0, sense=1)),
         O.bodies.append(utils.wall(L, axis=0, sense=-1)), O.bodies.append(utils.wall(0, axis=1, sense=1)),
         O.bodies.append(utils.wall(L, axis=1, sense=-1))]
sp = pack.SpherePack()
sp.makeCloud((0, 0, 0), (L, L, h_cloud), rMean=r_mean, rRelFuzz=fuzz, num=P["grains"], seed=11)
ids = sp.toSimulation()
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                             [Ip2_FrictMat_FrictMat_MindlinPhys()], [Law2_ScGeom_MindlinPhys_Mindlin()]),
             NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.5)]
O.dt = 0.5 * utils.PWaveTimeStep()
fall = math.sqrt(2 * h_cloud / 9.81)
t0 = time.time()
while O.time < 30 * fall:
    O.run(2000, True)
    if O.time > 3 * fall and utils.unbalancedForce() < 0.02:
        break
print("[bench] deposited %d grains in %.0f s (%d steps)" % (len(ids), time.time() - t0, O.iter), file=sys.stderr)

# stiffen to E: the soft overlaps would store ~E/E_soft times too much energy and blow the bed apart,
# so every grain shrinks by half the largest soft overlap before the contacts are rebuilt stiff; the
# bed then settles by that much under gravity (a few micrometres) with damping.
overlap = max([i.geom.penetrationDepth for i in O.interactions if i.isReal] or [0.0])
for i in ids:
    O.bodies[i].shape.radius -= 0.5 * overlap
O.materials[mat].young = P["young"]
O.interactions.clear()
O.dt = 0.5 * utils.PWaveTimeStep()
for _ in range(40):
    O.run(2000, True)
    vmax = max(O.bodies[i].state.vel.norm() for i in ids)
    if O.iter > 20000 and vmax < 1e-3:
        break
print("[bench] stiffened to E = %.3g Pa (grains shrunk by %.3g m), max speed %.2g m/s"
      % (P["young"], 0.5 * overlap, vmax), file=sys.stderr, flush=True)
top = max(O.bodies[i].state.pos[2] + O.bodies[i].shape.radius for i in ids)
n_contacts = sum(1 for i in O.interactions if i.isReal)

dx = P["d_min"] / P["cells_per_dmin"]
nz = int(math.ceil(1.2 * top / dx))
eng = fy.PsmEngine(O, domain=((0, 0, 0), (L, L, nz * dx)), fluid=dict(rho=P["rho_f"], nu=P["nu"]), resolution=dx,
                   bc=dict(x="walls", y="walls", z="pressure", inlet=0.0, outlet=0.0), tau=P["tau"])
dt_dem = O.dt
eng.attach()
print("[bench] %d grains, %d contacts, bed top %.2f mm, lattice %s = %.2f M cells, dt_DEM %.3g s, "
      "dt_LBM %.3g s, n_sub %d" % (len(ids), n_contacts, top * 1e3, eng.coupler.grid_size,
                                   np.prod(eng.coupler.grid_size) / 1e6, dt_dem, eng.dt_lbm, eng.n_sub),
      file=sys.stderr, flush=True)

# warm-up exchange (first mapping allocates), then the measured steps
O.run(1, True)
eng.coupler.reset_timings()
for k in eng.timings:
    eng.timings[k] = 0
t0 = time.time()
for k in range(P["lbm_steps"]):
    O.run(eng.n_sub, True)
    print("[bench] LBM step %d/%d done, wall %.0f s" % (k + 1, P["lbm_steps"], time.time() - t0), file=sys.stderr,
          flush=True)
total = time.time() - t0
tm, tc = eng.timings, eng.coupler.timings()
steps = max(1, tm["exchanges"])
py = tm["gather"] + tm["scatter"] + (tm["coupler"] - tc["mapping"] - tc["lbm"] - tc["conversion"])
dem = total - tm["gather"] - tm["scatter"] - tm["coupler"]
lbm_side = tc["mapping"] + tc["lbm"] + tc["conversion"]
rows = [("YADE DEM (%d steps)" % eng.n_sub, dem), ("Python gather + scatter (+ binding)", py),
        ("mapping (spheres -> PSM slots)", tc["mapping"]), ("LBM collide + stream + force sums", tc["lbm"]),
        ("conversion to SI + buoyancy", tc["conversion"])]
print("\nper LBM step (mean of %d):" % steps)
for name, t in rows:
    print("  %-40s %9.4f s  %5.1f %%" % (name, t / steps, 100 * t / total))
print("  %-40s %9.4f s" % ("total", total / steps))
print("Python exchange share %.2f %% (target <= 10 %%); LBM + mapping + forces / DEM = %.4f (target <= 1)"
      % (100 * py / total, lbm_side / dem))
print("bench_coupling grains=%d contacts=%d cells=%d n_sub=%d dem_s=%.4g python_s=%.4g mapping_s=%.4g lbm_s=%.4g "
      "conversion_s=%.4g total_s=%.4g" % (len(ids), n_contacts, int(np.prod(eng.coupler.grid_size)), eng.n_sub,
                                          dem / steps, py / steps, tc["mapping"] / steps, tc["lbm"] / steps,
                                          tc["conversion"] / steps, total / steps))
