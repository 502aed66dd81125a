# SPDX-License-Identifier: MIT
"""The DEM step from the contact stiffnesses (fluidise.dem_step.stable_step) on a stiff bed in real
YADE: a simple-cubic packing of 0.4 mm quartz spheres at the paper's E = 70 GPa settled under gravity between
walls, then run without local damping.

References and tolerances:
- stable at the column's step (dem_dt_safety 0.5 x sqrt(m/K)): the bed at rest stays at rest, its kinetic
  energy over 3000 steps never exceeds its starting value by more than 1e-3 of the gravitational energy
  scale m g r of one grain (round-off of the static overlaps; an unstable step grows it by orders of
  magnitude), and no grain moves by more than 1e-3 of its radius;
- the step means what it says: at 3 x sqrt(m/K), beyond the leap-frog limit 2 / omega_max (omega_max^2
  <= 2 K / m for a body on springs shared with neighbours), the same bed blows up (kinetic energy x 1e6);
- the lever: the stiffness step is longer than the P-wave bound r sqrt(rho/E) (the settled bed's Hertz
  contacts are far softer than the solid), printed as a ratio.
"""
import math
import os
import sys

import numpy as np
from yade import utils
from yade.wrapper import *  # noqa: F401,F403

from fluidise.dem_step import pwave_time_step
from fluidise.yade import stable_dem_step

E, NU, RHO, R, G = 70e9, 0.3, 2650.0, 0.2e-3, 9.81
L = 12 * R


def fail(msg):
    print("FAIL " + msg)
    sys.stdout.flush()
    os._exit(1)


mat = O.materials.append(FrictMat(young=E, poisson=NU, density=RHO, frictionAngle=math.atan(0.3)))
for w in (utils.wall((0, 0, 0), axis=0, sense=1, material=mat), utils.wall((L, 0, 0), axis=0, sense=-1, material=mat),
          utils.wall((0, 0, 0), axis=1, sense=1, material=mat), utils.wall((0, L, 0), axis=1, sense=-1, material=mat),
          utils.wall((0, 0, 0), axis=2, sense=1, material=mat)):
    O.bodies.append(w)
# A simple-cubic packing that fills the box (6 x 6 columns of 4 spheres, touching the walls and each
# other), its spheres grown by 1e-6 R: every neighbour pair starts in contact with an overlap (4e-10 m) of
# the order of the static Hertz overlap under the bed's weight, so the bed settles at once.
ids = [O.bodies.append(utils.sphere(((2 * i + 1) * R, (2 * j + 1) * R, (2 * k + 1) * R), R * (1 + 1e-6), material=mat))
       for i in range(6) for j in range(6) for k in range(4)]
mm = MatchMaker(algo="val", val=0.3)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                             [Ip2_FrictMat_FrictMat_MindlinPhys(en=mm, es=mm)], [Law2_ScGeom_MindlinPhys_Mindlin()]),
             NewtonIntegrator(gravity=(0, 0, -G), damping=0.3, label="newton")]
pwave = pwave_time_step(2 * R, RHO, E)
O.dt = 0.5 * pwave
for _ in range(200):
    O.run(1000, True)
    if utils.unbalancedForce() < 1e-2:
        break
unb = utils.unbalancedForce()
print("%d spheres settled: unbalanced force %.2g after %d steps" % (len(ids), unb, O.iter))
if not unb < 1e-2:
    fail("the bed did not settle (unbalanced force %.3g)" % unb)
newton.damping = 0.0


def kinetic():
    return sum(0.5 * O.bodies[b].state.mass * O.bodies[b].state.vel.squaredNorm() +
               0.5 * O.bodies[b].state.inertia[0] * O.bodies[b].state.angVel.squaredNorm() for b in ids)


bodies = [O.bodies[b] for b in ids]
crit = stable_dem_step(O, ids, E, NU)  # the column's own rule (fluidise.yade), no design impact
print("stiffness step sqrt(m/K) = %.4g s = %.1f x the P-wave bound %.4g s" % (crit, crit / pwave, pwave))
if not crit > pwave:
    fail("the stiffness step %.3g s is not longer than the P-wave bound %.3g s" % (crit, pwave))

O.saveTmp("rest")
scale = bodies[0].state.mass * G * R
x0 = np.array([tuple(b.state.pos) for b in bodies])
O.dt = 0.5 * crit
k0, kmax = kinetic(), 0.0
for _ in range(30):
    O.run(100, True)
    kmax = max(kmax, kinetic())
moved = float(np.max(np.linalg.norm(np.array([tuple(b.state.pos) for b in bodies]) - x0, axis=1)))
print("at 0.5 sqrt(m/K): kinetic energy %.3g -> max %.3g J (m g r = %.3g J), largest displacement %.3g r"
      % (k0, kmax, scale, moved / R))
if not kmax <= k0 + 1e-3 * scale:
    fail("the bed at rest gained kinetic energy at the stiffness step: %.3g J > %.3g J + 1e-3 m g r" % (kmax, k0))
if not moved <= 1e-3 * R:
    fail("a grain of the bed at rest moved by %.3g r" % (moved / R))

O.loadTmp("rest")
newton = [e for e in O.engines if type(e).__name__ == "NewtonIntegrator"][0]
newton.damping = 0.0
O.dt = 3.0 * crit
k0 = kinetic()
grown = 0.0
for _ in range(30):
    O.run(100, True)
    k = kinetic()
    if not math.isfinite(k):
        grown = float("inf")
        break
    grown = max(grown, k)
print("at 3 sqrt(m/K): kinetic energy %.3g -> max %.3g J" % (k0, grown))
if not grown > 1e6 * max(k0, 1e-12 * scale):
    fail("beyond the stability limit the bed did not blow up (%.3g J): the step says nothing" % grown)
print("dem step: ok")
sys.stdout.flush()
os._exit(0)
