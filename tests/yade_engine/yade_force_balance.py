# SPDX-License-Identifier: MIT
"""fluidise.yade.force_balance in real YADE: the parts of a scene add up to YADE's own unbalanced force.

Reference: ``utils.unbalancedForce()`` (YADE's Shop::unbalancedForce: mean |F + m g| over the dynamic bodies
/ mean |F_n + F_s| over the real contacts) of a bed of 300 spheres on a floor between four walls,
caught while it settles (unbalanced force 0.6-0.9: grains still landing) and again after friction is
switched on. The whole scene, and the same scene cut into three parts (grains by id mod 3, each contact
counted by the owner of its lower grain id, as the workers of an --mpi run count them), must give YADE's
value and its grain-grain contact count. Tolerance 1e-12 relative: the same sums in another order (round-off
of a few hundred terms at 1e-16 each).
"""
import sys

from yade import utils
from yade.wrapper import *  # noqa: F401,F403

import fluidise.yade as fy
from walled_bed import walled_bed


def fail(msg):
    print("FAIL: " + msg)
    sys.stdout.flush()
    import os
    os._exit(1)


ids = walled_bed(O)  # 300 spheres above a floor between four walls (walled_bed.py)
grains = set(ids)


def check(label):
    want = utils.unbalancedForce()
    n_gg = sum(1 for it in O.interactions if it.isReal and it.id1 in grains and it.id2 in grains)
    whole = fy.unbalanced_of([fy.force_balance(O, ids)])
    parts = fy.unbalanced_of([fy.force_balance(O, ids, [i for i in ids if i % 3 == k]) for k in range(3)])
    print("%s: YADE %.15g (%d grain contacts); whole %.15g (%d); 3 parts %.15g (%d)"
          % (label, want, n_gg, whole[0], whole[1], parts[0], parts[1]))
    for name, (u, n) in (("whole", whole), ("3 parts", parts)):
        if abs(u - want) > 1e-12 * want:
            fail("%s %s: unbalanced force %.17g, YADE's %.17g" % (label, name, u, want))
        if n != n_gg:
            fail("%s %s: %d grain-grain contacts, YADE's interactions hold %d" % (label, name, n, n_gg))
    if n_gg < 300:
        fail("%s: only %d grain contacts: the bed has not formed, the check means little" % (label, n_gg))


O.run(60000, True)  # 0.12 s: fallen (0.064 s from the top) and settling
check("settling, mu = 0")
fy.set_friction(O, ids, 0.3, 0.1)
mus = sorted({round(it.phys.tangensOfFrictionAngle, 12) for it in O.interactions if it.isReal})
if mus != [0.1, 0.3]:
    fail("set_friction: the contacts have friction coefficients %s, want [0.1, 0.3]" % mus)
O.run(2000, True)
check("after friction mu = 0.3 / 0.1")
print("force_balance: OK")
sys.stdout.flush()
import os  # noqa: E402
os._exit(0)
