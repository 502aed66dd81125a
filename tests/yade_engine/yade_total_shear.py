# SPDX-License-Identifier: MIT
"""fluidise.yade.TotalShearSpring in real YADE: two Hertz-Mindlin spheres sheared a little, then unloaded
normally (pure separation, no tangential motion).

Reference: LIGGGHTS's total-displacement spring f_t = k_t u_t with k_t = 8 G* sqrt(R* delta): under
pure normal unloading from overlap delta_0 to delta_1 the shear force scales by sqrt(delta_1 / delta_0);
YADE's incremental law keeps it. Tolerances: 1e-6 of the ratio for both on the law's state
(``phys.shearElastic``): for the spring, k_t is YADE's own, updated with the overlap every step, and the
runner rescales the state to it after every step (the grains feel it one step later), for the incremental
law (a motion along the contact normal leaves the shear force unchanged but for the normal's rotation
by the 0.1 um of shear, ~1e-8 rad). The shear force stays below
the Coulomb limit throughout (checked), so neither law is capped.
"""
import math
import sys

from yade import utils
from yade.wrapper import *  # noqa: F401,F403

from fluidise.yade import TotalShearSpring

R, E, NU, MU = 1e-3, 1e7, 0.3, 0.5
DT, V = 1e-6, 1e-3


def run(total):
    O.reset()
    mat = O.materials.append(FrictMat(young=E, poisson=NU, density=2650, frictionAngle=math.atan(MU)))
    a = O.bodies.append(utils.sphere((0, 0, 0), R, material=mat, fixed=True))
    b = O.bodies.append(utils.sphere((0, 0, 2 * R - 2e-5), R, material=mat))
    O.bodies[b].state.blockedDOFs = "xyzXYZ"  # kinematics imposed through the velocity
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_MindlinPhys()],
                                 [Law2_ScGeom_MindlinPhys_Mindlin()]),
                 NewtonIntegrator(gravity=(0, 0, 0), damping=0.0)]
    if total:
        TotalShearSpring(O).attach()
    O.dt = DT
    st = O.bodies[b].state
    st.vel = (V, 0, 0)  # shear: 100 steps of 1 nm
    for _ in range(100):
        O.step()
    st.vel = (0, 0, 0)
    O.step()
    i = O.interactions[a, b]
    d0, ft0, fn0 = i.geom.penetrationDepth, i.phys.shearForce.norm(), i.phys.normalForce.norm()
    # unload from 20 to 5 um of overlap in 500 steps, along the contact normal (no tangential motion)
    st.vel = i.geom.normal * (15e-6 / (500 * DT))
    for _ in range(500):
        O.step()
        i = O.interactions[a, b]
        if not i.phys.shearForce.norm() < MU * i.phys.normalForce.norm():
            sys.exit("the shear force reached the Coulomb limit: the test would not test the spring")
    i = O.interactions[a, b]
    # the law's state after the runner (what the next step starts from); shearForce, what the grains
    # felt in the last step, is one step behind it (0.3 % here: the overlap changes by 0.6 % per step)
    d1, ft1 = i.geom.penetrationDepth, i.phys.shearElastic.norm()
    return d0, d1, ft0, ft1, fn0


failures = []
for total, name in ((False, "incremental (YADE)"), (True, "total (TotalShearSpring)")):
    d0, d1, ft0, ft1, fn0 = run(total)
    expected = math.sqrt(d1 / d0) if total else 1.0
    tol = 1e-6
    ratio = ft1 / ft0
    ok = abs(ratio - expected) <= tol * expected
    print("%s %s: overlap %.3g -> %.3g m, f_t %.4g -> %.4g N (ratio %.6f, expected %.6f; f_t / mu f_n at start %.3f)"
          % ("ok  " if ok else "FAIL", name, d0, d1, ft0, ft1, ratio, expected, ft0 / (MU * fn0)))
    if not ok:
        failures.append(name)
sys.stdout.flush()
if failures:
    print("shear law test failed: %s" % ", ".join(failures))
    sys.stdout.flush()
    import os
    os._exit(1)
print("total-displacement spring follows k_t; the incremental law keeps f_t")
sys.stdout.flush()
import os  # noqa: E402
os._exit(0)
