# SPDX-License-Identifier: MIT
"""Resume after a kill: run the test column, SIGKILL it once its dry state is saved (before its first
checkpoint), resume it with --resume, SIGKILL it again once stage 1
is checkpointed, resume it with a checkpoint at every sample (--checkpoint-every 0), SIGKILL it a third
time in the middle of stage 2 (a stage in progress checkpointed after >= 100 LBM steps), resume it to the
end of that stage, and (mode ``compare``) check that stage against an unbroken run (to round-off: see the
tolerances in compare()).

Mode ``compact``: the unbroken run's compact dry state alone (checkpoint/dry.json and dry.npz, no YADE
save: fluidise.yade.save_state) as --dry-from, up to the hydrostatic stage; ``compare`` then checks that
stage's snapshot against the unbroken run's with the same tolerances.

Mode ``hydrostatic``: from the unbroken run's compact dry state (as ``compact``) with a checkpoint at every
sample, SIGKILLed in its hydrostatic stage (checkpointed in progress after >= 100 LBM steps), resumed to
that stage's end; ``compare`` then checks its snapshot against the unbroken run's.

Mode ``deposition``: a dry stage in progress killed (in the friction stage, and in a second run in the
deposition) and resumed, against the unbroken run (see deposition()).

usage: /usr/bin/python3 tests/column/column_resume.py run YADE SCRIPT DIR
       /usr/bin/python3 tests/column/column_resume.py compact YADE SCRIPT UNBROKEN_DIR DIR [--set KEY=VALUE ...]
       /usr/bin/python3 tests/column/column_resume.py hydrostatic YADE SCRIPT UNBROKEN_DIR DIR
       /usr/bin/python3 tests/column/column_resume.py compare UNBROKEN_DIR DIR
       /usr/bin/python3 tests/column/column_resume.py deposition YADE SCRIPT UNBROKEN_DIR DIR [--compact]
                                                      [--set KEY=VALUE ...]
(the --set arguments are the unbroken run's: its dry state must be the one they give)
"""
import json
import os
import signal
import subprocess
import sys
import time


def completed(d):
    try:
        with open(os.path.join(d, "checkpoint", "meta.json")) as f:
            return json.load(f)["completed"]
    except (OSError, ValueError, KeyError):
        return -1


def in_stage(d):
    """The stage in progress of the checkpoint and its LBM steps done, or (None, 0)."""
    try:
        with open(os.path.join(d, "checkpoint", "meta.json")) as f:
            p = json.load(f).get("in_stage")
        return (p["stage"], p["done"]) if p else (None, 0)
    except (OSError, ValueError, KeyError):
        return None, 0


def dry_saved(d):
    return os.path.exists(os.path.join(d, "checkpoint", "dry.json"))


def run_until(cmd, log, ready, what):
    """Starts cmd, SIGKILLs its process group once ready() holds."""
    proc = subprocess.Popen(cmd, stdout=log, stderr=log, start_new_session=True)
    while not ready():
        if proc.poll() is not None:
            raise SystemExit("the column run ended (exit %d) before %s; see its log" % (proc.returncode, what))
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)  # a hard kill: nothing gets to clean up
    proc.wait()


def in_dry(d):
    """The dry stage in progress of checkpoint/deposit.json: (its index, checks saved), or (None, 0)."""
    try:
        with open(os.path.join(d, "checkpoint", "deposit.json")) as f:
            p = json.load(f)["in_dry"]
        return p["index"], len(p["checks"])
    except (OSError, ValueError, KeyError):
        return None, 0


def killed_in_dry(yade, script, d, index, checks, sets=(), compact=False):
    """The test column (with the parameters ``sets``, --set KEY=VALUE ...) with a checkpoint at every dry
    check (--checkpoint-every 0), SIGKILLed once its dry stage ``index`` (0 deposition, 1 friction) is
    checkpointed after >= ``checks`` checks, resumed to its hydrostatic stage; with ``compact`` carried
    first (fluidise.carry out, then in to a new directory that takes the run's place), which resumes from the
    compact copy alone. Returns the checks saved at the kill."""
    import glob
    import shutil
    for x in (d, d + ".carry", d + ".in"):
        shutil.rmtree(x, ignore_errors=True)
    base = [yade, "-n", "-x", script]
    with open(d + ".log", "w") as log:
        run_until(base + ["--preset", "test"] + list(sets) + ["--checkpoint-every", "0", "--stop-after", "0", "--out", d], log,
                  lambda: in_dry(d)[0] == index and in_dry(d)[1] >= checks or dry_saved(d),
                  "dry stage %d was checkpointed after %d checks" % (index + 1, checks))
        at, saved = in_dry(d)
        if dry_saved(d) or at != index:
            raise SystemExit("the kill came too late: dry stage %d was over (the checkpoint: stage %s)" % (index + 1, at))
        print("killed in dry stage %d after %d checks; resuming to the hydrostatic stage%s"
              % (index + 1, saved, " from the compact copy" if compact else ""))
        if compact:  # carried (fluidise.carry out / in) to a new run directory: the compact copy alone
            if not glob.glob(os.path.join(d, "checkpoint", "deposit_*.bin.gz")):
                raise SystemExit("%s: the dry stage's checkpoint has no YADE save" % d)
            carried = d + ".carry"
            for args in (["out", d, carried], ["in", carried, d + ".in"]):
                r = subprocess.run([sys.executable, "-m", "fluidise.carry"] + args, stdout=log, stderr=log)
                if r.returncode != 0:
                    raise SystemExit("fluidise.carry %s failed with exit %d; see %s.log" % (" ".join(args), r.returncode, d))
            if glob.glob(os.path.join(d + ".in", "checkpoint", "*.bin.gz")):
                raise SystemExit("%s: the carried dry stage holds a YADE save" % carried)
            shutil.rmtree(d)
            shutil.rmtree(carried)
            os.rename(d + ".in", d)
        r = subprocess.run(base + ["--resume", d, "--stop-after", "0"], stdout=log, stderr=log)
    if r.returncode != 0:
        raise SystemExit("--resume in dry stage %d failed with exit %d; see %s.log" % (index + 1, r.returncode, d))
    if os.path.exists(os.path.join(d, "checkpoint", "deposit.json")):
        raise SystemExit("%s: the dry stages' checkpoint is still there after the dry state was saved" % d)
    with open(os.path.join(d, "resumed_stage"), "w") as f:
        f.write("0")
    return saved


def deposition(yade, script, unbroken, d, *rest):
    """A dry stage in progress, killed and resumed. In the friction stage (the bed settled): the hydrostatic
    stage then matches the unbroken run's to round-off (compare()). In the deposition (grains still
    falling and colliding, where round-off grows fast): the checks before the kill are the unbroken run's
    bit for bit, and the first check after the resume has the unbroken run's DEM step, contacts and
    unbalanced force to 1e-6 (measured 2.2e-9 three checks in; the rest of the deposition then diverges
    from it as any chaotic path does, to 5 % in the unbalanced force by its end). A resume that lost the
    velocities, the contacts or the DEM step would miss that by orders of magnitude. Carried and resumed
    from the compact copy (--compact, on the periodic column): measured 1.6e-17 m after the friction-stage
    kill and 1e-11 at the first check after the deposition kill; a restore that made its contacts afresh
    without their saved normals (the shear force's turn of the step before skipped) is 2.5e-4 off there.
    ``rest``: --compact (resume from the compact copies alone) and the test column's --set KEY=VALUE
    arguments (the unbroken run's)."""
    compact = "--compact" in rest
    sets = [x for x in rest if x != "--compact"]
    os.makedirs(d, exist_ok=True)
    killed_in_dry(yade, script, os.path.join(d, "in-friction"), 1, 1, sets, compact)
    compare(unbroken, os.path.join(d, "in-friction"))
    saved = killed_in_dry(yade, script, os.path.join(d, "in-deposition"), 0, 3, sets, compact)
    with open(os.path.join(unbroken, "checkpoint", "meta.json")) as f:
        a = json.load(f)["dry"][0]["checks"]
    with open(os.path.join(d, "in-deposition", "checkpoint", "meta.json")) as f:
        dry = json.load(f)["dry"]
    b = dry[0]["checks"]
    bad = []
    if [s["reached"] for s in dry] != [True, True]:
        bad.append("the dry stages did not both reach equilibrium: %s" % [(s["stage"], s["reached"]) for s in dry])
    steps = [c[0] for s in dry for c in s["checks"]]
    if any(y - x != steps[1] - steps[0] for x, y in zip(steps, steps[1:])):
        bad.append("the DEM step counts of the checks are not evenly spaced across the kill: %s" % steps)
    if b[:saved] != a[:saved]:
        bad.append("the %d checks before the kill differ from the unbroken run's" % saved)
    if len(b) <= saved or len(a) <= saved:
        bad.append("no check after the resume to compare")
    else:
        x, y = a[saved], b[saved]
        rel = abs(x[1] - y[1]) / x[1]
        print("first check after the resume: step %d / %d, contacts %d / %d, unbalanced force %.10g / %.10g "
              "(%.2g relative)" % (x[0], y[0], x[2], y[2], x[1], y[1], rel))
        if x[0] != y[0] or x[2] != y[2] or not rel <= 1e-6:
            bad.append("the first check after the resume differs from the unbroken run's: %s vs %s" % (y, x))
    if bad:
        raise SystemExit("deposition resumed after %d checks: %s" % (saved, "; ".join(bad)))
    print("the deposition resumed after %d checks follows the unbroken run" % saved)


def run(yade, script, d):
    base = [yade, "-n", "-x", script]
    with open(os.path.join(d + ".log"), "w") as log:
        run_until(base + ["--preset", "test", "--out", d], log, lambda: dry_saved(d), "its dry state was saved")
        if completed(d) >= 0:
            raise SystemExit("the first kill came too late: a stage was already checkpointed")
        print("killed after the dry state was saved, before the first checkpoint; resuming")
        run_until(base + ["--resume", d], log, lambda: completed(d) >= 1, "stage 1 was checkpointed")
        k = completed(d)
        print("killed after stage %d was checkpointed; resuming with a checkpoint at every sample" % k)
        run_until(base + ["--resume", d, "--checkpoint-every", "0"], log, lambda: in_stage(d)[1] >= 100,
                  "stage %d in progress was checkpointed after 100 LBM steps" % (k + 1))
    stage, done = in_stage(d)
    if stage != k + 1 or completed(d) != k:
        raise SystemExit("the third kill: the checkpoint is at stage %s in progress after stage %d, expected %d after %d"
                         % (stage, completed(d), k + 1, k))
    print("killed in stage %d after %d LBM steps; resuming it to its end" % (stage, done))
    r = subprocess.run(base + ["--resume", d, "--stop-after", str(k + 1)])
    if r.returncode != 0:
        raise SystemExit("--resume failed with exit %d" % r.returncode)
    with open(os.path.join(d, "resumed_stage"), "w") as f:
        f.write(str(k + 1))


def compact_dry_copy(unbroken, d):
    """A new ``d`` holding d/dry: the unbroken run's compact dry state alone (dry.json and dry.npz)."""
    import shutil
    shutil.rmtree(d, ignore_errors=True)
    ck = os.path.join(d, "dry", "checkpoint")
    os.makedirs(ck)
    for f in ("dry.json", "dry.npz"):
        shutil.copy(os.path.join(unbroken, "checkpoint", f), ck)
    return os.path.join(d, "dry")


def compact(yade, script, unbroken, d, *sets):
    compact_dry_copy(unbroken, d)
    run_dir = os.path.join(d, "run")
    r = subprocess.run([yade, "-n", "-x", script, "--preset", "test"] + list(sets)
                       + ["--dry-from", os.path.join(d, "dry"), "--stop-after", "0", "--out", run_dir])
    if r.returncode != 0:
        raise SystemExit("--dry-from the compact dry state failed with exit %d" % r.returncode)
    with open(os.path.join(run_dir, "resumed_stage"), "w") as f:
        f.write("0")


def hydrostatic(yade, script, unbroken, d):
    dry = compact_dry_copy(unbroken, d)
    run_dir = os.path.join(d, "run")
    base = [yade, "-n", "-x", script]
    with open(d + ".log", "w") as log:
        run_until(base + ["--preset", "test", "--dry-from", dry, "--checkpoint-every", "0",
                          "--stop-after", "0", "--out", run_dir], log,
                  lambda: in_stage(run_dir)[0] == 0 and in_stage(run_dir)[1] >= 100 or completed(run_dir) >= 0,
                  "its hydrostatic stage was checkpointed in progress after 100 LBM steps")
        stage, done = in_stage(run_dir)
        if stage != 0 or completed(run_dir) != -1:
            raise SystemExit("the kill came too late: the checkpoint is after stage %d (in progress: %s)"
                             % (completed(run_dir), stage))
        print("killed in the hydrostatic stage after %d LBM steps; resuming it to its end" % done)
        r = subprocess.run(base + ["--resume", run_dir, "--stop-after", "0"], stdout=log, stderr=log)
    if r.returncode != 0:
        raise SystemExit("--resume in the hydrostatic stage failed with exit %d; see %s.log" % (r.returncode, d))
    with open(os.path.join(run_dir, "resumed_stage"), "w") as f:
        f.write("0")


def compare(unbroken, d):
    from fluidise.snapshot import read_snapshot
    import numpy as np
    with open(os.path.join(d, "resumed_stage")) as f:
        k = int(f.read())
    name = "%02d_stage%d.h5" % (k, k) if k > 0 else "00_hydrostatic.h5"
    a = read_snapshot(os.path.join(unbroken, "snapshots", name))
    b = read_snapshot(os.path.join(d, "snapshots", name))
    # Reference: the unbroken run. Not bitwise: the fluid state is restored bit for bit and YADE's binary
    # save keeps every double (the compact state every double the forces depend on), but O.load (or the
    # compact state's restore) rebuilds the interaction container in another order, so each
    # grain's contact forces are summed in another order (round-off, 1e-16 relative) and one stage of
    # ~600 LBM / 6600 DEM steps amplifies that. Tolerances: 1e-12 m in position (3e-9 of the smallest
    # grain; measured 1.5e-16 m), 1e-9 m/s (measured 3.5e-15), 1e-6 rad/s in angular velocity (grains
    # spin at ~1 rad/s; measured 1.4e-10), contact forces to 1e-9 of the largest normal force, matched
    # by id pair and contact point, the same set of contacts, and 1e-9 Pa in the pressure profile (measured 3e-13 Pa).
    bad = []
    if not np.array_equal(a["id"], b["id"]):
        bad.append("particle ids differ")
    for key, tol in (("position", 1e-12), ("velocity", 1e-9), ("angular_velocity", 1e-6)):
        diff = float(np.max(np.abs(a[key] - b[key])))
        print("max |diff| of %s: %.3g (tolerance %.0e)" % (key, diff, tol))
        if not diff <= tol:
            bad.append("%s differs by %g > %g" % (key, diff, tol))

    def contacts(s):
        # a grain touching two walls has two (id, -1) pairs: the contact point breaks the tie
        order = np.lexsort((s["point"][:, 2], s["point"][:, 1], s["point"][:, 0], s["id2"], s["id1"]))
        return (list(zip(s["id1"][order].tolist(), s["id2"][order].tolist())),
                s["force_normal"][order], s["force_tangential"][order])
    pa, fna, fta = contacts(a)
    pb, fnb, ftb = contacts(b)
    if pa != pb:
        bad.append("the sets of contacts differ (%d vs %d)" % (len(pa), len(pb)))
    else:
        scale = float(np.max(np.linalg.norm(fna, axis=1))) if len(pa) else 1.0
        diff = max(float(np.max(np.abs(fna - fnb))), float(np.max(np.abs(fta - ftb)))) if len(pa) else 0.0
        print("max |diff| of contact forces: %.3g of the largest normal force" % (diff / scale))
        if not diff <= 1e-9 * scale:
            bad.append("contact forces differ by %g N (> 1e-9 x %g N)" % (diff, scale))
    dp = float(np.max(np.abs(a["fluid"]["pressure"] - b["fluid"]["pressure"])))
    print("max |diff| of the pressure profile: %.3g Pa" % dp)
    if not dp <= 1e-9:
        bad.append("fluid pressure differs by %g Pa" % dp)
    if a["time"] != b["time"] or a["step"] != b["step"]:
        bad.append("time/step differ: %r/%r vs %r/%r" % (a["time"], a["step"], b["time"], b["step"]))
    # samples.csv: the rows of the stages up to k, each once (a resume cuts the rows a killed run wrote past
    # its checkpoint), the unbroken run's to the velocities' tolerance (measured 2.2e-16 m/s in v_mean)
    import csv
    with open(os.path.join(unbroken, "samples.csv")) as f:
        sa = list(csv.DictReader(f))
    with open(os.path.join(d, "samples.csv")) as f:
        sb = list(csv.DictReader(f))
    names = ["hydrostatic"] + ["stage%d" % j for j in range(1, k + 1)]
    sa = [r for r in sa if r["stage"] in names]
    if [(r["stage"], r["lbm_step"]) for r in sa] != [(r["stage"], r["lbm_step"]) for r in sb]:
        bad.append("samples.csv: %d rows, the unbroken run's stages up to %d have %d (or other steps)" % (len(sb), k, len(sa)))
    else:
        dv = max(max(abs(float(x[c]) - float(y[c])) for c in ("v_mean", "q")) for x, y in zip(sa, sb))
        print("samples.csv: %d rows as the unbroken run's, max |diff| of v_mean and q %.3g m/s" % (len(sb), dv))
        if not dv <= 1e-9:
            bad.append("samples.csv: v_mean or q differ by %g m/s" % dv)
    if bad:
        raise SystemExit("stage %d after resume != unbroken run: %s" % (k, "; ".join(bad)))
    print("stage %d of %s matches the unbroken run (%d grains, %d contacts)"
          % (k, d, len(a["id"]), len(pa)))


if __name__ == "__main__":
    if sys.argv[1] == "run":
        run(*sys.argv[2:5])
    elif sys.argv[1] == "compact":
        compact(*sys.argv[2:])
    elif sys.argv[1] == "hydrostatic":
        hydrostatic(*sys.argv[2:6])
    elif sys.argv[1] == "deposition":
        deposition(*sys.argv[2:])
    else:
        compare(*sys.argv[2:4])
