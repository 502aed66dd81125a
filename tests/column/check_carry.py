# SPDX-License-Identifier: MIT
"""A run carried to another machine (fluidise.carry, scripts/reference_run.sh --carry) and finished there.

The test column of column_compact_resume (RUN: stage 2 completed) is carried with `reference_run.sh --carry
RUN DOCS` (its partial report in DOCS/partial, the carried copy in DOCS/carry); then, with no run directory,
`reference_run.sh OUT DOCS` makes OUT from DOCS/carry and resumes it to the end (its own test preset),
leaving the stage snapshots 1-2 behind. Checked:
- the carried copy is small: the compact state, the reference snapshot, the analysis and the samples of
  the completed stages (RUN's first stage.json["samples_rows"] rows), no stage snapshot, no YADE save, no fluid;
- the finished run: all stages in its table, stages 0-2 equal to RUN's (they are RUN's rows), one fluid
  spin-up (after stage 2), snapshots 1-2 absent and 3-4 made, samples.csv beginning with RUN's samples of
  stages 0-2 and going on with those of stages 3-4;
- its report: the series has every stage, the rows of stages 1-2 equal to RUN's own analysis of its
  snapshots (exactly: the JSON round trip of fluidise analyse --prior is exact), the onset analysis over the
  whole series, the summary copied to DOCS;
- `fluidise.carry in` refuses a directory that is not empty (exit 2, nothing changed).
What would fail it: a report that analysed only the snapshots still there (3 rows), a carry that lost
the reference snapshot (the analysis would have no sigma'_zz0), or one that lost the samples (the report's
ring and drift of stages 0-2 would be missing).

usage: /usr/bin/python3 tests/column/check_carry.py SOURCE_DIR RUN OUT
       (FLUIDISE_CLI and PYTHONPATH as for the other column tests)
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

from fluidise import column_report

src, run, out = sys.argv[1:4]
failures = []


def check(ok, what):
    print("%s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def script(*args):
    r = subprocess.run(["bash", os.path.join(src, "scripts", "reference_run.sh")] + list(args), capture_output=True,
                       text=True, timeout=1200)
    if r.returncode != 0:
        print(r.stdout[-2000:] + r.stderr[-4000:])
        sys.exit("reference_run.sh %s failed: exit %d" % (" ".join(args), r.returncode))
    return r.stderr


shutil.rmtree(out, ignore_errors=True)
docs, carried = os.path.join(out, "docs"), os.path.join(out, "run")
with open(os.path.join(run, "checkpoint", "meta.json")) as f:
    meta = json.load(f)
with tempfile.TemporaryDirectory() as tmp:
    own = column_report.analyse_series(os.environ["FLUIDISE_CLI"], meta["snapshots"], meta["bed"]["plan"], tmp)

script("--carry", run, docs)
files = sorted(os.path.relpath(os.path.join(d, f), os.path.join(docs, "carry"))
               for d, _, fs in os.walk(os.path.join(docs, "carry")) for f in fs)
size = sum(os.path.getsize(os.path.join(docs, "carry", f)) for f in files)
with open(os.path.join(docs, "carry", "checkpoint", "stage.json")) as f:
    carried_stage = json.load(f)
with open(os.path.join(run, "samples.csv")) as f:
    samples_run = f.readlines()
n_samples = carried_stage["samples_rows"]
with open(os.path.join(docs, "carry", "samples.csv")) as f:
    samples_carried = f.readlines()
check(carried_stage["completed"] == 2 and not carried_stage["in_stage"]
      and files == ["checkpoint/stage.json", "checkpoint/" + carried_stage["stage_state"], "prior_series.json",
                    "samples.csv", "snapshots/00_hydrostatic.h5"]
      and n_samples > 0 and samples_carried == samples_run[:1 + n_samples]
      and os.path.exists(os.path.join(docs, "partial", "summary.json")),
      "carried: %s (%.2f MB), and the partial report" % (files, size / 1e6))

kept = os.path.join(out, "carry-kept")  # the finished run's report replaces DOCS, and its carry with it
shutil.copytree(os.path.join(docs, "carry"), kept)
script(carried, docs)  # no run in OUT: made from DOCS/carry, resumed to the end
with open(os.path.join(carried, "checkpoint", "meta.json")) as f:
    done = json.load(f)
with open(os.path.join(run, "stages.csv")) as f:
    rows_run = list(csv.DictReader(f))
with open(os.path.join(carried, "stages.csv")) as f:
    rows = list(csv.DictReader(f))
snaps = sorted(os.listdir(os.path.join(carried, "snapshots")))
check(len(rows) == len(meta["params"]["stages"]) + 1 and rows[:3] == rows_run[:3],
      "the finished run has %d stages, stages 0-2 those of the carried run" % len(rows))
with open(os.path.join(carried, "samples.csv")) as f:
    samples_done = list(csv.DictReader(f))
stages_done = [r["stage"] for r in samples_done]
check(len(samples_done) == done["samples_rows"] and samples_done[:n_samples] == list(csv.DictReader(samples_carried))
      and set(stages_done[:n_samples]) == {"hydrostatic", "stage1", "stage2"}
      and set(stages_done[n_samples:]) == {"stage3", "stage4"},
      "samples.csv: the carried run's %d samples of stages 0-2, then %d of stages 3-4"
      % (n_samples, len(samples_done) - n_samples))
check([s["after"] for s in done["spin_ups"]] == ["stage2"] and snaps == ["00_hydrostatic.h5", "03_stage3.h5", "04_stage4.h5"],
      "one fluid spin-up (after %s); snapshots %s" % ([s["after"] for s in done["spin_ups"]], snaps))

with open(os.path.join(carried, "series.json")) as f:
    series = json.load(f)
moved = [dict(s, file=None) for s in series["snapshots"][1:3]]
theirs = [dict(s, file=None) for s in own["snapshots"][1:3]]
check(len(series["snapshots"]) == len(rows) and moved == theirs and series.get("critical", {}).get("bed"),
      "the report's series: %d snapshots, stages 1-2 exactly the carried run's analysis, the onset over all"
      % len(series["snapshots"]))
with open(os.path.join(docs, "summary.json")) as f:
    rung = [s["stage"] for s in json.load(f)["stages"] if s.get("ring") and s.get("drift")]
check(os.path.exists(os.path.join(docs, "figures")) and rung == [r["stage"] for r in rows[1:]],  # seepage stages
      "the finished report copied to DOCS, with the ring and drift of the stages %s" % rung)

r = subprocess.run(["/usr/bin/python3", "-m", "fluidise.carry", "in", os.path.join(out, "docs-gone"), carried],
                   capture_output=True, text=True)
check(r.returncode == 2 and "cannot read" in r.stderr, "carry in from nothing: exit %d, %r" % (r.returncode, r.stderr.strip()))
before = sorted(os.listdir(carried))
r = subprocess.run(["/usr/bin/python3", "-m", "fluidise.carry", "in", kept, carried], capture_output=True, text=True)
check(r.returncode == 2 and "is not empty" in r.stderr and sorted(os.listdir(carried)) == before,
      "carry in onto a run: exit %d, %r, nothing changed" % (r.returncode, r.stderr.strip()))
if failures:
    sys.exit("carry: %d failure(s)" % len(failures))
print("carry: ok")
