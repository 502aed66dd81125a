# SPDX-License-Identifier: MIT
"""--resume from a completed stage's compact state alone (checkpoint/stage.json + stage_KK.npz: the grains
and contacts, no YADE save and no fluid populations; what scripts/reference_run.sh --carry keeps in the
repository), against --resume from the full checkpoint of the same stage.

The test column from the unbroken run's dry state, to the end of stage 1 (full checkpoint and compact state);
then stage 2 twice: from the full checkpoint, and from the compact state, whose fluid is re-made with the
grains held (spin_up in the column script).
References and tolerances:
- the re-made fluid against the one stage 1 ended with: the bed's discharge within 5 % of the stage's. The
  spin-up holds it steady to 0.5 %, but the stage's own value is one sample of a window that was steady
  to 5 % (measured 2.6 %). What would fail it: a resume that skipped the spin-up starts stage 2 from
  fluid at rest (q = 0).
- stage 2 from the two starts: the stage ends steady, so its state is set by the grains and the forcing,
  not by the fluid it started from, to within the DEM's sensitivity to the path. The two starts differ in
  the fluid's transient state, which the full checkpoint carries and the spin-up does not (it makes a
  steady flow), so the grains see other loads early in the stage; the stage ends at 0.027 s with them still creeping (6e-6 m/s), and
  its end state keeps part of that difference. Compared per layer: sigma'/sigma'0 within 0.02 (measured
  0.0087, 0.25-0.37 Pa in layers 2-5 with the same pressure drop across the bed to 0.01 Pa; 0.02 is a
  fifth of the step between stages near onset), i_hyd within 0.01 (measured 0.003), Z within 0.1 (~6
  contact ends in a layer of ~120 grains; measured 0.06); the bed top within 1e-3 of the bed height
  (measured 6e-5) and the discharge within 3 %: the stage's q is one sample of a window steady to 5 %;
  measured 1.0 % and 0.84 % (the grains still creep at 2-4e-6 m/s when the stage ends; 0.03 % with
  Noble-Torczynski weights and the grains' own radius, whose bed is twice as permeable).
- the same for the compact state of stage 2 in progress (a stage in progress writes one only past its
  gradient ramp; the run killed after the first, 231 LBM steps in): the spin-up goes to the stage's
  gradient, and the stage goes on from its saved window for the ~150 LBM steps it has left. A coarser
  approximation than at a stage's end: the stage ends ~150 steps after the resume, before the fluid's
  transient state of the full run has its counterpart here; the excess pressure in the headroom of the
  full run's snapshots (0.3-0.6 Pa, where a steady flow has none) is up to 0.07 of the rho_f g h = 9 Pa
  over a layer. Tolerances: sigma'/sigma'0 and i_hyd within 0.03 (measured 0.019 and 0.022), the rest as above.
  A carried run resumes from such a state at most once per carry. (Saved in the middle of the ramp,
  105 of its 205 steps, the grains' response to the rising load is held up by the spin-up as well:
  sigma'/sigma'0 0.026 off; hence no compact state there.)
- a stage.json naming a missing state: exit 2, the file named, nothing run.

usage: /usr/bin/python3 tests/column/check_compact_resume.py YADE SCRIPT UNBROKEN_RUN OUT
       (FLUIDISE_CLI and PYTHONPATH as for the other column tests)
"""
import csv
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time

from fluidise import column_report

yade, script, unbroken, out = sys.argv[1:5]
failures = []


def check(ok, what):
    print("%s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def column(*args):
    r = subprocess.run([yade, "-n", "-x", script] + list(args), capture_output=True, text=True, timeout=1200)
    if r.returncode != 0:
        print(r.stdout[-2000:] + r.stderr[-4000:])
        sys.exit("column %s failed: exit %d" % (" ".join(args), r.returncode))
    return r.stderr


def rows(run):
    with open(os.path.join(run, "stages.csv")) as f:
        return {r["stage"]: r for r in csv.DictReader(f)}


def layers(run):
    """Per layer of stage 2: (sigma'/sigma'0, i_hyd, Z), and the bed height."""
    with open(os.path.join(run, "checkpoint", "meta.json")) as f:
        meta = json.load(f)
    snaps = [meta["snapshots"][0], meta["snapshots"][2]]
    series = column_report.analyse_series(os.environ["FLUIDISE_CLI"], snaps, meta["bed"]["plan"],
                                          os.path.join(run, "check"))["snapshots"]
    return [(l2["sigma"]["zz"] / l0["sigma"]["zz"], l2["i_hyd"], l2["Z"])
            for l0, l2 in zip(series[0]["layers"], series[1]["layers"])], meta["bed_height"]


def compact_only(d):
    """d as a carried run has it: the compact state alone (no meta.json, no YADE save, no fluid)."""
    for f in glob.glob(os.path.join(d, "checkpoint", "meta.json")) + glob.glob(os.path.join(d, "checkpoint", "scene_*")) \
            + glob.glob(os.path.join(d, "checkpoint", "fluid_*")):
        os.remove(f)


def in_stage_saved(d):
    """The compact state of a stage in progress is there (written only once its gradient ramp is done)."""
    try:
        with open(os.path.join(d, "checkpoint", "stage.json")) as f:
            p = json.load(f).get("in_stage")
        return bool(p) and p["applied"] >= 1
    except (OSError, ValueError, KeyError):
        return False


def spin_up_of(run, after):
    with open(os.path.join(run, "checkpoint", "meta.json")) as f:
        spins = json.load(f)["spin_ups"]
    spin = spins[0] if len(spins) == 1 else {}
    dq = abs(spin.get("q", 0.0) / spin.get("q_stage", 1.0) - 1.0)
    check(len(spins) == 1 and spin["after"].startswith(after) and spin["steady"] and dq <= 0.05,
          "%s: spin-up (%s) steady after %s LBM steps, discharge %.2g from the saved one (<= 0.05)"
          % (os.path.basename(run), spin.get("after"), spin.get("lbm_steps"), dq))


shutil.rmtree(out, ignore_errors=True)
full, compact, bad, mid = (os.path.join(out, n) for n in ("full", "compact", "bad", "mid"))
column("--preset", "test", "--dry-from", unbroken, "--stop-after", "1", "--out", full)
ck = os.path.join(full, "checkpoint")
with open(os.path.join(ck, "stage.json")) as f:
    stage = json.load(f)
npz = [os.path.basename(p) for p in glob.glob(os.path.join(ck, "stage_*.npz"))]
check(stage["completed"] == 1 and not stage["in_stage"] and npz == [stage["stage_state"]],
      "the compact state of stage 1 only: %s" % sorted(os.listdir(ck)))
for d in (compact, bad, mid):
    shutil.copytree(full, d)
for d in (compact, bad):
    compact_only(d)
os.remove(os.path.join(bad, "checkpoint", stage["stage_state"]))
r = subprocess.run([yade, "-n", "-x", script, "--resume", bad], capture_output=True, text=True, timeout=300)
check(r.returncode == 2 and "%s, which is missing" % stage["stage_state"] in r.stderr
      and not glob.glob(os.path.join(bad, "snapshots", "02_*")),
      "a stage.json naming a missing state: exit %d, %r" % (r.returncode, r.stderr.strip().splitlines()[-1:]))
# the compact state of stage 2 in progress (a checkpoint at every sample), the run killed after it
with open(mid + ".log", "w") as log:
    proc = subprocess.Popen([yade, "-n", "-x", script, "--resume", mid, "--stop-after", "2", "--checkpoint-every", "0"],
                            stdout=log, stderr=log, start_new_session=True)
    while not in_stage_saved(mid):
        if proc.poll() is not None:
            sys.exit("the column run ended (exit %d) before stage 2 was saved in progress; see %s.log" % (proc.returncode, mid))
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
compact_only(mid)

log_full = column("--resume", full, "--stop-after", "2")
log_compact = column("--resume", compact, "--stop-after", "2")
log_mid = column("--resume", mid, "--stop-after", "2")
check("from its compact state" in log_compact and "in stage 2 after" in log_mid and "from its compact state" not in log_full,
      "the full checkpoint resumed as such, the compact states (after stage 1, in stage 2) by a spin-up")
spin_up_of(compact, "stage1")
spin_up_of(mid, "stage2 after")

ra = rows(full)["stage2"]
la, height = layers(full)
for run in (compact, mid):
    rb, (lb, _) = rows(run)["stage2"], layers(run)
    dq = abs(float(rb["q"]) / float(ra["q"]) - 1.0)
    dtop = abs(float(rb["bed_top"]) - float(ra["bed_top"])) / height
    name = os.path.basename(run)
    check(ra["steady"] == rb["steady"] == "True" and dq <= 0.03 and dtop <= 1e-3,
          "%s: stage 2 steady in both; discharge %.2g (<= 0.03), bed top %.2g of the bed height (<= 1e-3)" % (name, dq, dtop))
    ds, di, dz = (max(abs(a[k] - b[k]) for a, b in zip(la, lb)) for k in range(3))
    tol_s, tol_i = (0.02, 0.01) if run == compact else (0.03, 0.03)
    check(ds <= tol_s and di <= tol_i and dz <= 0.1, "%s: stage 2 per layer: sigma'/sigma'0 %.2g (<= %g), i_hyd %.2g "
          "(<= %g), Z %.3g (<= 0.1)" % (name, ds, tol_s, di, tol_i, dz))
if failures:
    sys.exit("compact resume: %d failure(s)" % len(failures))
print("compact resume: ok")
