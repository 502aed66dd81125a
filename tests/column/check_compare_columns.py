# SPDX-License-Identifier: MIT
"""scripts/compare_columns.py on two different runs' reports (the test column between frictional walls
and between frictionless ones): one table row per run and stage, each value that run's own report's (the
bed's from summary.json; the bottom layer's sigma'/sigma'0 from layers.csv, checked here against
series.json, the analysis's JSON of the same snapshots, to 5e-4: the table prints three decimals); the
two runs' rows differ (the frictionless walls carry none of the bed's weight, so its bottom layer's stress
differs from the frictional column's beyond the table's 1e-3); naming them the other way round swaps their
rows; the figure is written; a directory that is no report gives exit 2 and no output.

usage: /usr/bin/python3 tests/column/check_compare_columns.py RUN_A RUN_B WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys

run_a, run_b, work = sys.argv[1:4]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "compare_columns.py")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
bad = []
TOL = 5e-4  # the table prints three decimals


def table(named, md, png=None):
    """{name: [row cells]} of compare_columns' Markdown table for NAME=RUN pairs."""
    args = ["/usr/bin/python3", script] + ["%s=%s" % nr for nr in named] + ["-o", md]
    if png:
        args += ["--figure", png]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("compare_columns failed (exit %d): %s" % (r.returncode, r.stderr))
    rows = {name: [] for name, _ in named}
    for line in open(md).read().splitlines():
        cells = line.split("|")[1:-1]
        if cells and cells[0].strip() in rows:
            rows[cells[0].strip()].append(cells)
    return rows


def values(row):
    """The bed's sigma'/sigma'0, the bottom layer's, R and the sliding fraction of a table row."""
    return [float(row[k]) for k in (5, 6, 7, 10)]


def own_report(name, run, rows):
    with open(os.path.join(run, "summary.json")) as f:
        sm = json.load(f)
    with open(os.path.join(run, "series.json")) as f:
        series = json.load(f)
    if len(rows) != len(sm["stages"]):
        bad.append("%s: %d table rows, expected %d" % (name, len(rows), len(sm["stages"])))
    s0 = series["snapshots"][0]["layers"][-1]["sigma"]["zz"]
    for k, (row, st) in enumerate(zip(rows, sm["stages"])):
        bottom = series["snapshots"][k]["layers"][-1]["sigma"]["zz"] / s0
        got, want = values(row), [st["sigma_ratio"], bottom, st["R"], st["Sc"]]
        if any(abs(g - w) > TOL for g, w in zip(got, want)):
            bad.append("%s %s: bed sigma ratio, bottom layer, R, sliding %s, expected %s" % (name, st["stage"], got, want))
    print("%s: %d rows, the last stage's bottom layer %s (series %.4f)"
          % (name, len(rows), rows[-1][6].strip(), series["snapshots"][-1]["layers"][-1]["sigma"]["zz"] / s0))


md, png = os.path.join(work, "compare.md"), os.path.join(work, "compare.png")
rows = table([("a", run_a), ("b", run_b)], md, png)
own_report("a", run_a, rows["a"])
own_report("b", run_b, rows["b"])
differ = [k for k, (ra, rb) in enumerate(zip(rows["a"], rows["b"]))
          if any(abs(x - y) > 2 * TOL for x, y in zip(values(ra)[1:2], values(rb)[1:2]))]
if not differ:
    bad.append("the two runs' bottom layers agree at every stage: the comparison does not tell them apart")
print("the runs' bottom layers differ at stages %s" % differ)
swapped = table([("a", run_b), ("b", run_a)], os.path.join(work, "swapped.md"))
if [values(r) for r in swapped["a"]] != [values(r) for r in rows["b"]] or \
   [values(r) for r in swapped["b"]] != [values(r) for r in rows["a"]]:
    bad.append("naming the runs the other way round does not swap their rows")
if not os.path.getsize(png):
    bad.append("no figure")
out = os.path.join(work, "none.md")
r = subprocess.run(["/usr/bin/python3", script, "x=" + work, "-o", out], capture_output=True, text=True)
if r.returncode != 2 or "not a column report" not in r.stderr or os.path.exists(out):
    bad.append("no report: exit %d, %r" % (r.returncode, r.stderr.strip()))
if bad:
    sys.exit("compare_columns: " + "; ".join(bad))
print("compare_columns: ok")
