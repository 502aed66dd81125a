# SPDX-License-Identifier: MIT
"""The column's physics that needs no YADE (fluidise.bed, fluidise.dem_step, fluidise.column), against
analytical values. Run with Debian's /usr/bin/python3 and PYTHONPATH=build/python; exits non-zero
listing every failed check."""
import json
import math
import os
import sys
import tempfile

import numpy as np

from fluidise import bed, column, dem_step

failures = []


def check(ok, what):
    print("%s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


# ---- the resolution of the drag ------------------------------------------------------------------
# The drag is validated at 5-6 cells per d_min (docs/drag.md): no note there, a warning at 4, refused at 2.
check(column.resolution_note(dict(cells_dmin=5.0)) is None, "cells_dmin 5: validated, no note")
check("docs/drag" in (column.resolution_note(dict(cells_dmin=4.0)) or ""), "cells_dmin 4: a warning naming docs/drag")
try:
    column.resolution_note(dict(cells_dmin=2.0))
    check(False, "cells_dmin 2 refused")
except column.ColumnError as e:
    check("cells_dmin" in str(e), "cells_dmin 2 refused, naming the parameter: %s" % e)

# ---- the bed -----------------------------------------------------------------------------------
# bed_top is max(z + r), the analysis's definition (exact: a max of sums).
pos = np.array([[0, 0, 1e-3], [0, 0, 2e-3], [0, 0, 1.9e-3]])
r = np.array([0.5e-3, 0.1e-3, 0.25e-3])
check(bed.bed_top(pos, r) == max(1.5e-3, 2.1e-3, 2.15e-3), "bed_top = max(z + r)")

# Porosity of a simple-cubic packing of spheres of radius a in cells of side 2a: 1 - pi/6 (1e-12).
a = 1e-4
n = bed.porosity(np.full(27, a), (6 * a) ** 2, 6 * a)
check(abs(n - (1 - math.pi / 6)) < 1e-12, "porosity of a simple-cubic packing = 1 - pi/6 (%.6f)" % n)

# Terzaghi: (Gs - 1)(1 - n); quartz at n = 0.4: 1.65 x 0.6 = 0.99 (exact arithmetic, 1e-15).
check(abs(bed.terzaghi_icr(2.65, 0.4) - 0.99) < 1e-15, "Terzaghi i_cr(2.65, 0.4) = 0.99")

# Sauter diameter of equal spheres is their diameter (1e-18 m).
check(abs(bed.sauter_diameter(np.full(5, 2e-4)) - 4e-4) < 1e-18, "d32 of equal spheres = d")

# Kozeny-Carman for d = 0.36 mm, n = 0.4, water: K = g/nu d^2 n^3 / (180 (1-n)^2) (the formula itself,
# 1e-12; the conversion of k to K with g/nu is what is tested).
k = bed.kozeny_carman_conductivity(0.4, 0.36e-3, 1e-6)
ref = 9.81 / 1e-6 * (0.36e-3) ** 2 * 0.4 ** 3 / (180 * 0.6 ** 2)
check(abs(k / ref - 1) < 1e-12 and abs(bed.ergun_conductivity(0.4, 0.36e-3, 1e-6) / k - 180 / 150) < 1e-12,
      "Kozeny-Carman K = %.4g m/s, Ergun 180/150 of it" % k)

# Mehta & Hawley's wall factor A_w = 1 + 2 d / (3 D (1 - n)): d / D = 0.1 at n = 0.4 gives 1 + 0.2 / 1.8
# (the formula, 1e-12); an unbounded bed (D -> infinity) gives 1.
aw = bed.wall_factor(0.4, 0.1e-3, 1e-3)
check(abs(aw - (1 + 0.2 / 1.8)) < 1e-12 and abs(bed.wall_factor(0.4, 0.1e-3, 1e3) - 1) < 1e-6,
      "Mehta-Hawley wall factor %.4f at d/D 0.1, n 0.4" % aw)

# Darcy fit through the origin: exact on q = K i; the deviation reports the worst point.
K, dev = bed.darcy_conductivity([0.0, 0.2, 0.4, 0.6], [0.0, 2e-4, 4e-4, 6e-4])
check(abs(K - 1e-3) < 1e-15 and dev < 1e-12, "Darcy K of an exact line (K = %.3g m/s)" % K)
K, dev = bed.darcy_conductivity([0.5, 1.0], [1.1e-3, 1.0e-3])
check(abs(dev - abs(1.1e-3 - K * 0.5) / (K * 0.5)) < 1e-12, "Darcy fit reports the largest relative deviation")

# The bed's discharge: the mean over the slices inside the bed only. A profile with a bed at 0.35 mm/s and
# free fluid at 0.8-1.2 mm/s around it (as the reference column's stage 1 ended): exactly 0.35 mm/s
# (the lattice mean would be 0.58), the bounds inclusive; no slice in the range is an error.
z = np.linspace(-1e-3, 31e-3, 33)
q = np.where((z >= 0) & (z <= 24e-3), 0.35e-3, 1e-3 + 0.2e-3 * np.sin(z * 1e3))
check(abs(bed.bed_discharge(z, q, 0.0, 24e-3) - 0.35e-3) < 1e-15 and abs(np.mean(q) - 0.35e-3) > 1e-4,
      "bed discharge %.4g m/s of a profile whose lattice mean is %.4g m/s" % (bed.bed_discharge(z, q, 0.0, 24e-3), np.mean(q)))
try:
    bed.bed_discharge(z, q, 40e-3, 50e-3)
    check(False, "bed_discharge without a slice in the range raises")
except ValueError as e:
    check("no lattice slice" in str(e), "bed_discharge without a slice: %s" % e)

# Layer plan: the REV rule. A 10 mm bed of d_max 0.45 mm: boundary 0.45 mm, room 9.55 mm, 2 d_max = 0.9 mm
# -> 10 layers fit (10.6); a 2.77 mm bed -> floor(2.32 / 0.9) = 2 layers (reduced, said in the note).
pl = bed.layer_plan(10e-3, 0.45e-3, 10)
check(pl.layers == 10 and not pl.reduced and abs(pl.thickness - 0.955e-3) < 1e-15, "10 layers in a 10 mm bed")
pl = bed.layer_plan(2.77e-3, 0.45e-3, 10)
check(pl.layers == 2 and pl.reduced and pl.thickness >= 0.9e-3 and "only 2" in pl.note(),
      "2.77 mm bed holds 2 layers of >= 2 d_max: %s" % pl.note())
try:
    bed.layer_plan(1.0e-3, 0.45e-3, 10)
    check(False, "a bed too short for one layer raises")
except ValueError as e:
    check("too short" in str(e), "a bed too short for one layer raises: %s" % e)

# The slab porosity: a sphere inside the slab counts whole, one centred on a plane half (exact
# spherical segments, 1e-12); a slab through a simple-cubic packing's mid-planes gives 1 - pi/6.
a = 1e-4
vol = 4.0 / 3.0 * math.pi * a ** 3
n_in = bed.slab_porosity([[0, 0, 5 * a]], [a], (4 * a) ** 2, 0.0, 10 * a)
n_half = bed.slab_porosity([[0, 0, 0.0]], [a], (4 * a) ** 2, 0.0, 10 * a)
check(abs((1 - n_in) * (4 * a) ** 2 * 10 * a / vol - 1) < 1e-12 and abs((1 - n_half) * (4 * a) ** 2 * 10 * a / vol - 0.5) < 1e-12,
      "slab porosity: a whole sphere inside, half of one on the floor plane")
sc = np.array([[2 * a * i + a, 2 * a * j + a, 2 * a * k + a] for i in range(3) for j in range(3) for k in range(4)])
n_sc = bed.slab_porosity(sc, np.full(len(sc), a), (6 * a) ** 2, 2 * a, 6 * a)
check(abs(n_sc - (1 - math.pi / 6)) < 1e-12, "slab porosity of a simple-cubic packing between cell planes = 1 - pi/6 (%.6f)" % n_sc)

# Ergun: 150 mu u (1-n)^2 / (n^3 d^2) + 1.75 rho u^2 (1-n) / (n^3 d) (the formula, 1e-12); without the
# inertial term it is the Darcy limit whose conductivity is ergun_conductivity (1e-12).
u, nn, dd = 2e-3, 0.4, 0.36e-3
ref = 150 * 1e-3 * u * 0.6 ** 2 / (0.4 ** 3 * dd ** 2) + 1.75 * 1000 * u * u * 0.6 / (0.4 ** 3 * dd)
check(abs(bed.ergun_gradient(u, nn, dd, 1000.0, 1e-6) / ref - 1) < 1e-12, "Ergun's gradient with its inertial term")
lin = bed.ergun_gradient(u, nn, dd, 1000.0, 1e-6, inertia=False)
check(abs(1000.0 * 9.81 * u / lin / bed.ergun_conductivity(nn, dd, 1e-6) - 1) < 1e-12,
      "Ergun without inertia: K = rho g u / gradient = ergun_conductivity")
check(np.allclose(bed.ergun_gradient(np.array([u, 2 * u]), nn, dd, 1000.0, 1e-6),
                  [bed.ergun_gradient(u, nn, dd, 1000.0, 1e-6), bed.ergun_gradient(2 * u, nn, dd, 1000.0, 1e-6)], rtol=1e-14),
      "Ergun's gradient of an array of velocities")

# ---- the DEM step ------------------------------------------------------------------------------
# A mass m on one spring k along x (a wall contact): translation sqrt(m/k); with ks = 0 no rotation limit.
m, kk = 2e-8, 50.0
dt = dem_step.stable_step([m], [1.0], [1e-4], dict(i=[0], j=[-1], normal=[[1, 0, 0]], kn=[kk], ks=[0.0]), 1e6, 0.3)
check(abs(dt - math.sqrt(m / kk)) < 1e-18, "one spring: sqrt(m/k) = %.4g s" % dt)
# Two bodies on one contact: each feels the spring (YADE's convention: not the reduced mass).
dt = dem_step.stable_step([m, 4 * m], [1.0, 1.0], [1e-4, 1e-4],
                          dict(i=[0], j=[1], normal=[[0, 0, 1]], kn=[kk], ks=[0.0]), 1e6, 0.3)
check(abs(dt - math.sqrt(m / kk)) < 1e-18, "two bodies: the lighter one limits")
# Rotation: a sphere (I = 2/5 m r^2) with shear stiffness ks at its surface about an axis normal to n:
# K_rot = ks r^2 -> sqrt(I / K_rot) = sqrt(0.4 m / ks), shorter than the translation sqrt(m / ks).
rr = 1e-4
dt = dem_step.stable_step([m], [0.4 * m * rr ** 2], [rr], dict(i=[0], j=[-1], normal=[[1, 0, 0]], kn=[kk], ks=[kk]),
                          1e6, 0.3)
check(abs(dt - math.sqrt(0.4 * m / kk)) < 1e-18, "rotation limits: sqrt(0.4 m / ks)")
# Design impact: Hertz peak overlap (Johnson 1985, Eq. 11.24) and its stiffness. Energy check: the
# Hertz work 8/15 E* sqrt(R) delta^(5/2) equals the kinetic energy m v^2 / 2 (1e-12).
E, nu, v = 3e5, 0.3, 0.1
rho = 2650.0
mm = rho * 4 / 3 * math.pi * rr ** 3
dl = dem_step.impact_overlap(mm, rr, E, nu, v)
es, gs = dem_step.effective_moduli(E, nu)
check(abs(8 / 15 * es * math.sqrt(rr) * dl ** 2.5 / (0.5 * mm * v * v) - 1) < 1e-12,
      "impact overlap %.3g m: Hertz work = kinetic energy" % dl)
dt = dem_step.stable_step([mm], [0.4 * mm * rr ** 2], [rr], dict(i=[], j=[], normal=np.zeros((0, 3)), kn=[], ks=[]),
                          E, nu, v_design=v)
kn = 2 * es * math.sqrt(rr * dl)
ks = 8 * gs * math.sqrt(rr * dl)
check(abs(dt - min(math.sqrt(mm / kn), math.sqrt(0.4 * mm / ks))) < 1e-15 * dt + 1e-30,
      "a free grain's step from the design impact: %.4g s" % dt)
# The stiffness step beats the P-wave bound for a soft, lightly loaded bed: r sqrt(rho/E).
check(abs(dem_step.pwave_time_step(2e-4, rho, E) - 1e-4 * math.sqrt(rho / E)) < 1e-18, "P-wave bound r sqrt(rho/E)")

# ---- parameters and geometry -------------------------------------------------------------------
defaults = dict(psd_mm=[(0.30, 0), (0.45, 100)], n_grains=10, young=1e6, tau=0.56, stages=[0.5, 1.0],
                stage_min_time=0.01, stage_max_time=0.02, collision="bgk")
column.check_params(dict(defaults), defaults)
check(True, "valid parameters pass")
for key, bad, needle in (("young", -5, "young = -5 must be > 0"), ("tau", 0.5, "tau = 0.5 must be > 0.5"),
                         ("n_grains", 2.5, "an integer"), ("collision", "mrt", "one of bgk, trt"),
                         ("stages", [1.0, 0.5], "increasing"), ("young", "soft", "a finite number"),
                         ("psd_mm", [(0.3, 0), (0.2, 100)], "psd_mm"), ("stage_max_time", 0.001, "below")):
    p = dict(defaults)
    p[key] = bad
    try:
        column.check_params(p, defaults)
        check(False, "%s = %r is refused" % (key, bad))
    except column.ColumnError as e:
        check(needle in str(e), "%s = %r is refused: %s" % (key, bad, e))

# The box is lateral_dmax x d_max whatever the lattice; dx divides it with >= cells_dmin cells per d_min.
base = dict(psd_mm=[(0.30, 0), (0.45, 100)], lateral_dmax=12.0, n_grains=2000, plenum_dmax=2.0, headroom=0.3)
for cells in (4.0, 5.0, 8.0):
    g = column.Geometry.of(dict(base, cells_dmin=cells))
    check(abs(g.L - 5.4e-3) < 1e-15 and abs(g.n_lat * g.dx - g.L) < 1e-15 and 0.30e-3 / g.dx >= cells - 1e-9,
          "%g cells: L %.4g mm = %d x %.4g mm, %.3f cells per d_min" % (cells, g.L * 1e3, g.n_lat, g.dx * 1e3,
                                                                    0.30e-3 / g.dx))

# ColumnState: the checkpoint metadata round trip keeps every field.
with tempfile.TemporaryDirectory() as out:
    st = column.ColumnState.fresh(dict(base, cells_dmin=5.0, stages=[0.5], tau=0.56, nu_f=1e-6), out)
    st.ids = [3, 4]
    st.bed = column.Bed(height=3e-3, porosity=0.41, Gs=2.65, i_cr_terzaghi=0.97, d32=3.6e-4,
                        plan=bed.layer_plan(3e-3, 0.45e-3, 10))
    st.rows = [column.StageRow(**{k: (0 if k != "stage" else "hydrostatic") for k in column.STAGE_KEYS})]
    st.completed = 0
    st.save_checkpoint(lambda path: open(path, "w").close(), np.arange(4.0))
    back = column.ColumnState.resume(out)
    check(back.to_json() == json.loads(json.dumps(st.to_json())), "checkpoint metadata round trip")
    check(np.array_equal(np.load(back.checkpoint_path("fluid")), np.arange(4.0)), "fluid state saved")
    # the next stage's checkpoint: files named by stage, meta.json names them, the previous ones go
    st.completed = 1
    st.save_checkpoint(lambda path: open(path, "w").close(), np.arange(5.0))
    back = column.ColumnState.resume(out)
    check(back.checkpoint_files == dict(scene="scene_0002.bin.gz", fluid="fluid_0002.npy")
          and np.array_equal(np.load(back.checkpoint_path("fluid")), np.arange(5.0)), "stage 1's checkpoint")
    check(sorted(os.listdir(os.path.join(out, "checkpoint"))) == ["fluid_0002.npy", "meta.json", "scene_0002.bin.gz"],
          "stage 0's files removed: %s" % sorted(os.listdir(os.path.join(out, "checkpoint"))))
    # a kill between the new files and meta.json: the previous checkpoint is still whole
    st.completed = 2
    real_write = column.write_json
    column.write_json = lambda path, obj: (_ for _ in ()).throw(KeyboardInterrupt("killed"))
    try:
        st.save_checkpoint(lambda path: open(path, "w").close(), np.arange(6.0))
    except KeyboardInterrupt:
        pass
    column.write_json = real_write
    back = column.ColumnState.resume(out)
    check(back.completed == 1 and np.array_equal(np.load(back.checkpoint_path("fluid")), np.arange(5.0)),
          "killed before meta.json: stage 1's checkpoint (stage %d) resumes" % back.completed)
    try:
        column.ColumnState.resume(os.path.join(out, "missing"))
        check(False, "resume of a missing run raises")
    except column.ColumnError as e:
        check("no completed checkpoint" in str(e), "resume of a missing run: %s" % e)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all column package checks passed")
