# SPDX-License-Identifier: MIT
"""fluidise.yade.rebuild_in_id_order in real YADE: re-making a scene's bodies and contacts in id order
changes nothing but where they lie in memory.

A bed of 300 frictional spheres (mu = 0.3) settled on a floor between four walls (unbalanced force < 0.01),
saved in memory; then 400 DEM steps (a), the saved scene again, re-made, and the same 400 steps (b). Then
the same in a periodic cell over a floor of facets (walled_bed.periodic_bed: ~180 of its ~880 contacts
reach across the cell's sides, which the re-made contacts must touch through the same image).
References and tolerances:
- right after the rebuild: every body's id, kind, position, velocity, angular velocity, orientation, mass,
  inertia, fixity and mask, every contact (the same pairs) and its Hertz-Mindlin memory (elastic shear
  force, friction, stiffnesses, normal force, normal, image), the time, step count and DEM step: equal, bit
  for bit (they are copied).
- after the 400 steps: (b) against (a). Not bit for bit: the contacts are summed in another order (each
  grain's force, round-off 1e-16 relative) and their geometry is made afresh from the positions (with the
  saved normals), and the bed still creeps (unbalanced force 0.004-0.005), which amplifies round-off:
  measured 1.1e-19 m and 4.2e-13 of the largest normal force between walls, 0 m and 2.8e-17 in the
  periodic cell. Tolerances: positions within 1e-13 m (2.5e-10 of the smallest radius), contact forces
  within 1e-10 of the largest normal force (250x the largest measured), the same contacts. What they
  catch: a contact re-made without its memory starts with no shear force (a difference of order the shear
  forces, 0.1-0.3 of the normal ones), one re-made without its normal skips a step's turn of its shear
  force (2.5e-4 in a deposition's unbalanced force, column_resume.py), one through another image pushes
  the wrong way, a body with another mass or inertia moves differently from the first step (1e-6 m over
  400 steps at these forces).
"""
import os
import sys

import numpy as np
from yade import utils
from yade.wrapper import *  # noqa: F401,F403

import fluidise.yade as fy
from walled_bed import periodic_bed, walled_bed


def fail(msg):
    print("FAIL: " + msg)
    sys.stdout.flush()
    os._exit(1)


def bodies():
    return [(b.id, type(b.shape).__name__, tuple(b.state.pos), tuple(b.state.vel), tuple(b.state.angVel),
             tuple(b.state.ori), b.state.mass, tuple(b.state.inertia), b.dynamic, b.state.blockedDOFs, b.mask)
            for b in O.bodies]


def memory():
    m = fy.contact_memory(O)
    order = np.lexsort((m["contact_ids"][:, 1], m["contact_ids"][:, 0]))
    return {k: v[order] for k, v in m.items()}


def forces():
    m = memory()
    return m["contact_ids"], np.hstack([m["normal_force"], m["shear_elastic"]])


def check(label, make_bed):
    O.reset()
    ids = make_bed(O)
    while True:
        O.run(5000, True)
        if O.time > 0.08 and utils.unbalancedForce() < 0.05:
            break
        if O.time > 1.0:
            fail("%s: the bed did not settle (unbalanced %.3g)" % (label, utils.unbalancedForce()))
    fy.set_friction(O, ids, 0.3, 0.3)
    while utils.unbalancedForce() > 0.01:
        O.run(2000, True)
        if O.time > 2.0:
            fail("%s: the frictional bed did not settle (unbalanced %.3g)" % (label, utils.unbalancedForce()))
    across = sum(1 for it in O.interactions if it.isReal and tuple(it.cellDist) != (0, 0, 0))
    print("%s: settled at t = %.3f s, unbalanced %.2g, %d contacts across the cell's sides"
          % (label, O.time, utils.unbalancedForce(), across))
    O.saveTmp("settled")
    before, mem0, scene0 = bodies(), memory(), (O.time, O.iter, O.dt)
    O.run(400, True)
    pos_a = np.array([tuple(O.bodies[i].state.pos) for i in ids])
    pairs_a, f_a = forces()

    O.loadTmp("settled")
    n = fy.rebuild_in_id_order(O)
    after = bodies()
    if after != before:
        first = next(k for k, (x, y) in enumerate(zip(before, after)) if x != y)
        fail("%s: the bodies differ right after the rebuild (body %d: %s, before %s)"
             % (label, first, after[first], before[first]))
    mem1 = memory()
    if any(not np.array_equal(mem0[k], mem1[k]) for k in mem0) or (O.time, O.iter, O.dt) != scene0:
        fail("%s: the contacts' memory or the scene's time differ right after the rebuild" % label)
    print("%s: rebuilt: %d bodies, %d contacts, bit for bit" % (label, len(before), n))
    O.run(400, True)
    pos_b = np.array([tuple(O.bodies[i].state.pos) for i in ids])
    pairs_b, f_b = forces()
    if not np.array_equal(pairs_a, pairs_b):
        fail("%s: the contacts after 400 steps differ (%d vs %d)" % (label, len(pairs_a), len(pairs_b)))
    dx = float(np.max(np.abs(pos_a - pos_b)))
    df = float(np.max(np.abs(f_a - f_b))) / float(np.max(np.linalg.norm(f_a[:, :3], axis=1)))
    print("%s: after 400 steps: max |dx| %.3g m (tolerance 1e-13), contact forces %.3g of the largest (tolerance 1e-10)"
          % (label, dx, df))
    if not dx <= 1e-13 or not df <= 1e-10:
        fail("%s: the rebuilt scene steps differently" % label)


check("walls", walled_bed)
check("periodic", periodic_bed)
try:
    O.bodies.append(utils.box((0, 0, 0.03), (1e-3, 1e-3, 1e-3)))
    fy.rebuild_in_id_order(O)
    fail("a scene with a box was re-made")
except ValueError as e:
    print("a box: %s" % e)
print("rebuild_in_id_order: ok")
sys.stdout.flush()
os._exit(0)
