# SPDX-License-Identifier: MIT
"""The fluidisation column with --mpi (real mpiexec, 3 ranks oversubscribed on the test machine's cores).

usage: column_mpi.py deposition YADE MPIEXEC SCRIPT SERIAL_RUN OUT  (dry stages distributed, then hydrostatic)
       column_mpi.py kill    YADE MPIEXEC SCRIPT DRY_RUN OUT     (distributed run, one worker killed)
       column_mpi.py resume  YADE MPIEXEC SCRIPT OUT             (--resume OUT --mpi to the end)
       column_mpi.py serial  YADE SCRIPT DRY_RUN OUT             (the serial twin)
       column_mpi.py compare CLI MPI_OUT SERIAL_OUT

deposition: the whole test column's dry stages under mpiexec (deposition and friction on the workers,
fluidise.mpi.MpiDry), the hydrostatic stage on a fresh split of the saved dry state, against the serial run
of the same preset (the column_run test). The first equilibrium check, 2000 DEM steps into the deposition,
must give the serial run's grain-grain contact count exactly and its unbalanced force within 1e-6 relative:
the distributed sums of fluidise.yade.force_balance are YADE's unbalancedForce (tested to 1e-12 in
tests/yade_engine/yade_force_balance.py), and the trajectories have not yet diverged (they differ by the
summation order's round-off, which the falling grains' collisions amplify: measured 1.6e-9, with 553
contacts in both). After that the two depositions are two realisations of the same random process, so the
dry state is compared against the spread of serial depositions over seeds (test preset, seeds 7-10, measured
max - min: porosity 0.0086, Z = 2 x grain contacts / grains 0.05): both equilibria reached, porosity within
0.01 and Z within 0.1 of the serial run (measured: 0.0037 and 0.023).

The other runs start from the test preset's dry, frictional state (--dry-from the column_run test's output)
with the same short wet protocol (OPTIONS): hydrostatic, then i_o = 0.5 and 0.8 x Terzaghi's i_cr, both
below the onset, where the bed stays a static packing (at and above the onset the bed flows and the
two runs can only be compared over an ensemble of seeds, far beyond a ctest's minutes).

kill: the worker of rank 1 is sent SIGKILL once stage 2 has started (stage 1's checkpoint is complete).
The whole job must stop (mpiexec exits non-zero within 60 s, saying which rank died) and leave stage 1's
checkpoint intact: meta.json says stage 1, the scene and the fluid state load, the snapshots of the
hydrostatic state and stage 1 are there and stage 2's is not.
resume: continues that checkpoint under mpiexec to the end (analysis and report included), exit 0.
compare: the distributed (killed and resumed) run against the serial one, from the same dry state. The
first split (at the start of the coupled stages, and again at the resume) keeps every contact's
tangential history (fluidise.mpi.split_keeping_contacts: the contacts mpy rebuilds, those a subdomain
boundary cuts and the grain-wall ones, get their saved shear state back), so the two runs differ only
by the other summation order of the forces (round-off, 1e-16), which the stages below onset amplify
little: hydrostatic bed height and porosity within 1e-9 (measured: equal), the discharge of every
stage within 1e-6 relative (measured 7.8e-14 in stage 1, 1.3e-9 in stage 2, which ran after the
kill, the resume and a second split), sigma'zz / sigma'zz0 of every layer and stage within 1e-6
(measured <= 9.2e-10), and Z of every layer and stage within 0.02, i.e. at most one contact of a
layer's ~100 grains made or lost by round-off (measured: equal). Without the kept history (mpy's own
split) stage 2's discharge differed by 3.9 % and sigma'/sigma'0 by 0.009.
"""
import csv
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np

OPTIONS = ["--preset", "test", "--stages", "0.5,0.8", "--set", "stage_min_time=0.005", "--set", "stage_max_time=0.01",
           "--set", "ramp_time=0.0072"]  # 100 LBM steps of the test column
ENV = dict(os.environ, FLUIDISE_THREADS="1")


def mpi_cmd(yade, mpiexec, script, *args):
    return [mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", "3", yade, "-n", "-x", script] + list(args)


def rank_pid(parent, rank):
    """The pid of the child of ``parent`` (mpiexec) that is MPI rank ``rank``."""
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % d) as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid != parent:
                continue
            with open("/proc/%s/environ" % d, "rb") as f:
                env = f.read().split(b"\0")
        except OSError:
            continue
        if ("OMPI_COMM_WORLD_RANK=%d" % rank).encode() in env:
            return int(d)
    return None


def deposition(yade, mpiexec, script, serial_run, out):
    subprocess.run(["rm", "-rf", out])
    opts = ["--preset", "test", "--stop-after", "0", "--set", "stage_min_time=0.005", "--set", "stage_max_time=0.01"]
    r = subprocess.run(mpi_cmd(yade, mpiexec, script, *opts, "--out", out, "--mpi"), capture_output=True, text=True,
                       env=ENV, timeout=900)
    log = r.stdout + r.stderr
    if r.returncode != 0:
        sys.exit("FAIL: the distributed run exit %d\n%s" % (r.returncode, log[-3000:]))
    failures = []
    if "--mpi: the dry stages on 2 DEM workers" not in log:
        failures.append("the log does not say that the dry stages ran on the 2 workers")

    def dry_of(run):
        with open(os.path.join(run, "checkpoint", "dry.json")) as f:
            j = json.load(f)
        with open(os.path.join(run, "checkpoint", "meta.json")) as f:
            return j, json.load(f)

    dm, mm = dry_of(out)
    ds, ms = dry_of(serial_run)
    if dm["ids"] != ds["ids"]:
        failures.append("the grains' ids differ from the serial run's")
    if [d["reached"] for d in dm["dry"]] != [True, True]:
        failures.append("dry equilibria reached: %s" % [(d["stage"], d["reached"]) for d in dm["dry"]])
    (it_m, unb_m, n_m, _), (it_s, unb_s, n_s, _) = dm["dry"][0]["checks"][0], ds["dry"][0]["checks"][0]
    print("first check: DEM step %d / %d, unbalanced %.12g / %.12g (rel diff %.3g), contacts %d / %d"
          % (it_m, it_s, unb_m, unb_s, abs(unb_m - unb_s) / unb_s, n_m, n_s))
    if it_m != it_s or n_m != n_s or not abs(unb_m - unb_s) <= 1e-6 * unb_s:
        failures.append("the first check differs from the serial run's")
    n = len(dm["ids"])
    for what, a, b, tol in (("porosity", mm["bed"]["porosity"], ms["bed"]["porosity"], 0.01),
                            ("Z dry (2 x grain contacts / grains)", 2.0 * dm["dry"][1]["contacts"] / n,
                             2.0 * ds["dry"][1]["contacts"] / n, 0.1)):
        print("%-40s mpi %.6g serial %.6g  diff %.3g (tol %g)" % (what, a, b, abs(a - b), tol))
        if not abs(a - b) <= tol:
            failures.append(what)
    if failures:
        sys.exit("FAIL: " + "; ".join(failures) + "\n" + log[-3000:])
    print("OK: the dry stages on the workers")


def kill(yade, mpiexec, script, dry, out):
    subprocess.run(["rm", "-rf", out])
    log = open(out + ".log", "w")
    p = subprocess.Popen(mpi_cmd(yade, mpiexec, script, *OPTIONS, "--dry-from", dry, "--out", out, "--mpi"),
                         stdout=log, stderr=subprocess.STDOUT, env=ENV)
    deadline = time.time() + 900
    while time.time() < deadline and p.poll() is None:
        with open(out + ".log") as f:
            if "stage stage2" in f.read():
                break
        time.sleep(0.5)
    if p.poll() is not None:
        sys.exit("the run ended (exit %s) before stage 2 started; log %s.log" % (p.returncode, out))
    time.sleep(3)  # into stage 2
    pid = rank_pid(p.pid, 1)
    if pid is None:
        p.kill()
        sys.exit("no process of rank 1 among mpiexec's children")
    os.kill(pid, signal.SIGKILL)
    t0 = time.time()
    try:
        code = p.wait(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        sys.exit("FAIL: the job was still running 60 s after rank 1 was killed")
    with open(out + ".log") as f:
        text = f.read()
    print("rank 1 (pid %d) killed; mpiexec exited %d after %.1f s" % (pid, code, time.time() - t0))
    failures = []
    if code == 0:
        failures.append("mpiexec exit status 0 after a worker was killed")
    if "rank 1" not in text or "signal 9" not in text:
        failures.append("no message naming the killed rank and its signal in the output")
    ck = os.path.join(out, "checkpoint")
    with open(os.path.join(ck, "meta.json")) as f:
        meta = json.load(f)
    if meta["completed"] != 1:
        failures.append("the checkpoint says stage %s, expected 1" % meta["completed"])
    fluid = np.load(os.path.join(ck, meta["checkpoint_files"]["fluid"]))
    if not np.all(np.isfinite(fluid)) or fluid.size == 0:
        failures.append("the fluid state of the checkpoint is empty or not finite")
    snaps = sorted(os.listdir(os.path.join(out, "snapshots")))
    if snaps != ["00_hydrostatic.h5", "01_stage1.h5"]:
        failures.append("snapshots %s, expected the hydrostatic state and stage 1 only" % snaps)
    if [os.path.basename(s) for s in meta["snapshots"]] != ["00_hydrostatic.h5", "01_stage1.h5"]:
        failures.append("the checkpoint lists snapshots %s" % meta["snapshots"])
    if failures:
        sys.exit("FAIL: " + "; ".join(failures) + "\n" + text[-3000:])
    print("OK: the job stopped; stage 1's checkpoint is intact")


def resume(yade, mpiexec, script, out):
    r = subprocess.run(mpi_cmd(yade, mpiexec, script, "--resume", out, "--mpi"), capture_output=True, text=True,
                       env=ENV, timeout=900)
    if r.returncode != 0:
        sys.exit("FAIL: --resume --mpi exit %d\n%s" % (r.returncode, (r.stdout + r.stderr)[-3000:]))
    for f in ("summary.json", "series.json", "layers.csv", "stages.csv", "snapshots/02_stage2.h5"):
        if not os.path.exists(os.path.join(out, f)):
            sys.exit("FAIL: the resumed run wrote no %s" % f)
    print("OK: resumed and finished")


def serial(yade, script, dry, out):
    subprocess.run(["rm", "-rf", out])
    # the same stages and one more that is not run: --stop-after 2 ends before the report
    opts = [o if o != "0.5,0.8" else "0.5,0.8,2.0" for o in OPTIONS]
    r = subprocess.run([yade, "-n", "-x", script] + opts + ["--dry-from", dry, "--out", out, "--stop-after", "2"],
                       capture_output=True, text=True, env=ENV, timeout=900)
    if r.returncode != 0:
        sys.exit("FAIL: serial run exit %d\n%s" % (r.returncode, (r.stdout + r.stderr)[-3000:]))
    print("OK: serial twin")


def layers(cli, out):
    meta = json.load(open(os.path.join(out, "checkpoint", "meta.json")))
    plan = meta["bed"]["plan"]
    snaps = [os.path.join(out, "snapshots", os.path.basename(s)) for s in meta["snapshots"]]
    r = subprocess.run([cli, "analyse"] + snaps + ["--reference", snaps[0], "--layers", str(plan["layers"]),
                                                   "--exclude-bottom", repr(plan["boundary"]), "--format", "csv"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("fluidise analyse failed: %s" % r.stderr)
    rows = list(csv.DictReader(r.stdout.splitlines()))
    table = {}
    for row in rows:
        if row["layer"].isdigit():  # the layers, not the whole-bed row
            table[(os.path.basename(row["file"]), int(row["layer"]))] = row
    return meta, table


def compare(cli, mpi_out, serial_out):
    mm, lm = layers(cli, mpi_out)
    ms, ls = layers(cli, serial_out)
    failures = []

    def check(what, a, b, tol, relative=False):
        d = abs(a - b) / (abs(b) if relative else 1.0)
        print("%-40s mpi %.6g serial %.6g  diff %.3g%s (tol %g)" % (what, a, b, d, " rel" if relative else "", tol))
        if not d <= tol:
            failures.append(what)

    check("hydrostatic bed height [m]", mm["bed"]["height"], ms["bed"]["height"], 1e-9, True)
    check("hydrostatic porosity", mm["bed"]["porosity"], ms["bed"]["porosity"], 1e-9)
    rows_m = {r["stage"]: r for r in mm["rows"]}
    for r in ms["rows"]:
        if r["stage"] != "hydrostatic":
            check("%s discharge q [m/s]" % r["stage"], rows_m[r["stage"]]["q"], r["q"], 1e-6, True)
    for (snap, layer), row in sorted(ls.items()):
        other = lm.get((snap, layer))
        if other is None:
            failures.append("no layer %d of %s in the distributed run" % (layer, snap))
            continue
        check("%s layer %d Z" % (snap, layer), float(other["Z"]), float(row["Z"]), 0.02)
        s0m, s0s = float(lm[("00_hydrostatic.h5", layer)]["sigma_zz"]), float(ls[("00_hydrostatic.h5", layer)]["sigma_zz"])
        check("%s layer %d sigma'zz/sigma'zz0" % (snap, layer), float(other["sigma_zz"]) / s0m,
              float(row["sigma_zz"]) / s0s, 1e-6)
    if len(mm["rows"]) != len(ms["rows"]):
        failures.append("%d stages distributed, %d serial" % (len(mm["rows"]), len(ms["rows"])))
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))
    print("OK")


if __name__ == "__main__":
    mode, args = sys.argv[1], sys.argv[2:]
    dict(deposition=deposition, kill=kill, resume=resume, serial=serial, compare=compare)[mode](*args)
