# SPDX-License-Identifier: MIT
"""--dry-from with other friction (re-friction): the test column's dry state (the unbroken run: frictional
walls, mu_wall 0.3) re-made between frictionless walls against the same column deposited between
frictionless walls from the start (column_frictionless).

Reference: the same deposition and the same protocol (frictionless equilibrium, then mu 0.3 on the grains
and 0 on the walls, to equilibrium), run from scratch. The re-friction starts from the end of the
unbroken run's own friction stage (mu_wall 0.3), which moved the grains a little after the deposition,
and reaches its equilibrium only to the dry tolerance (unbalanced force < dry_tol), not to round-off, so
the rest states are compared to tolerances set by that: sigma'_zz0 of every layer within 2 %, Z within
0.05, the bed height within 1e-3 of it (measured 1e-5, 0 and 1.4e-7).
What they must tell apart: the state that keeps the old friction stage (the wall friction holding the dry
stress, the unbroken run) differs by 26-51 % in sigma'_zz0 below the top layer; the check asserts that
the unbroken run fails it. Also: a dry state with other stiffness is refused (exit 2, the key named,
nothing written), and the re-made dry state records where it came from.

usage: /usr/bin/python3 tests/column/check_refriction.py YADE SCRIPT UNBROKEN_RUN FRICTIONLESS_RUN OUT
       (FLUIDISE_CLI and PYTHONPATH as for the other column tests)
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

from fluidise import column_report

yade, script, unbroken, frictionless, out = sys.argv[1:6]
failures = []


def check(ok, what):
    print("%s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def rest_state(run):
    with open(os.path.join(run, "checkpoint", "meta.json")) as f:
        meta = json.load(f)
    with tempfile.TemporaryDirectory() as tmp:
        snap = column_report.analyse_series(os.environ["FLUIDISE_CLI"], meta["snapshots"][:1], meta["bed"]["plan"],
                                            tmp)["snapshots"][0]
    return meta, snap


def differences(a, b):
    """(largest relative difference of sigma'_zz0, largest |dZ| over the layers, relative bed height)."""
    (ma, sa), (mb, sb) = a, b
    ds = max(abs(la["sigma"]["zz"] / lb["sigma"]["zz"] - 1.0) for la, lb in zip(sa["layers"], sb["layers"]))
    dz = max(abs(la["Z"] - lb["Z"]) for la, lb in zip(sa["layers"], sb["layers"]))
    return ds, dz, abs(ma["bed_height"] / mb["bed_height"] - 1.0)


def within(d):
    return d[0] <= 0.02 and d[1] <= 0.05 and d[2] <= 1e-3


shutil.rmtree(out, ignore_errors=True)
base = [yade, "-n", "-x", script, "--preset", "test", "--dry-from", unbroken, "--stop-after", "0"]
# another stiffness is another dry state: refused, the key named, nothing written
bad = out + "-young"
shutil.rmtree(bad, ignore_errors=True)
r = subprocess.run(base + ["--set", "young=3e6", "--out", bad], capture_output=True, text=True, timeout=300)
err = r.stdout + r.stderr
check(r.returncode == 2 and "young (300000.0, here 3000000.0)" in err and "only mu and mu_wall may differ" in err
      and not os.path.exists(bad), "--dry-from with other young: exit %d, message %r" % (
          r.returncode, [l for l in err.splitlines() if "error" in l][-1:]))

r = subprocess.run(base + ["--set", "mu_wall=0.0", "--out", out], capture_output=True, text=True, timeout=1200)
if r.returncode != 0:
    print(r.stdout[-2000:] + r.stderr[-4000:])
    sys.exit("re-friction run failed: exit %d" % r.returncode)
with open(os.path.join(out, "checkpoint", "dry.json")) as f:
    dry = json.load(f)
stages = [d["stage"] for d in dry["dry"]]
check(len(stages) == 3 and "mu_wall = 0 (again)" in stages[2] and all(d["reached"] for d in dry["dry"]),
      "dry stages %s, all at equilibrium" % stages)
src = dry["dry"][2].get("refriction_from", {})
check(src.get("mu_wall") == 0.3 and os.path.samefile(src.get("run", "/nonexistent"), unbroken)
      and dry["params"]["mu_wall"] == 0.0, "re-made from %s (mu_wall %r), now mu_wall %r"
      % (src.get("run"), src.get("mu_wall"), dry["params"]["mu_wall"]))

ref = rest_state(frictionless)
d = differences(rest_state(out), ref)
check(within(d), "re-friction against deposition between frictionless walls: sigma'_zz0 %.2g (<= 0.02), Z %.3g "
      "(<= 0.05), bed height %.2g (<= 1e-3)" % d)
d = differences(rest_state(unbroken), ref)
check(not within(d), "the frictional-wall state fails the same comparison: sigma'_zz0 %.2g, Z %.3g, bed height %.2g"
      % d)
if failures:
    sys.exit("re-friction: %d failure(s)" % len(failures))
print("re-friction: ok")
