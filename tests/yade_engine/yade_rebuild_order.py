# SPDX-License-Identifier: MIT
"""fluidise.yade.rebuild_in_id_order in real YADE: re-making a scene's bodies and contacts in id order
changes nothing but where they lie in memory.

A bed of 300 frictional spheres (mu = 0.3) settled on a floor between four walls (unbalanced force < 0.01),
saved in memory; then 400 DEM steps (a), the saved scene again, re-made, and the same 400 steps (b).
References and tolerances:
- right after the rebuild: every body's id, kind, position, velocity, angular velocity, orientation, mass,
  inertia, fixity and mask, every contact (the same pairs) and its Hertz-Mindlin memory (elastic shear
  force, friction, stiffnesses, normal force), the time, step count and DEM step: equal, bit for bit
  (they are copied).
- after the 400 steps: (b) against (a). Not bit for bit: the contacts are summed in another order (each
  grain's force, round-off 1e-16 relative) and their geometry is made afresh from the positions (the law's
  shear-force rotation of the first step starts from the current normal), and the bed still creeps
  (unbalanced force 0.005), which amplifies them: measured 8e-16 m and 7e-10 of the largest normal force.
  Tolerances: positions within 1e-13 m (2.5e-10 of the smallest radius), contact forces within 1e-7 of the
  largest normal force, the same contacts. What they catch: a contact re-made without its memory starts
  with no shear force (a difference of order the shear forces, 0.1-0.3 of the normal ones), a body with
  another mass or inertia moves differently from the first step (1e-6 m over 400 steps at these forces).
"""
import os
import sys

import numpy as np
from yade import utils
from yade.wrapper import *  # noqa: F401,F403

import fluidise.yade as fy
from walled_bed import walled_bed


def fail(msg):
    print("FAIL: " + msg)
    sys.stdout.flush()
    os._exit(1)


ids = walled_bed(O)  # 300 spheres above a floor between four walls (walled_bed.py)
while True:
    O.run(5000, True)
    if O.time > 0.08 and utils.unbalancedForce() < 0.05:
        break
    if O.time > 1.0:
        fail("the bed did not settle (unbalanced %.3g)" % utils.unbalancedForce())
fy.set_friction(O, ids, 0.3, 0.3)
while utils.unbalancedForce() > 0.01:
    O.run(2000, True)
    if O.time > 2.0:
        fail("the frictional bed did not settle (unbalanced %.3g)" % utils.unbalancedForce())
print("settled at t = %.3f s, unbalanced %.2g" % (O.time, utils.unbalancedForce()))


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


O.saveTmp("settled")
before, mem0, scene0 = bodies(), memory(), (O.time, O.iter, O.dt)
O.run(400, True)
pos_a = np.array([tuple(O.bodies[i].state.pos) for i in ids])
pairs_a, f_a = forces()

O.loadTmp("settled")
n = fy.rebuild_in_id_order(O)
if bodies() != before:
    fail("the bodies differ right after the rebuild")
mem1 = memory()
if any(not np.array_equal(mem0[k], mem1[k]) for k in mem0) or (O.time, O.iter, O.dt) != scene0:
    fail("the contacts' memory or the scene's time differ right after the rebuild")
print("rebuilt: %d bodies, %d contacts, bit for bit" % (len(before), n))
O.run(400, True)
pos_b = np.array([tuple(O.bodies[i].state.pos) for i in ids])
pairs_b, f_b = forces()
if not np.array_equal(pairs_a, pairs_b):
    fail("the contacts after 400 steps differ (%d vs %d)" % (len(pairs_a), len(pairs_b)))
dx = float(np.max(np.abs(pos_a - pos_b)))
df = float(np.max(np.abs(f_a - f_b))) / float(np.max(np.linalg.norm(f_a[:, :3], axis=1)))
print("after 400 steps: max |dx| %.3g m (tolerance 1e-13), contact forces %.3g of the largest (tolerance 1e-7)"
      % (dx, df))
if not dx <= 1e-13 or not df <= 1e-7:
    fail("the rebuilt scene steps differently")
try:
    O.bodies.append(utils.facet([(0, 0, 0), (1e-3, 0, 0), (0, 1e-3, 0)]))
    fy.rebuild_in_id_order(O)
    fail("a scene with a facet was re-made")
except ValueError as e:
    print("a facet: %s" % e)
print("rebuild_in_id_order: ok")
sys.stdout.flush()
os._exit(0)
