# SPDX-License-Identifier: MIT
"""A column run carried to another machine through the repository, without its bulk files.

A long run (the reference column, ~10 h) can outlast the machine it runs on, and only the repository goes along. What it
needs to go on and to be reported at its end is small:
- the compact state of its last completed stage (checkpoint/stage.json + stage_KK.npz: the grains and
  contacts; the column script's --resume re-makes the fluid from them);
- its reference snapshot (the hydrostatic stage: the analysis's slab bounds, sigma'_zz0 and the contacts
  B_R counts against);
- the analysis of every completed stage (series.json of ``fluidise analyse --critical``), which stands in
  for the stage snapshots left behind (``fluidise analyse --prior``);
- samples.csv up to the last completed stage (the report's ring and drift of every stage read it).
``carry_out`` writes these into a directory (written to a temporary name and renamed); ``carry_in`` makes
a run directory of them, with every path re-rooted at the new run directory, for --resume.

A run still in its dry stages (a deposition of 10^4 grains runs for hours) has no stage and no analysis yet:
``carry_out_deposition`` carries its dry stage in progress, checkpoint/deposit.json and the compact copy it
names (deposit_NNNN.npz); --resume goes on from that copy where YADE's save is not there.

usage: /usr/bin/python3 -m fluidise.carry out RUN_DIR SERIES_JSON CARRY_DIR
       /usr/bin/python3 -m fluidise.carry out RUN_DIR CARRY_DIR      (a run in its dry stages)
       /usr/bin/python3 -m fluidise.carry in CARRY_DIR RUN_DIR
"""
import json
import os
import shutil
import sys

PRIOR = "prior_series.json"  # in a run directory: the analysis of stages whose snapshots are not there
SAMPLES = "samples.csv"  # the run's samples (fluidise.column.SAMPLE_KEYS)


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


def _write(dest, stage, npz, ref, series, samples):
    """The layout both sides share, in ``dest`` (written to a temporary name, then put in the place of any
    earlier one): checkpoint/stage.json (the last: it names the rest) and its npz, snapshots/ with the
    reference snapshot, prior_series.json, and the samples of the completed stages (the header and the
    first stage.json["samples_rows"] rows of the file ``samples``, if there is one)."""
    tmp = dest.rstrip("/") + ".tmp.%d" % os.getpid()
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.join(tmp, "checkpoint"))
    os.makedirs(os.path.join(tmp, "snapshots"))
    shutil.copy2(npz, os.path.join(tmp, "checkpoint", stage["stage_state"]))
    shutil.copy2(ref, os.path.join(tmp, "snapshots", os.path.basename(ref)))
    _dump(os.path.join(tmp, PRIOR), series)
    n = stage.get("samples_rows", 0)
    if n and samples and os.path.exists(samples):
        with open(samples) as f:
            lines = f.readlines()
        if len(lines) < 1 + n or not lines[n].endswith("\n"):
            raise CarryError("%s: %d whole rows, but stage.json counts %d of the completed stages"
                             % (samples, max(len(lines) - 1, 0), n))
        with open(os.path.join(tmp, SAMPLES), "w") as f:
            f.writelines(lines[:1 + n])
    _dump(os.path.join(tmp, "checkpoint", "stage.json"), stage)
    _replace(tmp, dest)


def _write_deposition(dest, dep, npz):
    """A dry stage in progress in ``dest`` (as _write): checkpoint/deposit.json and the compact copy it names."""
    tmp = dest.rstrip("/") + ".tmp.%d" % os.getpid()
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.join(tmp, "checkpoint"))
    shutil.copy2(npz, os.path.join(tmp, "checkpoint", dep["state"]))
    _dump(os.path.join(tmp, "checkpoint", "deposit.json"), dep)
    _replace(tmp, dest)


def _replace(tmp, dest):
    """``tmp`` in the place of ``dest`` (any earlier one removed after the rename)."""
    old = dest.rstrip("/") + ".old.%d" % os.getpid()
    if os.path.exists(dest):
        os.rename(dest, old)
    os.replace(tmp, dest)
    shutil.rmtree(old, ignore_errors=True)


def carry_out(run_dir, series_path, carry_dir):
    """The carried copy of ``run_dir`` in ``carry_dir``: checkpoint/stage.json and its npz, the reference
    snapshot, samples.csv up to that state, and ``series_path`` (the analysis of the completed stages, e.g.
    from the partial report; it must cover every snapshot of stage.json) as prior_series.json. Returns
    stage.json's metadata."""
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
    _write(carry_dir, stage, npz, ref, series, os.path.join(run_dir, SAMPLES))
    return stage


def _deposition(ck, hint=""):
    """(deposit.json's record, the path of the compact copy it names) in the checkpoint folder ``ck``."""
    dep = _load(os.path.join(ck, "deposit.json"))
    npz = os.path.join(ck, dep.get("state") or "")
    if not dep.get("state") or not os.path.exists(npz):
        raise CarryError("%s: deposit.json names no compact copy that is there (%r)%s" % (ck, dep.get("state"), hint))
    return dep, npz


def carry_out_deposition(run_dir, carry_dir):
    """The carried copy of ``run_dir``, a run in its dry stages, in ``carry_dir``: checkpoint/deposit.json and
    the compact copy it names (a run whose deposit.json names none: make it with
    scripts/compact_dry_state.py --deposition). Returns deposit.json's record."""
    ck = os.path.join(run_dir, "checkpoint")
    if any(os.path.exists(os.path.join(ck, n)) for n in ("stage.json", "dry.json")):
        raise CarryError("%s: the run is past its dry stages (it has %s): carry it with its analysis (out RUN_DIR "
                         "SERIES_JSON CARRY_DIR)" % (ck, "stage.json" if os.path.exists(os.path.join(ck, "stage.json"))
                                                     else "dry.json"))
    dep, npz = _deposition(ck, ": make it with scripts/compact_dry_state.py --deposition %s" % run_dir)
    _write_deposition(carry_dir, dep, npz)
    return dep


def carry_in(carry_dir, run_dir):
    """A run directory ``run_dir`` (new, or empty) from the carried copy in ``carry_dir``: its
    files, with the snapshot paths of stage.json and of prior_series.json re-rooted at run_dir/snapshots.
    Returns the number of completed stages (-1 for a run carried in its dry stages)."""
    def empty_run_dir():
        if os.path.exists(run_dir) and os.listdir(run_dir):
            raise CarryError("%s is not empty: resume the run it holds, or remove it first" % run_dir)

    if not os.path.exists(os.path.join(carry_dir, "checkpoint", "stage.json")) \
            and os.path.exists(os.path.join(carry_dir, "checkpoint", "deposit.json")):
        dep, npz = _deposition(os.path.join(carry_dir, "checkpoint"))
        empty_run_dir()
        if os.path.exists(run_dir):
            os.rmdir(run_dir)
        _write_deposition(run_dir, dep, npz)
        return -1
    stage = _load(os.path.join(carry_dir, "checkpoint", "stage.json"))
    series = _load(os.path.join(carry_dir, PRIOR))
    empty_run_dir()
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
    _write(run_dir, stage, npz, ref, series, os.path.join(carry_dir, SAMPLES))
    return stage["completed"]


def main(argv):
    try:
        if len(argv) == 4 and argv[0] == "out":
            st = carry_out(*argv[1:])
            print("[carry] %s: stage %d (%s) carried to %s" % (argv[1], st["completed"], st["rows"][-1]["stage"],
                                                               argv[3]), file=sys.stderr)
            return 0
        if len(argv) == 3 and argv[0] == "out":
            dep = carry_out_deposition(*argv[1:])
            print("[carry] %s: its %s in progress (%d checks) carried to %s"
                  % (argv[1], dep["in_dry"]["stage"], len(dep["in_dry"]["checks"]), argv[2]), file=sys.stderr)
            return 0
        if len(argv) == 3 and argv[0] == "in":
            k = carry_in(*argv[1:])
            print("[carry] %s: a run %s, from %s (resume it with --resume)"
                  % (argv[2], "in its dry stages" if k < 0 else "after stage %d" % k, argv[1]), file=sys.stderr)
            return 0
    except CarryError as e:
        print("[carry] error: %s" % e, file=sys.stderr)
        return 2
    print(__doc__.strip().split("usage: ")[-1], file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
