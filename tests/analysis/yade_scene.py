# SPDX-License-Identifier: MIT
# fluidise.analysis on a live YADE scene (run as `yade -n -x yade_scene.py`; exits non-zero on failure).
# A 3 x 3 x 3 simple-cubic stack of spheres of radius 0.505 mm on a 1 mm grid on the floor wall: every
# neighbour pair overlaps by 0.01 mm, so after two steps every one of the 3 n^2 (n - 1) = 54 pairs is a
# compressive contact. Known answers (counted): n_c = 3 at the 8 corners, 4 on the 12 edges, 5 on the 6
# faces, 6 at the centre; bed Z = 2 x 54 / 27 = 4 exactly; Ms = (27 - 8) / 27. And from_yade() gives
# the same rows as the snapshot fluidise.snapshot.write_snapshot writes of the same scene (exactly: the
# same numbers through two routes). Wall contacts (the bottom layer on the floor) are excluded.
import os
import sys
import tempfile

sys.path.insert(0, os.environ.get("FLUIDISE_PYTHON_DIR", ""))
import numpy as np  # noqa: E402

import fluidise.analysis as fa  # noqa: E402
from fluidise import snapshot as fsnap  # noqa: E402
from yade import O, utils  # noqa: E402
from yade.wrapper import (Bo1_Sphere_Aabb, Bo1_Wall_Aabb, ForceResetter, Ig2_Sphere_Sphere_ScGeom,  # noqa: E402
                          Ig2_Wall_Sphere_ScGeom, InsertionSortCollider, InteractionLoop,
                          Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator)

A, R, N = 1e-3, 0.505e-3, 3
O.reset()
mat = O.materials.append(utils.FrictMat(young=1e7, poisson=0.3, frictionAngle=0.3, density=2650))
O.bodies.append(utils.wall((0, 0, 0), axis=2, material=mat))
for k in range(N):
    for j in range(N):
        for i in range(N):
            O.bodies.append(utils.sphere(((i + 0.5) * A, (j + 0.5) * A, (k + 0.5) * A), R, material=mat))
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                             [Law2_ScGeom_FrictPhys_CundallStrack()]),
             NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.4)]
O.dt = 1e-7
O.run(2, True)

box = ((0.0, 0.0, 0.0), (N * A, N * A, (N + 0.5) * A))
failures = []
snap = fa.from_yade(O, box)
net = fa.ContactNetwork(snap)
layers = fa.Layers(1).compute(snap)
z = fa.CoordinationNumber().compute(net, layers)
ms = fa.StableFraction().compute(net, layers)
counts = sorted(np.asarray(net.counts).tolist())
if net.num_contacts != 54 or net.num_wall_contacts != 9:
    failures.append("54 contacts and 9 wall contacts expected, got %d and %d" % (net.num_contacts, net.num_wall_contacts))
if counts != [3] * 8 + [4] * 12 + [5] * 6 + [6]:
    failures.append("n_c: %s" % counts)
if z.bed["Z"] != 4.0 or abs(ms.bed["Ms"] - 19 / 27) > 4 * np.spacing(1.0):
    failures.append("Z %r (4), Ms %r (19/27)" % (z.bed["Z"], ms.bed["Ms"]))
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "scene.h5")
    fsnap.write_snapshot(path, O, box=box)
    a = fa.analyse(snap, layers=1, name=path)
    b = fa.analyse(path, layers=1)
    if a != b:
        failures.append("from_yade and the written snapshot differ")
print("\n".join(failures) or "fluidise.analysis on a YADE scene: OK")
sys.exit(1 if failures else 0)
