# SPDX-License-Identifier: MIT
"""A small coupled scene, serial or with the DEM on yade.mpy workers (fluidise.mpi): the feasibility
check and the benchmark of the distributed exchange.

  yade -n -x mpi_scene.py OUT.json [--grains N] [--lbm K] [--settle S] [--mu-milli M] [--width W] [--change-step] [--no-fluid]
  mpiexec --allow-run-as-root --oversubscribe -n 3 yade -n -x mpi_scene.py OUT.json --mpi [...]

N spheres (0.30-0.45 mm) rain into a square box of walls (W d_max wide, default 5) and settle for S DEM steps (serially, on the
master), then K LBM steps of a PSM fluid (5 cells per smallest grain, walls on x and y, an upward
pressure drop along z) are coupled to them. Writes OUT.json: per-LBM-step wall times (DEM steps,
exchange split), the grains' final states (ids, pos, vel) and the lattice's force sum.
--mu-milli 0: frictionless grains (no contact history, which mpy's first split resets for the contacts
it cuts: then the distributed run is the serial one to round-off). --change-step doubles n_sub halfway through the coupled steps. With --no-fluid only the DEM runs (K x n_sub steps): the DEM step time per worker count.
"""
import json
import os
import sys
import time

import numpy as np
from yade import pack, utils
from yade.wrapper import *  # noqa: F401,F403

argv = sys.argv[1:]
opts = dict(grains=400, lbm=40, settle=12000, n_sub=10, mu_milli=300, width=5)
out_path = argv[0]
use_mpi = "--mpi" in argv
fluid = "--no-fluid" not in argv
for k in list(opts):
    if "--" + k.replace("_", "-") in argv:
        opts[k] = int(argv[argv.index("--" + k.replace("_", "-")) + 1])

if use_mpi:
    import fluidise.mpi as fm
    if fm.rank > 0:
        fm.serve()           # never returns
    fm.start()
import fluidise.yade as fy  # noqa: E402

d_min, d_max = 0.30e-3, 0.45e-3
L = opts["width"] * d_max
mat = O.materials.append(FrictMat(young=3e5, poisson=0.3, frictionAngle=opts["mu_milli"] * 1e-3, density=2650, label="grains"))
sp = pack.SpherePack()
sp.makeCloud((0, 0, 0), (L, L, 4 * L), rMean=0.5 * 0.5 * (d_min + d_max), rRelFuzz=0.2, num=opts["grains"], seed=3)
ids = list(sp.toSimulation(material=mat))
for w in (utils.wall((0, 0, 0), axis=0, sense=1, material=mat), utils.wall((L, 0, 0), axis=0, sense=-1, material=mat),
          utils.wall((0, 0, 0), axis=1, sense=1, material=mat), utils.wall((0, L, 0), axis=1, sense=-1, material=mat),
          utils.wall((0, 0, 0), axis=2, sense=1, material=mat)):
    O.bodies.append(w)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                             [Ip2_FrictMat_FrictMat_MindlinPhys()], [Law2_ScGeom_MindlinPhys_Mindlin()]),
             NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.2)]
O.dt = 0.5 * utils.PWaveTimeStep()
O.run(opts["settle"], True)               # serial settling on the master (the workers wait)
top = max(O.bodies[i].state.pos[2] + O.bodies[i].shape.radius for i in ids)

cls = fm.MpiPsmEngine if use_mpi else fy.PsmEngine
h = (int(top * 1.3 / (d_min / 5)) + 2) * (d_min / 5)
n_lat = int(np.ceil(L / (d_min / 5)))
dx = L / n_lat
h = (int(top * 1.3 / dx) + 2) * dx
res = dict(grains=len(ids), ranks=fm.size if use_mpi else 1, fluid=fluid)
if use_mpi:
    res["per_worker"] = fm.distribute(O, ids)
if fluid:
    eng = cls(O, domain=((0, 0, 0), (L, L, h)), fluid=dict(rho=1000.0, nu=1e-6), resolution=dx,
              bc=dict(x="walls", y="walls", z="pressure", inlet=0.02, outlet=0.0), tau=0.56, collision="bgk",
              bodies=ids, sub_samples=8, threads=1)
    eng.attach(dt_dem=eng.dt_lbm / opts["n_sub"])
    res["lattice"] = list(eng.coupler.grid_size)
    eng.advance(1)                             # the first split (scene broadcast) and the layout
    for k in ("gather", "coupler", "scatter", "exchanges"):
        eng.timings[k] = 0
    t0, iter0 = time.perf_counter(), O.iter
    half = opts["lbm"] // 2
    eng.advance(half)
    if "--change-step" in argv:  # n_sub doubled halfway (with --mpi the workers' runner and O.dt must follow)
        eng.set_dem_step(eng.dt_lbm / (2 * eng.n_sub))
    eng.advance(opts["lbm"] - half)
    wall = time.perf_counter() - t0
    tm = eng.timings
    res.update(n_sub=eng.n_sub, wall_per_lbm=wall / opts["lbm"], exchanges=tm["exchanges"],
               gather_ms=1e3 * tm["gather"] / tm["exchanges"], coupler_ms=1e3 * tm["coupler"] / tm["exchanges"],
               scatter_ms=1e3 * tm["scatter"] / tm["exchanges"])
    res["dem_ms_per_step"] = 1e3 * (wall - tm["gather"] - tm["coupler"] - tm["scatter"]) / (O.iter - iter0)
    res["force_sum"] = [float(x) for x in np.asarray(eng.coupler.forces()).sum(axis=0)]
    if use_mpi:
        t1 = time.perf_counter()
        pos, vel, _ = eng.gather()
        res["command_gather_ms"] = 1e3 * (time.perf_counter() - t1)
        t1 = time.perf_counter()
        eng.merge()
        res["merge_ms"] = 1e3 * (time.perf_counter() - t1)
    pos, vel, _ = eng.gather()
else:
    steps = opts["lbm"] * opts["n_sub"]
    if use_mpi:
        fm.distribute(O, ids)
        fm.mpy.mpirun(10)
        t0 = time.perf_counter()
        fm.mpy.mpirun(steps)
        wall = time.perf_counter() - t0
        fm.mpy.mergeScene()
    else:
        O.run(10, True)
        t0 = time.perf_counter()
        O.run(steps, True)
        wall = time.perf_counter() - t0
    res["dem_ms_per_step"] = 1e3 * wall / steps
    pos = np.array([[O.bodies[i].state.pos[k] for k in range(3)] for i in ids])
    vel = np.array([[O.bodies[i].state.vel[k] for k in range(3)] for i in ids])
res.update(iter=O.iter, time=O.time, ids=ids, pos=np.asarray(pos).tolist(), vel=np.asarray(vel).tolist())
with open(out_path, "w") as f:
    json.dump(res, f)
print("[mpi_scene] %s" % json.dumps({k: v for k, v in res.items() if k not in ("ids", "pos", "vel")}),
      file=sys.stderr)
if use_mpi:
    fm.finish(0)
sys.stdout.flush()
os._exit(0)
