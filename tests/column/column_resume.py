# SPDX-License-Identifier: MIT
"""Resume after a kill: run the test column, SIGKILL it once stage 1 is checkpointed, resume it with
--resume up to the next stage, and (mode ``compare``) check that stage against an unbroken run.

usage: /usr/bin/python3 tests/column/column_resume.py run YADE SCRIPT DIR
       /usr/bin/python3 tests/column/column_resume.py compare UNBROKEN_DIR DIR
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


def run(yade, script, d):
    base = [yade, "-n", "-x", script]
    with open(os.path.join(d + ".log"), "w") as log:
        proc = subprocess.Popen(base + ["--preset", "test", "--out", d], stdout=log, stderr=log,
                                start_new_session=True)
        while completed(d) < 1:
            if proc.poll() is not None:
                raise SystemExit("the column run ended (exit %d) before stage 1 was checkpointed; see %s.log"
                                 % (proc.returncode, d))
            time.sleep(0.2)
        os.killpg(proc.pid, signal.SIGKILL)  # a hard kill: nothing gets to clean up
        proc.wait()
    k = completed(d)
    print("killed after stage %d was checkpointed; resuming to stage %d" % (k, k + 1))
    r = subprocess.run(base + ["--resume", d, "--stop-after", str(k + 1)])
    if r.returncode != 0:
        raise SystemExit("--resume failed with exit %d" % r.returncode)
    with open(os.path.join(d, "resumed_stage"), "w") as f:
        f.write(str(k + 1))


def compare(unbroken, d):
    from fluidise.snapshot import read_snapshot
    import numpy as np
    with open(os.path.join(d, "resumed_stage")) as f:
        k = int(f.read())
    name = "%02d_stage%d.h5" % (k, k)
    a = read_snapshot(os.path.join(unbroken, "snapshots", name))
    b = read_snapshot(os.path.join(d, "snapshots", name))
    # Reference: the unbroken run. Tolerance 0 (bitwise): the fluid state is restored bit for bit, YADE's
    # binary save keeps every double, the DEM runs on one thread and the fluid's reductions have a fixed
    # order for a fixed thread count.
    bad = []
    for key in ("position", "velocity", "angular_velocity"):
        if a[key].shape != b[key].shape or not np.array_equal(a[key], b[key]):
            bad.append("%s differs (max |diff| %g)" % (key, float(np.max(np.abs(a[key] - b[key])))
                       if a[key].shape == b[key].shape else -1))
    for key in ("id1", "id2", "force_normal", "force_tangential"):
        if a[key].shape != b[key].shape or not np.array_equal(a[key], b[key]):
            bad.append("contacts: %s differs" % key)
    if not np.array_equal(a["fluid"]["pressure"], b["fluid"]["pressure"]):
        bad.append("fluid pressure differs (max |diff| %g Pa)"
                   % float(np.max(np.abs(a["fluid"]["pressure"] - b["fluid"]["pressure"]))))
    if a["time"] != b["time"] or a["step"] != b["step"]:
        bad.append("time/step differ: %r/%r vs %r/%r" % (a["time"], a["step"], b["time"], b["step"]))
    if bad:
        raise SystemExit("stage %d after resume != unbroken run: %s" % (k, "; ".join(bad)))
    print("stage %d after kill + resume is bit-identical to the unbroken run (%d grains, %d contacts)"
          % (k, len(a["id"]), len(a["id1"])))


if __name__ == "__main__":
    if sys.argv[1] == "run":
        run(*sys.argv[2:5])
    else:
        compare(*sys.argv[2:4])
