# SPDX-License-Identifier: MIT
"""scripts/compare_columns.py on the unbroken test run's report: one table row per run and stage, each
value the report's own (the bed's from summary.json; the bottom layer's sigma'/sigma'0 from layers.csv,
checked here against series.json, the analysis's JSON of the same snapshots, to 5e-4: the table prints
three decimals), the figure written; a directory that is no report gives exit 2 and no output.

usage: /usr/bin/python3 tests/column/check_compare_columns.py UNBROKEN_RUN WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys

run, work = sys.argv[1:3]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "compare_columns.py")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
bad = []
md, png = os.path.join(work, "compare.md"), os.path.join(work, "compare.png")
r = subprocess.run(["/usr/bin/python3", script, "a=" + run, "b=" + run, "-o", md, "--figure", png],
                   capture_output=True, text=True)
if r.returncode != 0:
    sys.exit("compare_columns failed (exit %d): %s" % (r.returncode, r.stderr))
with open(os.path.join(run, "summary.json")) as f:
    sm = json.load(f)
with open(os.path.join(run, "series.json")) as f:
    series = json.load(f)
rows = [l.split("|")[1:-1] for l in open(md).read().splitlines() if l.startswith("| a ") or l.startswith("| b ")]
if len(rows) != 2 * len(sm["stages"]):
    bad.append("%d table rows, expected %d" % (len(rows), 2 * len(sm["stages"])))
s0 = series["snapshots"][0]["layers"][-1]["sigma"]["zz"]
for k, (row, st) in enumerate(zip(rows, sm["stages"])):
    bottom = series["snapshots"][k]["layers"][-1]["sigma"]["zz"] / s0
    got = [float(x) for x in (row[5], row[6], row[7], row[10])]
    want = [st["sigma_ratio"], bottom, st["R"], st["Sc"]]
    if any(abs(g - w) > 5e-4 for g, w in zip(got, want)):
        bad.append("%s: bed sigma ratio, bottom layer, R, sliding %s, expected %s" % (st["stage"], got, want))
if not os.path.getsize(png):
    bad.append("no figure")
print("rows %d, last stage's bottom layer %s (series %.4f)" % (len(rows), rows[len(sm["stages"]) - 1][6].strip(),
                                                              series["snapshots"][-1]["layers"][-1]["sigma"]["zz"] / s0))
out = os.path.join(work, "none.md")
r = subprocess.run(["/usr/bin/python3", script, "x=" + work, "-o", out], capture_output=True, text=True)
if r.returncode != 2 or "not a column report" not in r.stderr or os.path.exists(out):
    bad.append("no report: exit %d, %r" % (r.returncode, r.stderr.strip()))
if bad:
    sys.exit("compare_columns: " + "; ".join(bad))
print("compare_columns: ok")
