# SPDX-License-Identifier: MIT
"""The column from an install outside the tree: `cmake --install BUILD --prefix SCRATCH/prefix`, the entry
script copied to a directory with no build/ beside it, $PYTHONPATH the prefix's site directory, no
$FLUIDISE_CLI and a $PATH without the build's or /usr/local's bin: the test preset runs to its report
(the package, its stale-copy check and the analysis CLI all found from the install), and with --mpi under
mpiexec the job starts on its ranks from the same install (the paper preset's estimate, then exit 3
without --yes: the start-up that a missing build/ stopped before).

usage: /usr/bin/python3 tests/column/check_installed.py BUILD_DIR SOURCE_DIR YADE SCRATCH [MPIEXEC]
"""
import glob
import json
import os
import shutil
import subprocess
import sys

build, source, yade, scratch = sys.argv[1:5]
mpiexec = sys.argv[5] if len(sys.argv) > 5 else None
shutil.rmtree(scratch, ignore_errors=True)
prefix = os.path.join(scratch, "prefix")
elsewhere = os.path.join(scratch, "elsewhere")
os.makedirs(elsewhere)
failures = []


def check(ok, what, log=""):
    print("%s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)
        print(log[-3000:])


r = subprocess.run(["cmake", "--install", build, "--prefix", prefix], capture_output=True, text=True)
check(r.returncode == 0, "cmake --install into %s" % prefix, r.stdout + r.stderr)
site = [os.path.dirname(p) for p in glob.glob(os.path.join(prefix, "lib", "python*", "*-packages", "fluidise"))]
check(len(site) == 1, "the installed package: %s" % site)
if failures:
    sys.exit("install failed")
script = os.path.join(elsewhere, "fluidisation_column.py")
shutil.copy(os.path.join(source, "scripts", "fluidisation_column.py"), script)
env = {k: v for k, v in os.environ.items() if k not in ("FLUIDISE_CLI", "PYTHONPATH")}
env.update(PYTHONPATH=site[0], PATH="/usr/bin:/bin", FLUIDISE_THREADS="1")

out = os.path.join(scratch, "run")
r = subprocess.run([yade, "-n", "-x", script, "--preset", "test", "--out", out], cwd=elsewhere, env=env,
                   capture_output=True, text=True, timeout=1700)
log = r.stdout + r.stderr
check(r.returncode == 0 and os.path.exists(os.path.join(out, "summary.json")) and "Traceback" not in log,
      "the test preset from the install: exit %d, report written" % r.returncode, log)
if os.path.exists(os.path.join(out, "summary.json")):
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    check(bool(summary), "summary.json holds the report")
check(not os.path.exists(os.path.join(scratch, "build")), "no build/ beside the copied script")

if mpiexec:
    out = os.path.join(scratch, "mpi")
    r = subprocess.run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", "2", yade, "-n", "-x", script, "--mpi",
                        "--preset", "paper", "--out", out], cwd=elsewhere, env=env, capture_output=True, text=True,
                       timeout=600)
    log = r.stdout + r.stderr
    check(r.returncode == 3 and "preset paper: 17607 grains" in log and "add --yes" in log and "Traceback" not in log
          and not os.path.exists(out), "--mpi from the install: started on 2 ranks, the estimate, exit %d" % r.returncode,
          log)
if failures:
    sys.exit("the column from an install: %s" % "; ".join(failures))
print("the column runs from an install outside the tree")
