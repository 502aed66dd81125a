# SPDX-License-Identifier: MIT
"""The fluidisation column: a saturated soil sample under a rising upward hydraulic gradient.

usage: yade -n -x scripts/fluidisation_column.py [--preset demo|paper|test] [--out DIR] [--yes]
           [--stages f1,f2,..] [--psd FILE | --packing SNAPSHOT.h5] [--set KEY=VALUE ...]
           [--stop-after K] [--resume DIR]

Stages (each printed with progress on stderr):
  1. sample: polydisperse spheres from a sieve curve (--psd FILE: size mm, percent finer by mass; a
     sand-like curve is built in; or --packing: the grains of a snapshot, e.g. a LIGGGHTS packing after
     `fluidise convert`, in a column as wide as its box) in a box of rigid frictional walls, lateral
     size >= 12 d_max;
  2. gravity deposition with mu = 0 until equilibrium (unbalanced force below a tolerance and the
     contact count stable over a window), then mu = 0.3 on all contacts and re-equilibrate;
  3. saturation: fluid at rest (PSM lattice), buoyancy on, re-equilibrate -> snapshot "hydrostatic";
  4. the overall gradient i_o is raised stage by stage (fractions of Terzaghi's i_cr = (Gs - 1)(1 - n)
     of this sample; --stages), each until steady (discharge velocity and mean grain speed vary by less
     than a tolerance over a window, between a minimum and a maximum time) -> snapshot per stage;
  5. `fluidise analyse` of all snapshots (reference: hydrostatic) with --critical, figures (PNG) in the
     seed paper's form and a summary (JSON + text) next to the paper's values.
Output in DIR (default results/column-<preset>): snapshots/*.h5, stages.csv, series.json, layers.csv,
figures/*.png, summary.json, summary.txt, checkpoint/ (YADE save + fluid state of the last completed
stage; --resume DIR continues a killed run from there with the same results to round-off).

How the gradient is imposed: the weakly compressible lattice cannot carry an excess pressure drop of
rho_f g i H (a lattice density jump of order 1 at these resolutions), so the mean gradient G = rho_f g i_o
drives the fluid of the bed's cell layers as a body force, the grains get the matching mean-gradient
force, and the lattice carries only the deviations (fluidise.yade.PsmEngine.set_seepage; Coupler.hpp).
The forced layers run from the floor to the current bed top, and the head loss across them is held at
i_o x H0 (H0 the settled bed height), as in a constant-head permeameter: an expanding bed sees
i_o H0 / H.
The lattice is periodic along z: fluid leaving the top re-enters through the plenum below the floor
(a DEM floor wall the fluid passes through, like a porous plate); a DEM top sieve stops the grains.
"""
import ast
import csv
import inspect
import json
import math
import os
import shutil
import subprocess
import sys
import time

import numpy as np
from yade import pack, utils
from yade.wrapper import *  # noqa: F401,F403

_here = os.path.dirname(os.path.abspath(inspect.getframeinfo(inspect.currentframe()).filename))
sys.path.insert(0, os.path.join(_here, "..", "build", "python"))
import fluidise.yade as fy  # noqa: E402
from fluidise.progress import Progress  # noqa: E402
from fluidise.psd import PsdError, SieveCurve  # noqa: E402
from fluidise.steady import SteadyWindow  # noqa: E402

# ---- parameters (SI unless stated) --------------------------------------------------------------
P = dict(
    # sample
    psd_mm=[(0.30, 0), (0.33, 20), (0.36, 45), (0.39, 70), (0.42, 88), (0.45, 100)],  # sieve curve:
    #                         (size [mm], percent finer by mass); a uniform medium sand (d50 0.36 mm). The
    #                         lattice Mach number of the seepage scales as d^3 / nu^2 at fixed tau and
    #                         cells per grain: with water and tau 0.56, grains much above 0.5 mm push the
    #                         pore velocities past Ma 0.3 near i_cr (measured: Ma 0.30 at 0.95 i_cr for
    #                         0.5-0.75 mm) and the solver stops
    n_grains=2000,            # number of spheres
    lateral_dmax=12.0,        # lateral box size in units of d_max (>= 12 as in the paper)
    rho_s=2650.0,             # grain density [kg/m^3] (quartz, Gs = 2.65)
    young=3e5,                # Young's modulus [Pa] (paper: 70e9; see the presets)
    poisson=0.3,              # Poisson's ratio [-]
    mu=0.3,                   # grain-grain friction after deposition [-]
    mu_wall=0.3,              # grain-wall friction after deposition [-] (rigid frictional walls)
    restitution=0.3,          # normal/shear restitution of the Hertz-Mindlin viscous damping [-]
    damping=0.2,              # YADE local damping during dry deposition [-]
    damping_wet=0.05,         # local damping once saturated (the fluid damps physically) [-]
    dem_dt_safety=0.5,        # DEM step = safety x P-wave time step
    seed=7,                   # random seed of the deposition cloud
    # fluid (water) and lattice
    rho_f=1000.0,             # fluid density [kg/m^3]
    nu_f=1e-6,                # kinematic viscosity [m^2/s]
    tau=0.56,                 # relaxation time [-] (the seed paper's Ergun-calibrated value)
    collision="bgk",          # "bgk" (drag within 8 % of Ergun at tau 0.56, scripts/ergun_column.py) or "trt"
    solid_operator="nt",      # PSM operator: "nt" (Owen et al. Eq. 28, the paper's) or "solid-eq" (Eq. 33)
    cells_dmin=5.0,           # lattice cells across the smallest grain (dx = d_min / cells_dmin)
    sub_samples=8,            # sphere mapping sample columns per cell side (volume error 1.1e-3)
    plenum_dmax=2.0,          # free fluid below the floor, in d_max
    headroom=0.3,             # free fluid above the settled bed, as a fraction of its height (expansion room;
    #                         a lifted bed hits the sieve at ~sqrt(2 a h): more room, faster grains, higher Mach)
    g=9.81,                   # gravity [m/s^2]
    # equilibrium tests
    dry_tol=0.01,             # unbalanced force tolerance of the dry equilibria [-]
    dry_window=4,             # ... and the contact count within 1 % over this many checks
    dry_check_steps=2000,     # DEM steps between checks
    dry_max_time=2.0,         # give up waiting after this simulated time [s] (reported)
    # stages
    stages=[0.25, 0.5, 0.75, 0.9, 1.0, 1.1, 1.25],  # overall gradient i_o as fractions of Terzaghi's i_cr
    chunk_lbm=20,             # LBM steps between steady-state samples
    ramp_lbm=200,             # LBM steps over which a stage's gradient is raised (half cosine)
    steady_window=5,          # samples in the steady-state window
    steady_tol=0.05,          # relative variation allowed over the window
    q_floor=2e-4,             # discharge-velocity floor of the relative test [m/s]
    v_floor=1e-3,             # mean-grain-speed floor [m/s]: changes below tol x 1 mm/s count as steady
    stage_min_time=0.02,      # minimum simulated time per stage [s]
    stage_max_time=0.045,     # maximum simulated time per stage [s] (fluidised beds never settle)
    layers=10,                # analysis layers (numbered 1 at the top)
)

PRESETS = {
    # The README's default: the whole pipeline in ~15 minutes on 2 cores. Scaled down: 2000 grains
    # instead of 17,607, E = 0.3 MPa instead of 70 GPa (the stresses are < 60 Pa, so the Hertz overlaps
    # stay below 0.5 % of the radius: the contact network is that of stiff grains, and n_sub =
    # dt_LBM / dt_DEM drops from ~5000 to 11), 0.06 s at most per stage.
    "demo": dict(),
    # The seed paper's setting: 17,607 grains, E = 70 GPa, tau = 0.56, 5 cells per smallest grain (on the
    # default sieve curve: DESIGN.md gives no curve, and much coarser grains break Ma < 0.3, see psd_mm).
    "paper": dict(n_grains=17607, young=70e9, stage_max_time=0.3, dry_max_time=0.5, dry_check_steps=200000),
    # ctest: a few hundred grains, frictionless lateral walls (no silo effect in a 5 d_max column), 5 layers.
    "test": dict(n_grains=600, lateral_dmax=5.0, mu_wall=0.0, layers=5, stages=[0.5, 0.75, 0.9, 1.0, 1.5],
                 dry_max_time=1.0),
}

PAPER_VALUES = dict(i_cr=1.050, i_cr_experiment=1.180, Z_rest_top=4.811, Z_rest_bottom=5.405, Z_onset=4.6,
                    Z50_onset=4, Ms_onset=0.75, B_R_onset_top=5.0, B_R_onset_bottom=17.0,
                    sliding_below_i1=0.10, sliding_at_1_251=0.17, R_onset=1.0, S2=2.72e-5)


class ColumnError(RuntimeError):
    """A run that cannot go on; the message says what and where."""


# ---- command line -------------------------------------------------------------------------------
def parse_args(argv):
    a = dict(preset="demo", out=None, yes=False, stages=None, psd=None, sets=[], stop_after=None, resume=None,
             packing=None)
    it = iter(argv)
    for tok in it:
        try:
            if tok == "--preset":
                a["preset"] = next(it)
            elif tok == "--out":
                a["out"] = next(it)
            elif tok == "--yes":
                a["yes"] = True
            elif tok == "--stages":
                a["stages"] = [float(x) for x in next(it).split(",")]
            elif tok == "--psd":
                a["psd"] = next(it)
            elif tok == "--packing":
                a["packing"] = next(it)
            elif tok == "--set":
                a["sets"].append(next(it))
            elif tok == "--stop-after":
                a["stop_after"] = int(next(it))
            elif tok == "--resume":
                a["resume"] = next(it)
            elif tok in ("-h", "--help"):
                print(__doc__)
                sys.exit(0)
            else:
                raise ColumnError("unknown argument %r (see --help)" % tok)
        except StopIteration:
            raise ColumnError("option %s needs a value" % tok)
        except ValueError as e:
            raise ColumnError("option %s: %s" % (tok, e))
    if a["preset"] not in PRESETS:
        raise ColumnError("--preset must be one of %s, got %r" % (", ".join(PRESETS), a["preset"]))
    return a


def build_params(a):
    p = dict(P)
    p.update(PRESETS[a["preset"]])
    p["preset"] = a["preset"]
    for s in a["sets"]:
        key, _, val = s.partition("=")
        if key not in P:
            raise ColumnError("--set %s: unknown parameter %r (parameters: %s)" % (s, key, ", ".join(sorted(P))))
        try:
            p[key] = ast.literal_eval(val)
        except (ValueError, SyntaxError):
            p[key] = val  # a word, e.g. collision=trt
    if a["stages"] is not None:
        p["stages"] = a["stages"]
    if a["psd"]:
        curve = SieveCurve.read(a["psd"])
        p["psd_mm"] = [(d * 1e3, q) for d, q in zip(curve.sizes, curve.percent)]
    if a.get("packing"):
        packing_params(p, a["packing"])
    if not (p["tau"] > 0.5):
        raise ColumnError("parameter tau = %g must exceed 1/2 (the lattice viscosity (tau - 1/2)/3 must be > 0)"
                          % p["tau"])
    if p["lateral_dmax"] < 12 and p["preset"] != "test":
        print("[column] warning: lateral size %.1f d_max is below the paper's 12 d_max" % p["lateral_dmax"],
              file=sys.stderr)
    return p


def packing_params(p, path):
    """Sample from a schema-v1 snapshot (a LIGGGHTS packing goes through `fluidise convert` first): its
    grains (positions relative to the box's lower corner), their mass-based sieve curve and the box width."""
    from fluidise.snapshot import read_snapshot
    s = read_snapshot(path)
    r = np.asarray(s["radius"], dtype=float)
    if len(r) == 0:
        raise ColumnError("--packing %s: the snapshot has no particles" % path)
    lx = s["box_max"][0] - s["box_min"][0]
    ly = s["box_max"][1] - s["box_min"][1]
    if abs(lx - ly) > 1e-6 * max(lx, ly):
        raise ColumnError("--packing %s: the column is square, but the box is %.6g x %.6g m" % (path, lx, ly))
    d = 2 * r
    dmin, dmax = float(d.min()), float(d.max())
    if dmax < 1.001 * dmin:
        p["psd_mm"] = [(dmin * 1e3, 0), (dmin * 1.001e3, 100)]
    else:
        sizes = np.geomspace(dmin, dmax, 6)
        m = d ** 3
        pct = [0.0] + [100 * float(m[d <= x].sum() / m.sum()) for x in sizes[1:-1]] + [100.0]
        p["psd_mm"] = [(float(x) * 1e3, q) for x, q in zip(sizes, pct)]
    p["n_grains"] = len(r)
    p["lateral_dmax"] = lx / dmax
    p["packing"] = dict(path=os.path.abspath(path), position=(np.asarray(s["position"]) -
                                                             np.asarray(s["box_min"])).tolist(), radius=r.tolist())


# ---- geometry and derived quantities -------------------------------------------------------------
def derived(p):
    curve = SieveCurve([d * 1e-3 for d, _ in p["psd_mm"]], [q for _, q in p["psd_mm"]], where="psd_mm")
    dx = curve.d_min / p["cells_dmin"]
    n_lat = int(math.ceil(p["lateral_dmax"] * curve.d_max / dx))
    L = n_lat * dx
    vs = p["n_grains"] * curve.mean_volume()
    h_bed = vs / (0.60 * L * L)                      # expected bed height (porosity ~0.40)
    n_pl = int(math.ceil(p["plenum_dmax"] * curve.d_max / dx))
    d = dict(curve=curve, dx=dx, L=L, n_lat=n_lat, h_bed_est=h_bed, z_lo=-n_pl * dx,
             dt_lbm=(p["tau"] - 0.5) * dx * dx / (3 * p["nu_f"]))
    set_height(p, d, h_bed)
    return d


def set_height(p, d, h_bed):
    """Top sieve at (1 + headroom) x the bed height (estimated, then the settled one), lattice 2 cells above."""
    dx = d["dx"]
    n_top = int(math.ceil(h_bed * (1 + p["headroom"]) / dx)) + 2
    d.update(z_hi=n_top * dx, z_sieve=(n_top - 2) * dx,
             cells=d["n_lat"] ** 2 * (int(round(-d["z_lo"] / dx)) + n_top))


def dem_dt_estimate(p, curve):
    return p["dem_dt_safety"] * 0.5 * curve.d_min * math.sqrt(p["rho_s"] / p["young"])


def estimate(p, d):
    """Memory and run-time estimate printed before starting (rates measured on the 2-core VM)."""
    cells = d["cells"]
    mem = cells * (2 * 19 * 8 + 2 * (4 + 8) + 8 + 1) + p["n_grains"] * 3000
    n_sub = max(1, int(round(d["dt_lbm"] / dem_dt_estimate(p, d["curve"]))))
    lbm_steps = (len(p["stages"]) + 1) * p["stage_max_time"] / d["dt_lbm"]
    t_lbm = lbm_steps * cells / 9e6                      # ~9 MLUPS for a packed bed, 2 threads
    t_dem = lbm_steps * n_sub * p["n_grains"] / 1.2e6    # ~1.2e6 grain-steps/s (YADE, 1 thread)
    dry_steps = 2 * p["dry_max_time"] / dem_dt_estimate(p, d["curve"])
    t_dry = 0.25 * dry_steps * p["n_grains"] / 1.2e6     # dry equilibria usually end at ~1/4 of the cap
    return dict(memory_GB=mem / 1e9, lattice="%dx%dx%d" % (d["n_lat"], d["n_lat"], cells // d["n_lat"] ** 2),
                n_sub=n_sub, lbm_steps_max=int(lbm_steps), hours_max=(t_lbm + t_dem + t_dry) / 3600)


# ---- DEM scene ----------------------------------------------------------------------------------
def build_scene(p, d):
    """Grains (a deposition cloud from the sieve curve, or --packing) inside the walls of the column."""
    O.reset()
    grains = O.materials.append(FrictMat(young=p["young"], poisson=p["poisson"], density=p["rho_s"],
                                         frictionAngle=0.0, label="grains"))
    walls = O.materials.append(FrictMat(young=p["young"], poisson=p["poisson"], density=p["rho_s"],
                                        frictionAngle=0.0, label="walls"))
    ids = packing_grains(p, grains) if p.get("packing") else cloud_grains(p, d, grains)
    L = d["L"]
    for w in (utils.wall((0, 0, 0), axis=0, sense=1, material=walls),
              utils.wall((L, 0, 0), axis=0, sense=-1, material=walls),
              utils.wall((0, 0, 0), axis=1, sense=1, material=walls),
              utils.wall((0, L, 0), axis=1, sense=-1, material=walls),
              utils.wall((0, 0, 0), axis=2, sense=1, material=walls)):
        O.bodies.append(w)
    engines(p, p["damping"])
    O.dt = dem_dt_estimate(p, d["curve"])
    return ids


def cloud_grains(p, d, material):
    """A random cloud with the sieve curve's mass distribution, ~2 bed heights tall, to deposit."""
    L, curve = d["L"], d["curve"]
    sizes, cumm = curve.yade_psd()
    sp = pack.SpherePack()
    h_cloud = 2.2 * d["h_bed_est"] + 2 * curve.d_max
    made = sp.makeCloud((0, 0, 0), (L, L, h_cloud), psdSizes=sizes, psdCumm=cumm, distributeMass=True,
                        num=p["n_grains"], seed=p["seed"])
    if made < p["n_grains"]:
        raise ColumnError("deposition cloud: only %d of %d grains fit in %.4g x %.4g x %.4g m (raise n_grains' "
                          "box or lower n_grains)" % (made, p["n_grains"], L, L, h_cloud))
    return list(sp.toSimulation(material=material))


def packing_grains(p, material):
    """The grains of --packing at their positions (the deposition then settles them)."""
    return [O.bodies.append(utils.sphere(tuple(x), rad, material=material))
            for x, rad in zip(p["packing"]["position"], p["packing"]["radius"])]


def engines(p, damping):
    mm = MatchMaker(algo="val", val=p["restitution"])
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                        [Ip2_FrictMat_FrictMat_MindlinPhys(en=mm, es=mm)],
                        [Law2_ScGeom_MindlinPhys_Mindlin()]),
        NewtonIntegrator(gravity=(0, 0, -p["g"]), damping=damping, label="newton"),
    ]


def set_friction(p, ids):
    """mu on every grain-grain contact and mu_wall on every grain-wall contact, now and for new ones."""
    for m in O.materials:
        m.frictionAngle = math.atan(p["mu"] if m.label == "grains" else p["mu_wall"])
    grains = set(ids)
    for it in O.interactions:
        if it.isReal:
            both = it.id1 in grains and it.id2 in grains
            it.phys.tangensOfFrictionAngle = p["mu"] if both else p["mu_wall"]


def contact_count(grains):
    return sum(1 for it in O.interactions if it.isReal and it.id1 in grains and it.id2 in grains)


def dry_equilibrium(p, ids, stage, prog):
    """Run until unbalanced force < dry_tol and the contact count is within 1 % over dry_window checks."""
    prog.start_stage(stage)
    grains = set(ids)
    counts = []
    t0 = O.time
    while True:
        O.run(p["dry_check_steps"], True)
        unb = utils.unbalancedForce()
        counts.append(contact_count(grains))
        win = counts[-p["dry_window"]:]
        stable = len(win) == p["dry_window"] and max(win) - min(win) <= 0.01 * max(win)
        prog.update(O.iter, O.time, done=O.time - t0, total=p["dry_max_time"], force=True,
                    extra="unbalanced=%.3g contacts=%d" % (unb, counts[-1]))
        if unb < p["dry_tol"] and stable:
            return dict(stage=stage, reached=True, time=O.time - t0, unbalanced=unb, contacts=counts[-1])
        if O.time - t0 > p["dry_max_time"]:
            print("[column] warning: %s: equilibrium not reached within %.3g s (unbalanced %.3g, contacts %s)"
                  % (stage, p["dry_max_time"], unb, win), file=sys.stderr)
            return dict(stage=stage, reached=False, time=O.time - t0, unbalanced=unb, contacts=counts[-1])


def grain_arrays(ids):
    pos = np.array([O.bodies[i].state.pos for i in ids])
    r = np.array([O.bodies[i].shape.radius for i in ids])
    return pos, r


def bed_surface(ids, L, ncol=6):
    """Mean height of the bed surface [m]: per column of an ncol x ncol lateral grid, the highest grain
    top; averaged over the columns (a porosity with the surface roughness averaged out)."""
    pos, r = grain_arrays(ids)
    ix = np.clip((pos[:, 0] / L * ncol).astype(int), 0, ncol - 1)
    iy = np.clip((pos[:, 1] / L * ncol).astype(int), 0, ncol - 1)
    top = np.full((ncol, ncol), np.nan)
    for a, b, t in zip(ix, iy, pos[:, 2] + r):
        if not (t <= top[a, b]):
            top[a, b] = t
    return float(np.nanmean(top))


def porosity(ids, L):
    _, r = grain_arrays(ids)
    h = bed_surface(ids, L)
    return 1.0 - float(np.sum(4.0 / 3.0 * math.pi * r ** 3)) / (L * L * h), h


# ---- coupled stages -----------------------------------------------------------------------------
def make_engine(p, d, ids, dt_dem):
    eng = fy.PsmEngine(O, domain=((0, 0, d["z_lo"]), (d["L"], d["L"], d["z_hi"])),
                       fluid=dict(rho=p["rho_f"], nu=p["nu_f"]), resolution=d["dx"],
                       bc=dict(x="walls", y="walls", z="periodic"), tau=p["tau"], collision=p["collision"],
                       solid_operator=p["solid_operator"], bodies=ids, gravity=(0, 0, -p["g"]),
                       sub_samples=p["sub_samples"])
    eng.attach(dt_dem=dt_dem)
    return eng


def mean_discharge(eng):
    """Superficial velocity [m/s]: the mean over all horizontal slices of the lattice (in a steady,
    incompressible flow every slice carries the same discharge)."""
    q = np.asarray(eng.fluid_profile()["discharge_velocity"])
    return float(np.mean(q))


def coupled_stage(p, eng, ids, name, i_o, G, prog, head_height=None, G_prev=0.0):
    """One stage: seepage G = rho_f g i_o [Pa/m] with the head loss G x head_height (the settled bed
    height) held constant, run until steady or stage_max_time. The gradient moves from the previous
    stage's G_prev to G along a half cosine over ramp_lbm LBM steps (a step change rings the weakly
    compressible lattice with pressure waves that take longer to die out than the ramp)."""
    def apply(frac):
        g = G_prev + (G - G_prev) * 0.5 * (1 - math.cos(math.pi * min(1.0, frac)))
        if g != 0:
            eng.set_seepage(g, 0.0, None, head_height=head_height)
        else:
            eng.set_seepage(0.0, 0.0, 0.0)
    step0 = eng.coupler.lbm_step
    apply(0.0 if p["ramp_lbm"] > 0 else 1.0)
    prog.start_stage("%s (i_o = %.3f)" % (name, i_o))
    win = SteadyWindow(["q", "v"], p["steady_window"], p["steady_tol"], [p["q_floor"], p["v_floor"]])
    t0, w0 = O.time, time.time()
    ma_max, samples = 0.0, 0
    py0 = dict(eng.timings)
    eng.coupler.reset_timings()
    while True:
        done = eng.coupler.lbm_step - step0
        if done < p["ramp_lbm"]:
            apply((done + 0.5 * p["chunk_lbm"]) / p["ramp_lbm"])
        eng.advance(p["chunk_lbm"])
        q = mean_discharge(eng)
        v = float(np.mean(np.linalg.norm(eng.gather()[1], axis=1)))  # mean grain speed
        ma_max = max(ma_max, eng.coupler.max_mach())
        win.add(q=q, v=v)
        samples += 1
        t = O.time - t0
        steady = t >= p["stage_min_time"] and done + p["chunk_lbm"] >= p["ramp_lbm"] and win.steady()
        prog.update(O.iter, O.time, done=t, total=p["stage_max_time"],
                    extra="q=%.3g m/s v=%.3g m/s Ma=%.3f" % (q, v, eng.coupler.max_mach()))
        if steady or t >= p["stage_max_time"]:
            break
    wall = time.time() - w0
    ct = eng.coupler.timings()
    t_py = sum(eng.timings[k] - py0[k] for k in ("gather", "scatter"))
    return dict(stage=name, i_o_target=i_o, gradient=G, time=O.time, stage_time=O.time - t0,
                lbm_steps=eng.coupler.lbm_step, q=q, v_mean=v, bed_top=eng.bed_top(), steady=bool(steady),
                mach_max=ma_max, wall=wall, wall_lbm=ct["lbm"], wall_mapping=ct["mapping"], wall_python=t_py,
                wall_dem_other=wall - ct["lbm"] - ct["mapping"] - ct["conversion"] - t_py)


# ---- checkpoints --------------------------------------------------------------------------------
def save_checkpoint(out, eng, meta):
    ck = os.path.join(out, "checkpoint")
    os.makedirs(ck, exist_ok=True)
    O.save(os.path.join(ck, "scene.tmp.bin.gz"))
    os.replace(os.path.join(ck, "scene.tmp.bin.gz"), os.path.join(ck, "scene.bin.gz"))
    with open(os.path.join(ck, "fluid.tmp.npy"), "wb") as f:
        np.save(f, np.asarray(eng.coupler.state()))
    os.replace(os.path.join(ck, "fluid.tmp.npy"), os.path.join(ck, "fluid.npy"))
    write_json(os.path.join(ck, "meta.json"), meta)  # last: marks the checkpoint complete


def write_json(path, obj):
    with open(path + ".tmp", "w") as f:
        json.dump(obj, f, indent=1, default=float)
    os.replace(path + ".tmp", path)


def write_stage_log(out, rows):
    keys = ["stage", "i_o_target", "gradient", "time", "stage_time", "lbm_steps", "q", "v_mean", "bed_top",
            "steady", "mach_max", "wall", "wall_lbm", "wall_mapping", "wall_python", "wall_dem_other"]
    path = os.path.join(out, "stages.csv")
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)


def snapshot(out, eng, d, k, name):
    path = os.path.join(out, "snapshots", "%02d_%s.h5" % (k, name))
    fy.write_snapshot(path, O, box=((0, 0, 0), (d["L"], d["L"], d["z_sieve"])), engine=eng)
    return path


# ---- analysis -----------------------------------------------------------------------------------
def fluidise_cli():
    exe = os.environ.get("FLUIDISE_CLI") or os.path.join(_here, "..", "build", "bin", "fluidise")
    if os.path.exists(exe):
        return exe
    found = shutil.which("fluidise")
    if not found:
        raise ColumnError("the analysis CLI 'fluidise' was not found (build it with scripts/setup.sh or set "
                          "FLUIDISE_CLI)")
    return found


def analyse(out, p, snaps):
    exe = fluidise_cli()
    base = [exe, "analyse"] + snaps + ["--reference", snaps[0], "--layers", str(p["layers"])]
    for extra, target in ((["--critical", "-o"], "series.json"), (["--format", "csv", "-o"], "layers.csv")):
        r = subprocess.run(base + extra + [os.path.join(out, target)], capture_output=True, text=True)
        if r.returncode != 0:
            raise ColumnError("fluidise analyse failed (exit %d): %s" % (r.returncode, r.stderr.strip()))
    with open(os.path.join(out, "series.json")) as f:
        return json.load(f)


# ---- main ---------------------------------------------------------------------------------------
def run(a):
    prog = Progress(every=5.0)
    if a["resume"]:
        out = a["resume"]
        meta_path = os.path.join(out, "checkpoint", "meta.json")
        if not os.path.exists(meta_path):
            raise ColumnError("--resume %s: no completed checkpoint (%s is missing)" % (out, meta_path))
        with open(meta_path) as f:
            meta = json.load(f)
        p = meta["params"]
        d = derived(p)
        d.update(z_hi=meta["z_hi"], z_sieve=meta["z_sieve"])
        O.load(os.path.join(out, "checkpoint", "scene.bin.gz"))
        ids = meta["ids"]
        engines(p, p["damping_wet"])
        eng = make_engine(p, d, ids, meta["dt_dem"])
        eng.coupler.set_state(np.load(os.path.join(out, "checkpoint", "fluid.npy")))
        print("[column] resumed %s after stage %d (%s) at t = %.4g s" % (out, meta["completed"],
              meta["rows"][-1]["stage"], O.time), file=sys.stderr)
    else:
        p = build_params(a)
        d = derived(p)
        out = a["out"] or os.path.join("results", "column-" + p["preset"])
        est = estimate(p, d)
        print("[column] preset %s: %d grains, d %.3g-%.3g mm, box %.4g mm wide, dx %.4g mm, lattice %s, "
              "dt_LBM %.3g s, n_sub ~%d; estimated memory %.2f GB, run time <= %.2f h"
              % (p["preset"], p["n_grains"], d["curve"].d_min * 1e3, d["curve"].d_max * 1e3, d["L"] * 1e3,
                 d["dx"] * 1e3, est["lattice"], d["dt_lbm"], est["n_sub"], est["memory_GB"], est["hours_max"]),
              file=sys.stderr, flush=True)
        if p["preset"] == "paper" and not a["yes"]:
            print("[column] the paper preset is a long run: add --yes to start it", file=sys.stderr)
            return 3
        os.makedirs(os.path.join(out, "snapshots"), exist_ok=True)
        ids = build_scene(p, d)
        dry = [dry_equilibrium(p, ids, "deposition (mu = 0)", prog)]
        set_friction(p, ids)
        dry.append(dry_equilibrium(p, ids, "friction mu = %.2g" % p["mu"], prog))
        pos, r = grain_arrays(ids)
        set_height(p, d, float(np.max(pos[:, 2] + r)))  # the settled bed, not the estimate
        O.bodies.append(utils.wall((0, 0, d["z_sieve"]), axis=2, sense=-1, material=O.materials[1]))
        O.engines[-1].damping = p["damping_wet"]
        dt_dem = O.dt
        eng = make_engine(p, d, ids, dt_dem)
        print("[column] lattice %s = %d cells, dx %.4g mm, dt_LBM %.4g s, n_sub %d DEM steps of %.3g s"
              % ("x".join(map(str, eng.coupler.grid_size)), d["cells"], d["dx"] * 1e3, eng.dt_lbm, eng.n_sub,
                 O.dt), file=sys.stderr, flush=True)
        row = coupled_stage(p, eng, ids, "hydrostatic", 0.0, 0.0, prog)
        n, h = porosity(ids, d["L"])
        gs = p["rho_s"] / p["rho_f"]
        meta = dict(params=p, paper=PAPER_VALUES, ids=ids, dt_dem=dt_dem, z_hi=d["z_hi"], z_sieve=d["z_sieve"],
                    grid=list(eng.coupler.grid_size), n_sub=eng.n_sub, porosity=n, bed_height=h, Gs=gs,
                    i_cr_terzaghi=(gs - 1) * (1 - n), dry=dry, completed=0, rows=[row],
                    snapshots=[snapshot(out, eng, d, 0, "hydrostatic")])
        print("[column] hydrostatic: porosity %.4f over the bed height %.4g mm -> Terzaghi i_cr = %.4f"
              % (n, h * 1e3, meta["i_cr_terzaghi"]), file=sys.stderr, flush=True)
        write_stage_log(out, meta["rows"])
        save_checkpoint(out, eng, meta)
    # stages
    stop_after = a.get("stop_after")
    if stop_after is not None and meta["completed"] >= stop_after:
        print("[column] stopping after stage %d (--stop-after)" % meta["completed"], file=sys.stderr)
        return 0
    for k in range(meta["completed"] + 1, len(p["stages"]) + 1):
        i_o = p["stages"][k - 1] * meta["i_cr_terzaghi"]
        row = coupled_stage(p, eng, ids, "stage%d" % k, i_o, p["rho_f"] * p["g"] * i_o, prog,
                            head_height=meta["rows"][0]["bed_top"], G_prev=meta["rows"][-1]["gradient"])
        meta["snapshots"].append(snapshot(out, eng, d, k, "stage%d" % k))
        meta["rows"].append(row)
        meta["completed"] = k
        write_stage_log(out, meta["rows"])
        save_checkpoint(out, eng, meta)
        if stop_after is not None and k >= stop_after:
            print("[column] stopping after stage %d (--stop-after)" % k, file=sys.stderr)
            return 0
    series = analyse(out, p, meta["snapshots"])
    from fluidise import column_report
    column_report.write(out, series, meta, PAPER_VALUES)
    print("[column] done: %s (summary.txt, figures/)" % out, file=sys.stderr)
    return 0


def main():
    try:
        code = run(parse_args(sys.argv[1:]))
    except (ColumnError, PsdError, OSError) as e:
        print("[column] error: %s" % e, file=sys.stderr)
        code = 2
    except RuntimeError as e:  # the coupler's guards: Mach, NaN, a grain escaping the lattice
        print("[column] stopped at t = %.6g s, DEM step %d: %s" % (O.time, O.iter, e), file=sys.stderr)
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)  # yade's own exit would turn every status into 0 or 1


main()
