# SPDX-License-Identifier: MIT
"""A column run carried to another machine through the repository, without its bulk files.

A long run (the reference column, ~10 h) can outlast the machine it runs on, and only the repository goes along. What it
needs to go on and to be reported at its end is small:
- the compact state of its last completed stage (checkpoint/stage.json + stage_KK.npz: the grains and
  contacts; the column script's --resume re-makes the fluid from them);
- its reference snapshot (the hydrostatic stage: the analysis's slab bounds, sigma'_zz0 and the contacts
  B_R counts against);
- the analysis of every completed stage (series.json of ``fluidise analyse --critical``), which stands in
  for the stage snapshots left behind (``fluidise analyse --prior``).
``carry_out`` writes these into a directory (written to a temporary name and renamed); ``carry_in`` makes
a run directory of them, with every path re-rooted at the new run directory, for --resume.

usage: /usr/bin/python3 -m fluidise.carry out RUN_DIR SERIES_JSON CARRY_DIR
       /usr/bin/python3 -m fluidise.carry in CARRY_DIR RUN_DIR
"""
import json
import os
import shutil
import sys

PRIOR = "prior_series.json"  # in a run directory: the analysis of stages whose snapshots are not there


class CarryError(Exception):
    """A run or a carried copy that is not complete (the message names what is missing)."""


def _load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise CarryError("%s: cannot read (%s)" % (path, e))


def _dump(path, obj):
    with open(path + ".tmp", "w") as f:
        json.dump(obj, f, indent=1)
    os.replace(path + ".tmp", path)


def _write(dest, stage, npz, ref, series):
    """The layout both sides share, in ``dest`` (written to a temporary name, then put in the place of any
    earlier one): checkpoint/stage.json (the last: it names the rest) and its npz, snapshots/ with the
    reference snapshot, prior_series.json."""
    tmp = dest.rstrip("/") + ".tmp.%d" % os.getpid()
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.join(tmp, "checkpoint"))
    os.makedirs(os.path.join(tmp, "snapshots"))
    shutil.copy2(npz, os.path.join(tmp, "checkpoint", stage["stage_state"]))
    shutil.copy2(ref, os.path.join(tmp, "snapshots", os.path.basename(ref)))
    _dump(os.path.join(tmp, PRIOR), series)
    _dump(os.path.join(tmp, "checkpoint", "stage.json"), stage)
    old = dest.rstrip("/") + ".old.%d" % os.getpid()
    if os.path.exists(dest):
        os.rename(dest, old)
    os.replace(tmp, dest)
    shutil.rmtree(old, ignore_errors=True)


def carry_out(run_dir, series_path, carry_dir):
    """The carried copy of ``run_dir`` in ``carry_dir``: checkpoint/stage.json and its npz, the reference
    snapshot, and ``series_path`` (the analysis of the completed stages, e.g. from the partial report;
    it must cover every snapshot of stage.json) as prior_series.json. Returns stage.json's metadata."""
    ck = os.path.join(run_dir, "checkpoint")
    stage = _load(os.path.join(ck, "stage.json"))
    npz = os.path.join(ck, stage.get("stage_state", ""))
    if not stage.get("stage_state") or not os.path.exists(npz):
        raise CarryError("%s: stage.json names no compact state that is there (%r)" % (ck, stage.get("stage_state")))
    series = _load(series_path)
    analysed = {s.get("file") for s in series.get("snapshots", [])}
    missing = [s for s in stage["snapshots"] if s not in analysed]
    if missing:
        raise CarryError("%s does not cover the snapshot %s of %s" % (series_path, missing[0], ck))
    ref = stage["snapshots"][0]
    if not os.path.exists(ref):
        raise CarryError("%s: the reference snapshot %s is missing" % (ck, ref))
    _write(carry_dir, stage, npz, ref, series)
    return stage


def carry_in(carry_dir, run_dir):
    """A run directory ``run_dir`` (new, or empty) from the carried copy in ``carry_dir``: its
    files, with the snapshot paths of stage.json and of prior_series.json re-rooted at run_dir/snapshots.
    Returns the number of completed stages."""
    stage = _load(os.path.join(carry_dir, "checkpoint", "stage.json"))
    series = _load(os.path.join(carry_dir, PRIOR))
    if os.path.exists(run_dir) and os.listdir(run_dir):
        raise CarryError("%s is not empty: resume the run it holds, or remove it first" % run_dir)
    moved = {s: os.path.join(os.path.abspath(run_dir), "snapshots", os.path.basename(s)) for s in stage["snapshots"]}
    stage["snapshots"] = [moved[s] for s in stage["snapshots"]]
    for s in series.get("snapshots", []):
        s["file"] = moved.get(s.get("file"), s.get("file"))
    ref = os.path.join(carry_dir, "snapshots", os.path.basename(stage["snapshots"][0]))
    npz = os.path.join(carry_dir, "checkpoint", stage["stage_state"])
    for f in (ref, npz):
        if not os.path.exists(f):
            raise CarryError("%s: %s is missing" % (carry_dir, f))
    if os.path.exists(run_dir):
        os.rmdir(run_dir)  # empty: replaced by the new one
    _write(run_dir, stage, npz, ref, series)
    return stage["completed"]


def main(argv):
    try:
        if len(argv) == 4 and argv[0] == "out":
            st = carry_out(*argv[1:])
            print("[carry] %s: stage %d (%s) carried to %s" % (argv[1], st["completed"], st["rows"][-1]["stage"],
                                                               argv[3]), file=sys.stderr)
            return 0
        if len(argv) == 3 and argv[0] == "in":
            k = carry_in(*argv[1:])
            print("[carry] %s: a run after stage %d, from %s (resume it with --resume)" % (argv[2], k, argv[1]),
                  file=sys.stderr)
            return 0
    except CarryError as e:
        print("[carry] error: %s" % e, file=sys.stderr)
        return 2
    print(__doc__.strip().split("usage: ")[-1], file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
