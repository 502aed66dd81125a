# SPDX-License-Identifier: MIT
"""The small bed of the YADE scripts in this folder: ``n`` spheres (radius 0.5 mm +- 20 %, density 2650,
E = 30 MPa, frictionless until ``fluidise.yade.set_friction``) in a cloud 20 mm tall above a floor between
four walls 10 mm apart, Hertz-Mindlin, gravity, local damping 0.2, DEM step 2e-6 s (0.4 x the P-wave step of
the smallest sphere). Grains first (ids 0..n-1), then the walls. ``periodic_bed``: the same grains in a
periodic cell 10 mm wide (no walls) above a floor of facets, as the column's periodic sides have it."""
from yade import pack, utils
from yade.wrapper import (Bo1_Facet_Aabb, Bo1_Sphere_Aabb, Bo1_Wall_Aabb, ForceResetter, FrictMat,
                          Ig2_Facet_Sphere_ScGeom, Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom,
                          InsertionSortCollider, InteractionLoop, Ip2_FrictMat_FrictMat_MindlinPhys,
                          Law2_ScGeom_MindlinPhys_Mindlin, NewtonIntegrator)


def walled_bed(O, n=300, seed=1):
    """Builds the scene in ``O`` (YADE's Omega); returns the grain ids."""
    walls = _materials(O)
    sp = pack.SpherePack()
    sp.makeCloud((0, 0, 0), (0.01, 0.01, 0.02), rMean=0.0005, rRelFuzz=0.2, num=n, seed=seed)
    ids = list(sp.toSimulation())
    for w in (utils.wall((0, 0, 0), axis=2, sense=1, material=walls),
              utils.wall((0, 0, 0), axis=0, sense=1, material=walls),
              utils.wall((0.01, 0, 0), axis=0, sense=-1, material=walls),
              utils.wall((0, 0, 0), axis=1, sense=1, material=walls),
              utils.wall((0, 0.01, 0), axis=1, sense=-1, material=walls)):
        O.bodies.append(w)
    _engines(O, Bo1_Wall_Aabb(), Ig2_Wall_Sphere_ScGeom())
    return ids


def _materials(O):
    """The grains' and the walls' materials (frictionless until set_friction); returns the walls' id."""
    O.materials.append(FrictMat(young=3e7, poisson=0.3, density=2650, frictionAngle=0.0, label="grains"))
    return O.materials.append(FrictMat(young=3e7, poisson=0.3, density=2650, frictionAngle=0.0, label="walls"))


def _engines(O, bound, geom):
    """Hertz-Mindlin, gravity, local damping 0.2 and the DEM step; ``bound`` and ``geom`` the walls' or the
    floor tiles' functors."""
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), bound]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), geom],
                                 [Ip2_FrictMat_FrictMat_MindlinPhys()], [Law2_ScGeom_MindlinPhys_Mindlin()]),
                 NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.2)]
    O.dt = 2e-6


def periodic_bed(O, n=300, seed=1):
    """The grains of ``walled_bed`` in a periodic cell 10 x 10 x 40 mm over a floor of fixed facets at z = 0
    (fluidise.column_scene.plane_tiles); returns the grain ids."""
    from fluidise.column_scene import plane_tiles
    O.periodic = True
    walls = _materials(O)
    sp = pack.SpherePack()
    sp.makeCloud((0, 0, 0), (0.01, 0.01, 0.02), rMean=0.0005, rRelFuzz=0.2, num=n, seed=seed, periodic=True)
    sp.translate((0, 0, 0.001))  # clear of the floor
    ids = list(sp.toSimulation())
    O.cell.setBox(0.01, 0.01, 0.04)
    for f in plane_tiles(0.01, 0.0, O.materials[walls]):
        O.bodies.append(f)
    _engines(O, Bo1_Facet_Aabb(), Ig2_Facet_Sphere_ScGeom())
    return ids
