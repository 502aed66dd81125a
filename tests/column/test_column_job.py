# SPDX-License-Identifier: MIT
"""The column job without YADE (fluidise.column_job): the command line, the parameters and presets, the
checks of a run's files (dry state, checkpoints), the stage ramp and sampling, the dry equilibrium test,
and how the job finds its package's source and CLI. Run with Debian's /usr/bin/python3 and
PYTHONPATH=build/python; exits non-zero listing every failed check."""
import json
import os
import sys
import tempfile

import numpy as np

from fluidise import column_job as job
from fluidise.column import ColumnError, check_params

failures = []


def check(ok, what):
    print("%s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def refused(fn, needle, what):
    """fn() raises ColumnError whose message holds ``needle``."""
    try:
        fn()
    except ColumnError as e:
        check(needle in str(e), "%s: %s" % (what, e))
        return
    check(False, "%s: not refused" % what)


# ---- the command line ---------------------------------------------------------------------------
a = job.parse_args([])
check(a["preset"] == "demo" and a["out"] is None and a["sets"] == [] and a["stages"] is None
      and a["checkpoint_every"] == job.CHECKPOINT_EVERY and not a["mpi"] and not a["yes"],
      "no options: the demo preset, default output and checkpoint interval")
a = job.parse_args(["--preset", "test", "--set", "young=1e6", "--fields", "--set", "fields=False", "--stages",
                    "0.5,0.9,1.1", "--stop-after", "2", "--checkpoint-every", "60", "--out", "x", "--yes", "--mpi"])
check(a["sets"] == ["young=1e6", "fields=True", "fields=False"], "--set and --fields in the order given (the last wins)")
check(a["stages"] == [0.5, 0.9, 1.1] and a["stop_after"] == 2 and a["checkpoint_every"] == 60.0 and a["out"] == "x"
      and a["yes"] and a["mpi"], "--stages, --stop-after, --checkpoint-every, --out, --yes, --mpi")
check(job.parse_args(["--out", "-x", "--set", "-y=1"])["out"] == "-x", "an option's value is the next word, '-' or not")
refused(lambda: job.parse_args(["--bogus"]), "--bogus", "an unknown option")
refused(lambda: job.parse_args(["--set"]), "--set", "an option without its value")
refused(lambda: job.parse_args(["--checkpoint-every", "-1"]), ">= 0", "a negative checkpoint interval")
refused(lambda: job.parse_args(["--stages", "0.5,x"]), "--stages", "a stage list that is no numbers")
refused(lambda: job.parse_args(["--preset", "huge"]), "huge", "an unknown preset")
refused(lambda: job.parse_args(["--pre", "test"]), "--pre", "an abbreviated option")
try:
    with open(os.devnull, "w") as null:
        out, sys.stdout = sys.stdout, null
        try:
            job.parse_args(["--help"])
        finally:
            sys.stdout = out
    check(False, "--help exits")
except SystemExit as e:
    check(e.code == 0, "--help exits with status 0")
helptext = job.parser().format_help()
check(all(o in helptext for o in ("--preset", "--psd", "--packing", "--set", "--resume", "--dry-from", "--mpi",
                                  "--checkpoint-every", "--stop-after", "--fields", "--yes", "--stages")),
      "--help names every option")

# ---- parameters and presets ---------------------------------------------------------------------
for name, preset in job.PRESETS.items():
    check(set(preset) <= set(job.P), "preset %s sets only parameters of the block" % name)
    p = dict(job.P, **preset)
    try:
        check_params(p, job.P)
        check(True, "preset %s passes the parameter checks" % name)
    except ColumnError as e:
        check(False, "preset %s passes the parameter checks: %s" % (name, e))
check(set(job.DRY_KEYS) <= set(job.P) | {"packing"} and set(job.FRICTION_KEYS) <= set(job.DRY_KEYS),
      "the dry-state keys are parameters, the friction keys among them")
p = job.build_params(job.parse_args(["--preset", "test", "--set", "young=1e6", "--set", "collision=trt",
                                     "--stages", "0.5,1.0"]))
check(p["preset"] == "test" and p["n_grains"] == job.PRESETS["test"]["n_grains"] and p["young"] == 1e6
      and p["collision"] == "trt" and p["stages"] == [0.5, 1.0], "build_params: preset, --set (number, word), --stages")
refused(lambda: job.build_params(job.parse_args(["--set", "nonsense=1"])), "unknown parameter 'nonsense'",
        "--set of an unknown parameter")
refused(lambda: job.build_params(job.parse_args(["--set", "young"])), "young", "--set without '='")
refused(lambda: job.build_params(job.parse_args(["--set", "young=-5"])), "parameter young = -5 must be > 0",
        "--set of a value out of range")
refused(lambda: job.build_params(job.parse_args(["--mpi", "--set", "shear_law=total"])), "shear_law",
        "the total shear spring with --mpi")
refused(lambda: job.build_params(job.parse_args(["--set", "lateral=open"])), "parameter lateral = 'open' must be one of "
        "walls, periodic", "an unknown lateral boundary")
refused(lambda: job.build_params(job.parse_args(["--mpi", "--set", "lateral=periodic"])), "lateral",
        "periodic sides with --mpi")
check(job.build_params(job.parse_args(["--set", "lateral=periodic"]))["lateral"] == "periodic",
      "--set lateral=periodic")
check("lateral" in job.DRY_KEYS and job.DRY_KEYS_ADDED["lateral"] == "walls",
      "the lateral boundary shapes the dry state; older dry states had walls")
tmp = tempfile.mkdtemp()
psd = os.path.join(tmp, "sieve.csv")
with open(psd, "w") as f:
    f.write("0.2 0\n0.3 40\n0.5 100\n")
p = job.build_params(job.parse_args(["--psd", psd]))
check(np.allclose(p["psd_mm"], [(0.2, 0), (0.3, 40), (0.5, 100)], rtol=1e-12), "--psd: the sieve curve in mm")

# ---- --packing: the grains of a snapshot ---------------------------------------------------------


def packing(path, box_min, box_max, pos, radius):
    """A schema-v1 snapshot of spheres without contacts."""
    from fluidise import _fluidise
    n, e3 = len(radius), np.zeros((0, 3))
    _fluidise.write_snapshot(path, dict(
        time=0.0, step=0, gravity=(0.0, 0.0, -9.81), box_min=box_min, box_max=box_max, periodic=(0, 0, 0),
        id=np.arange(n, dtype=np.int64), position=np.asarray(pos, float), radius=np.asarray(radius, float),
        velocity=np.zeros((n, 3)), angular_velocity=np.zeros((n, 3)), mass=np.ones(n), id1=np.zeros(0, dtype=np.int64),
        id2=np.zeros(0, dtype=np.int64), point=e3, normal=e3, force_normal=e3, force_tangential=e3,
        friction=np.zeros(0)), "synthetic", None, False)


# Two grains, d 0.2 and 0.4 mm, in a 2 mm square box: the mass-based curve from 0.2 mm (0 %) to 0.4 mm
# (100 %), the small grain's 1/9 of the mass in between (exact to 1e-12), the box 5 d_max wide, the
# positions relative to the box's lower corner.
pk = os.path.join(tmp, "packing.h5")
packing(pk, (1e-3, 2e-3, 0.0), (3e-3, 4e-3, 2e-3), [[1.5e-3, 2.5e-3, 0.5e-3], [2.5e-3, 3.5e-3, 1e-3]], [1e-4, 2e-4])
p = dict(job.P)
job.packing_params(p, pk)
curve = p["psd_mm"]
check(abs(curve[0][0] - 0.2) < 1e-12 and curve[0][1] == 0 and abs(curve[-1][0] - 0.4) < 1e-12 and curve[-1][1] == 100
      and all(abs(q - 100 / 9) < 1e-12 for _, q in curve[1:-1]), "--packing: the mass-based sieve curve")
check(p["n_grains"] == 2 and abs(p["lateral_dmax"] - 5.0) < 1e-12
      and np.allclose(p["packing"]["position"], [[0.5e-3, 0.5e-3, 0.5e-3], [1.5e-3, 1.5e-3, 1e-3]], rtol=0, atol=1e-18),
      "--packing: the grains, the box in d_max, positions from the box's corner")
packing(pk, (0, 0, 0), (2e-3, 2e-3, 2e-3), [[1e-3, 1e-3, 1e-3]], [1e-4])
p = dict(job.P)
job.packing_params(p, pk)
check(len(p["psd_mm"]) == 2 and abs(p["psd_mm"][0][0] - 0.2) < 1e-12 and p["psd_mm"][0][1] == 0
      and p["psd_mm"][-1][1] == 100, "--packing of equal grains: a two-point curve at their size")
packing(pk, (0, 0, 0), (2e-3, 3e-3, 2e-3), [[1e-3, 1e-3, 1e-3]], [1e-4])
refused(lambda: job.packing_params(dict(job.P), pk), "square", "--packing of a box that is not square")
refused(lambda: job.packing_params(dict(job.P), os.path.join(tmp, "missing.h5")), "missing.h5", "--packing of no file")

# ---- the stage ramp, sampling, the dry stages' gravity, the drag mapping ------------------------
# A half cosine from g0 to g1: g0 at 0, the mean at 1/2, g1 at 1 and after it (exact to 1e-12).
check(job.ramped(2.0, 6.0, 0.0) == 2.0 and abs(job.ramped(2.0, 6.0, 0.5) - 4.0) < 1e-12
      and job.ramped(2.0, 6.0, 1.0) == 6.0 and job.ramped(2.0, 6.0, 3.0) == 6.0, "ramp: a half cosine, held at its end")
check(all(job.ramped(0, 1, x) <= job.ramped(0, 1, x + 0.01) for x in np.linspace(0, 1, 50)), "ramp: monotonic")
# 1.44e-3 s per sample at dt_LBM = 7.2e-5 s: 20 LBM steps; the 0.0144 s ramp: 200.
check(job.sampling(dict(sample_time=1.44e-3, ramp_time=0.0144), 7.2e-5) == (20, 200), "sampling at dt_LBM 7.2e-5 s")
check(job.sampling(dict(sample_time=1e-6, ramp_time=0.0), 1e-4) == (1, 0), "sampling: at least one LBM step")
check(job.sampling(dict(chunk_lbm=7, ramp_lbm=9), 1.0) == (7, 9), "sampling of a checkpoint in LBM steps")
g = job.dry_gravity(dict(g=9.81, rho_f=1000.0, rho_s=2650.0, deposition_buoyancy=True))
check(abs(g - 9.81 * 1.65 / 2.65) < 1e-12 and job.dry_gravity(dict(g=9.81, deposition_buoyancy=False)) == 9.81,
      "dry gravity: g (1 - rho_f / rho_s) in water, g in air")
check(job.drag_mapping(dict(job.P)) == dict(weighting=job.P["weighting"], radius_shift=job.P["radius_shift"],
                                             radius_shift_over_d=job.P["radius_shift_over_d"])
      and job.drag_mapping(dict(tau=0.56)) == dict(weighting="tau", radius_shift=0.0, radius_shift_over_d=0.0),
      "drag mapping: the run's, or a checkpoint's without a weighting: Noble-Torczynski, the grains' radius")

# ---- the discharges of a stage (a fluid profile without a lattice) ------------------------------


class Profile:
    """An engine's fluid profile: discharge 2 mm/s below the bed top at 1 cm, 5 mm/s above it."""

    def fluid_profile(self):
        z = np.linspace(0.0005, 0.0195, 20)
        q = np.where(z < 0.01, 2e-3, 5e-3)
        return dict(z=z, discharge_velocity=q, throughput=np.full_like(z, 3e-3))

    def bed_top(self):
        return 0.01


q, q_lattice, q_through = job.discharges(Profile())
check(abs(q - 2e-3) < 1e-15 and abs(q_lattice - 3.5e-3) < 1e-15 and abs(q_through - 3e-3) < 1e-15,
      "discharges: the bed's 2 mm/s, the lattice's mean 3.5 mm/s, the throughput 3 mm/s")

# ---- the dry equilibrium test -------------------------------------------------------------------
check(job.dry_settled(0.005, [100, 100, 101, 100], 0.01, 4), "settled: balanced, contacts within 1 % over 4 checks")
check(not job.dry_settled(0.02, [100] * 4, 0.01, 4), "not settled: unbalanced force above the tolerance")
check(not job.dry_settled(0.005, [100] * 3, 0.01, 4), "not settled: fewer checks than the window")
check(not job.dry_settled(0.005, [50, 100, 102, 100], 0.01, 3), "not settled: contacts 2 % apart in the window")
check(job.dry_settled(0.005, [50, 100, 101, 100], 0.01, 3), "settled: an old count outside the window ignored")

# ---- a run's files: the dry state, the checkpoints ----------------------------------------------


def write(path, obj):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(obj, f)


params = dict(job.P, preset="test")
run = os.path.join(tmp, "run")
refused(lambda: job.read_dry_state(params, run), "no dry state", "--dry-from a run without a dry state")
dry_params = {k: params.get(k) for k in job.DRY_KEYS}
write(os.path.join(run, "checkpoint", "dry.json"), dict(params=dry_params, ids=[1, 2], dry=[], wall_dry=1.0,
                                                         cpu_dry=1.0, run_params=params))
refused(lambda: job.read_dry_state(params, run), "neither dry.bin.gz nor dry.npz", "--dry-from without the state")
open(os.path.join(run, "checkpoint", "dry.npz"), "w").close()
d = job.read_dry_state(params, run)
check(d["friction_changed"] == [] and d["scene"].endswith("dry.npz"), "--dry-from the same dry parameters: its npz")
d = job.read_dry_state(dict(params, mu_wall=0.0), run)
check(d["friction_changed"] == ["mu_wall"], "--dry-from with another wall friction: re-friction of mu_wall")
refused(lambda: job.read_dry_state(dict(params, young=1e9), run), "young", "--dry-from with another stiffness")
old = dict(dry_params)
del old["deposition_buoyancy"]  # a dry state that predates the key: deposited in air
write(os.path.join(run, "checkpoint", "dry.json"), dict(params=old, ids=[1, 2], dry=[], wall_dry=1.0, cpu_dry=1.0,
                                                         run_params=params))
check(job.read_dry_state(params, run)["friction_changed"] == [], "a dry state without deposition_buoyancy: in air")
check(job.resumable_from_dry(run) and job.run_params_of(run) == json.loads(json.dumps(params)),
      "killed after the dry state: resumable from it, with its run's parameters")
refused(lambda: job.run_params_of(os.path.join(tmp, "none")), "holds no run parameters", "no dry.json")
check(job.compact_state_of(run) is None, "no compact state: resume from the full checkpoint")
ck = os.path.join(run, "checkpoint")
write(os.path.join(ck, "stage.json"), dict(completed=2, in_stage=None, stage_state="stage_0003.npz"))
check(not job.resumable_from_dry(run), "a completed stage: not resumed from the dry state")
refused(lambda: job.compact_state_of(run), "missing", "stage.json naming a missing npz")
open(os.path.join(ck, "stage_0003.npz"), "w").close()
check(job.compact_state_of(run) == os.path.join(ck, "stage_0003.npz"), "only a compact state: resume from it")
write(os.path.join(ck, "meta.json"), dict(completed=2, in_stage=None, checkpoint_files=dict(scene="s.bin.gz",
                                                                                          fluid="f.npy")))
check(job.compact_state_of(run) is not None, "a full checkpoint whose files are gone: the compact state")
for n in ("s.bin.gz", "f.npy"):
    open(os.path.join(ck, n), "w").close()
check(job.compact_state_of(run) is None, "a full checkpoint as far as the compact state: the full one")
write(os.path.join(ck, "stage.json"), dict(completed=2, in_stage=dict(done=40), stage_state="stage_0003.npz"))
check(job.compact_state_of(run) is not None, "a compact state further into the stage than the full checkpoint")
dep = os.path.join(tmp, "deposit")
dck = os.path.join(dep, "checkpoint")
check(job.deposition_in_progress(dep) is None, "no checkpoint at all: no dry stage in progress")
write(os.path.join(dck, "deposit.json"), dict(scene="deposit_0002.bin.gz", run_params=params, ids=[1, 2], dry=[]))
refused(lambda: job.deposition_in_progress(dep), "in_dry", "deposit.json without the stage in progress")
write(os.path.join(dck, "deposit.json"), dict(scene="deposit_0002.bin.gz", run_params=params, ids=[1, 2], dry=[],
                                              in_dry=dict(index=0, t0=0.0, counts=[], checks=[]), wall=1.0, cpu=1.0))
refused(lambda: job.deposition_in_progress(dep), "missing", "deposit.json naming a missing YADE save")
open(os.path.join(dck, "deposit_0002.bin.gz"), "w").close()
d = job.deposition_in_progress(dep)
check(d["scene"] == os.path.join(dck, "deposit_0002.bin.gz") and d["run_params"] == json.loads(json.dumps(params)),
      "a dry stage in progress: its YADE save and its run's parameters")
write(os.path.join(dck, "deposit.json"), dict(scene="deposit_0003.bin.gz", state="deposit_0003.npz", run_params=params,
                                              ids=[1, 2], dry=[], in_dry=dict(index=0, t0=0.0, counts=[], checks=[]),
                                              wall=1.0, cpu=1.0))
refused(lambda: job.deposition_in_progress(dep), "deposit_0003.npz, which are missing",
        "deposit.json naming a missing YADE save and a missing compact copy")
open(os.path.join(dck, "deposit_0003.npz"), "w").close()
d = job.deposition_in_progress(dep)
check(d["scene"] is None and d["state"] == os.path.join(dck, "deposit_0003.npz"),
      "a carried dry stage in progress (its compact copy only): resumed from the compact copy")
open(os.path.join(dck, "deposit_0003.bin.gz"), "w").close()
check(job.deposition_in_progress(dep)["scene"] == os.path.join(dck, "deposit_0003.bin.gz"),
      "both copies there: YADE's save first")
with open(os.path.join(dck, "deposit.json"), "w") as f:
    f.write("{\"scene\": ")
refused(lambda: job.deposition_in_progress(dep), "deposit.json", "a truncated deposit.json")
write(os.path.join(dck, "dry.json"), dict(run_params=params))
check(job.deposition_in_progress(dep) is None, "the dry state saved: no dry stage in progress")
check(job.progress_of(dict(completed=3, in_stage=None)) == (3, -1)
      and job.progress_of(dict(completed=3, in_stage=dict(done=7))) == (3, 7), "progress of a checkpoint")

# ---- the package's build, source and CLI --------------------------------------------------------
# A build directory: BUILD/python/fluidise beside BUILD/CMakeCache.txt naming the source tree.
tree = os.path.join(tmp, "tree")
build = os.path.join(tmp, "elsewhere", "build")
pkg = os.path.join(build, "python", "fluidise")
src = os.path.join(tree, "yade_engine", "python", "fluidise")
for d_ in (pkg, src, os.path.join(build, "bin")):
    os.makedirs(d_)
for d_ in (pkg, src):
    with open(os.path.join(d_, "steady.py"), "w") as f:
        f.write("x = 1\n")
with open(os.path.join(build, "CMakeCache.txt"), "w") as f:
    f.write("# a cache\nCMAKE_HOME_DIRECTORY:INTERNAL=%s\n" % tree)
check(job.build_tree_of(pkg) == (os.path.abspath(build), tree), "build_tree_of: the build and its source tree")
check(job.build_tree_of(src) is None, "build_tree_of: the source itself is no build's copy")
job.check_package_copy(pkg)
check(True, "an up-to-date copy in a build outside the tree passes")
with open(os.path.join(src, "steady.py"), "a") as f:
    f.write("y = 2\n")
refused(lambda: job.check_package_copy(pkg), "(steady.py)", "a stale copy in a build outside the tree")
exe = os.path.join(build, "bin", "fluidise")
with open(exe, "w") as f:
    f.write("#!/bin/sh\n")
os.chmod(exe, 0o755)
env_cli = os.environ.pop("FLUIDISE_CLI", None)
check(job.fluidise_cli(pkg) == exe, "the CLI of the package's build (BUILD/bin)")
prefix = os.path.join(tmp, "prefix")
inst = os.path.join(prefix, "lib", "python3.11", "dist-packages", "fluidise")
os.makedirs(inst)
os.makedirs(os.path.join(prefix, "bin"))
os.symlink(exe, os.path.join(prefix, "bin", "fluidise"))
check(job.fluidise_cli(inst) == os.path.join(prefix, "bin", "fluidise"), "the CLI of the package's install (PREFIX/bin)")
os.environ["FLUIDISE_CLI"] = exe
check(job.fluidise_cli(inst) == exe, "$FLUIDISE_CLI first")
os.environ["FLUIDISE_CLI"] = os.path.join(tmp, "no-such-cli")
refused(lambda: job.fluidise_cli(inst), "no-such-cli", "a $FLUIDISE_CLI that does not exist")
if env_cli is None:
    del os.environ["FLUIDISE_CLI"]
else:
    os.environ["FLUIDISE_CLI"] = env_cli

if failures:
    sys.exit("%d failed: %s" % (len(failures), "; ".join(failures)))
print("all column job checks passed")
