# SPDX-License-Identifier: MIT
"""The DEM time step: the P-wave bound, and the stable step of the actual Hertz-Mindlin contacts.

The explicit (leap-frog) integration of a body of mass m on springs of total stiffness K is stable for
dt < 2 sqrt(m / K). ``stable_step`` returns min over bodies and axes of sqrt(m / K_a) and
sqrt(I / K_rot,a) (the convention of YADE's GlobalStiffnessTimeStepper, i.e. half the critical step
already) with the per-body stiffnesses

    K_a     = sum_c kn n_a^2 + ks (1 - n_a^2)          (translation along axis a)
    K_rot,a = sum_c ks r^2 (1 - n_a^2)                 (rotation about a; r the branch length)

of its current contacts (YADE's MindlinPhys stores the tangent Hertz stiffness kn = 3/2 kno sqrt(u_N)
and the Mindlin ks), plus one design impact contact on every body: the Hertz contact of that body
striking a wall at the speed ``v_design``, whose peak overlap is
delta = (15 m v^2 / (16 E* sqrt(R)))^(2/5) (Johnson 1985, Eq. 11.24) and stiffnesses
kn = 2 E* sqrt(R delta), ks = 8 G* sqrt(R delta) (Mindlin). The impact term keeps the step stable for
collisions the current state does not show yet (a grain thrown off the bed, a bed that lifts).

At scaled stiffness the step is several times the P-wave bound r_min sqrt(rho / E): a settled bed's
overlaps are a tiny fraction of d, so its Hertz stiffness is far below the solid's.
"""
import math

import numpy as np


def pwave_time_step(d_min, rho_s, young):
    """r_min sqrt(rho_s / E) [s] (YADE's utils.PWaveTimeStep for the smallest grain)."""
    return 0.5 * d_min * math.sqrt(rho_s / young)


def effective_moduli(young, poisson):
    """(E*, G*) of a contact between two bodies of the same material (Hertz, Mindlin):
    E* = E / (2 (1 - nu^2)), G* = G / (2 (2 - nu)) with G = E / (2 (1 + nu))."""
    g = young / (2.0 * (1.0 + poisson))
    return young / (2.0 * (1.0 - poisson ** 2)), g / (2.0 * (2.0 - poisson))


def impact_overlap(mass, radius, young, poisson, speed):
    """Peak Hertz overlap [m] of a sphere (mass [kg], radius [m]) striking a rigid-backed wall of the
    same material at ``speed`` [m/s] (elastic; damping only lowers it)."""
    e_star, _ = effective_moduli(young, poisson)
    return (15.0 * mass * speed ** 2 / (16.0 * e_star * np.sqrt(radius))) ** 0.4


def stable_step(mass, inertia, radius, contacts, young, poisson, v_design=0.0):
    """sqrt(m / K) over the bodies (see the module doc) [s].

    mass, inertia, radius: (n,) per body [kg, kg m^2, m]; ``contacts``: dict with ``i``, ``j`` (body
    indices 0..n-1, or -1 for a wall or any body not in the list), ``normal`` (m,3) unit, ``kn``, ``ks``
    (m,) tangent stiffnesses [N/m]; young [Pa], poisson [-]; v_design [m/s] the design impact speed
    (0: the current contacts only). Bodies with no stiffness at all are left out; returns inf if none
    has any."""
    m = np.asarray(mass, dtype=float)
    inert = np.asarray(inertia, dtype=float)
    r = np.asarray(radius, dtype=float)
    n = len(m)
    kt = np.zeros((n, 3))
    kr = np.zeros((n, 3))
    nrm = np.asarray(contacts["normal"], dtype=float).reshape(-1, 3)
    kn = np.asarray(contacts["kn"], dtype=float)
    ks = np.asarray(contacts["ks"], dtype=float)
    n2 = nrm ** 2
    trans = kn[:, None] * n2 + ks[:, None] * (1.0 - n2)
    for side in ("i", "j"):
        idx = np.asarray(contacts[side], dtype=int)
        ok = idx >= 0
        np.add.at(kt, idx[ok], trans[ok])
        np.add.at(kr, idx[ok], ks[ok, None] * (1.0 - n2[ok]) * (r[idx[ok]] ** 2)[:, None])
    if v_design > 0:
        e_star, g_star = effective_moduli(young, poisson)
        root = np.sqrt(r * impact_overlap(m, r, young, poisson, v_design))
        kt += (2.0 * e_star * root)[:, None]
        kr += (8.0 * g_star * root * r ** 2)[:, None]
    with np.errstate(divide="ignore"):
        dt_t = np.sqrt(m[:, None] / kt)
        dt_r = np.sqrt(inert[:, None] / kr)
    return float(min(np.min(dt_t), np.min(dt_r)))
