# SPDX-License-Identifier: MIT
"""Bad parameters of the column script stop it before anything is written: a clear message naming the
parameter or file (no traceback), exit status 2, and no output folder.

usage: /usr/bin/python3 tests/column/column_bad_input.py YADE SCRIPT SCRATCH_DIR
"""
import os
import shutil
import subprocess
import sys

yade, script, scratch = sys.argv[1:4]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
failures = []
cases = [
    (["--set", "young=-5"], "parameter young = -5 must be > 0"),
    (["--set", "tau=0.5"], "parameter tau = 0.5 must be > 0.5"),
    (["--set", "collision=mrt"], "parameter collision = 'mrt' must be one of bgk, trt"),
    (["--set", "stages=[1.0,0.5]"], "must be increasing"),
    (["--set", "nonsense=1"], "unknown parameter 'nonsense'"),
    (["--packing", os.path.join(scratch, "missing.h5")], "--packing %s" % os.path.join(scratch, "missing.h5")),
    (["--resume", os.path.join(scratch, "nothing")], "no completed checkpoint"),
    (["--dry-from", os.path.join(scratch, "nothing")], "--dry-from"),
]
for k, (args, needle) in enumerate(cases):
    out = os.path.join(scratch, "run%d" % k)
    r = subprocess.run([yade, "-n", "-x", script, "--preset", "test", "--out", out] + args, capture_output=True,
                       text=True, timeout=300)
    err = r.stdout + r.stderr
    ok = r.returncode == 2 and needle in err and "Traceback" not in err
    written = os.path.exists(out)
    print("%s  %s -> exit %d%s%s" % ("ok  " if ok and not written else "FAIL", " ".join(args), r.returncode,
                                     "" if needle in err else " (message lacks %r)" % needle,
                                     " (wrote %s)" % out if written else ""))
    if not ok or written:
        failures.append(" ".join(args))
        print(err[-2000:])
# --help: the options and the parameters with their defaults, exit 0, nothing written.
r = subprocess.run([yade, "-n", "-x", os.path.abspath(script), "--help"], capture_output=True, text=True, timeout=300,
                   cwd=scratch)
err = r.stdout + r.stderr
ok = r.returncode == 0 and all(s in err for s in ("--preset", "--checkpoint-every", "parameters (--set", "young = ")) \
    and not os.path.exists(os.path.join(scratch, "results"))
print("%s  --help -> exit %d" % ("ok  " if ok else "FAIL", r.returncode))
if not ok:
    failures.append("--help")
    print(err[-2000:])
# The long presets print their size and estimate and wait for --yes: exit 3, nothing written.
for preset, needle in (("paper", "preset paper: 17607 grains"), ("reference", "preset reference: 17607 grains")):
    out = os.path.join(scratch, preset)
    r = subprocess.run([yade, "-n", "-x", script, "--preset", preset, "--out", out], capture_output=True, text=True,
                       timeout=300)
    err = r.stdout + r.stderr
    ok = r.returncode == 3 and needle in err and "run time <=" in err and "add --yes" in err and not os.path.exists(out)
    print("%s  --preset %s without --yes -> exit %d" % ("ok  " if ok else "FAIL", preset, r.returncode))
    if not ok:
        failures.append("--preset " + preset)
        print(err[-2000:])
# A stale copy of the package in a build's python/ (the source changed, cmake not run since): refused
# before anything is written. On a scratch tree (the script, a build directory holding the built package
# and a CMakeCache.txt naming the tree as its source, a changed source), run without $PYTHONPATH so that
# the script imports the tree's copy.
tree = os.path.join(scratch, "tree")
pkg = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "yade_engine", "python", "fluidise")
import fluidise  # noqa: E402  (the built package, from $PYTHONPATH)
shutil.copytree(os.path.dirname(fluidise.__file__), os.path.join(tree, "build", "python", "fluidise"),
                ignore=shutil.ignore_patterns("__pycache__"))
shutil.copytree(pkg, os.path.join(tree, "yade_engine", "python", "fluidise"), ignore=shutil.ignore_patterns("__pycache__"))
with open(os.path.join(tree, "yade_engine", "python", "fluidise", "steady.py"), "a") as f:
    f.write("# changed after the build\n")
with open(os.path.join(tree, "build", "CMakeCache.txt"), "w") as f:
    f.write("CMAKE_HOME_DIRECTORY:INTERNAL=%s\n" % tree)
os.makedirs(os.path.join(tree, "scripts"))
shutil.copy(script, os.path.join(tree, "scripts"))
out = os.path.join(scratch, "stale")
r = subprocess.run([yade, "-n", "-x", os.path.join(tree, "scripts", os.path.basename(script)), "--preset", "test",
                    "--out", out], capture_output=True, text=True, timeout=300,
                   env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"})
err = r.stdout + r.stderr
ok = r.returncode == 2 and "differs from its source" in err and "(steady.py)" in err and not os.path.exists(out)
print("%s  a stale build/python copy -> exit %d" % ("ok  " if ok else "FAIL", r.returncode))
if not ok:
    failures.append("stale package copy")
    print(err[-2000:])
if failures:
    sys.exit("bad input not refused cleanly: %s" % "; ".join(failures))
print("all bad inputs refused with exit 2 and nothing written")
