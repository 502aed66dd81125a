# SPDX-License-Identifier: MIT
"""The compact copy of a column run's dry state: RUN_DIR/checkpoint/dry.npz (fluidise.yade.save_state,
a quarter of YADE's dry.bin.gz) from RUN_DIR/checkpoint/dry.bin.gz, for runs made before the column wrote it
itself. ``--dry-from`` accepts a checkpoint/ with dry.json and dry.npz only.

With --deposition, the compact copy of a dry stage in progress (deposit_NNNN.npz beside the YADE save that
checkpoint/deposit.json names, which then names it too; fluidise.carry takes it along), for runs whose
column did not write it. The run must not be running (it rewrites deposit.json at its next checkpoint).

usage: yade -n -x scripts/compact_dry_state.py [--deposition] RUN_DIR
"""
import inspect
import json
import os
import re
import sys

_here = os.path.dirname(os.path.abspath(inspect.getframeinfo(inspect.currentframe()).filename))
sys.path.append(os.path.join(_here, "..", "build", "python"))  # after $PYTHONPATH, as the column script
import fluidise.yade as fy  # noqa: E402


def deposition(run_dir):
    ck = os.path.join(run_dir, "checkpoint")
    path = os.path.join(ck, "deposit.json")
    try:
        with open(path) as f:
            dep = json.load(f)
        scene = os.path.join(ck, dep["scene"])
        O.load(scene)
    except (OSError, ValueError, KeyError, RuntimeError) as e:
        print("compact_dry_state: %s: no dry stage in progress (%s)" % (path, e), file=sys.stderr)
        return 2
    dep["state"] = re.sub(r"\.bin\.gz$", "", dep["scene"]) + ".npz"
    out = os.path.join(ck, dep["state"])
    fy.save_state(O, dep["ids"], out)
    with open(path + ".tmp", "w") as f:
        json.dump(dep, f)
    os.replace(path + ".tmp", path)
    print("compact_dry_state: %s (%d grains, %d contacts, %.1f MB; %s %.1f MB), named in %s"
          % (out, len(dep["ids"]), sum(1 for it in O.interactions if it.isReal), os.path.getsize(out) / 1e6,
             dep["scene"], os.path.getsize(scene) / 1e6, path), file=sys.stderr)
    return 0


def main(argv):
    if len(argv) == 2 and argv[0] == "--deposition":
        return deposition(argv[1])
    if len(argv) != 1 or argv[0].startswith("--"):
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    ck = os.path.join(argv[0], "checkpoint")
    try:
        with open(os.path.join(ck, "dry.json")) as f:
            ids = json.load(f)["ids"]
        O.load(os.path.join(ck, "dry.bin.gz"))
    except (OSError, ValueError, KeyError, RuntimeError) as e:
        print("compact_dry_state: %s: no dry state (%s)" % (ck, e), file=sys.stderr)
        return 2
    fy.strip_subdomains(O)
    out = os.path.join(ck, "dry.npz")
    fy.save_state(O, ids, out)
    print("compact_dry_state: %s (%d grains, %d contacts, %.1f MB; dry.bin.gz %.1f MB)"
          % (out, len(ids), sum(1 for it in O.interactions if it.isReal), os.path.getsize(out) / 1e6,
             os.path.getsize(os.path.join(ck, "dry.bin.gz")) / 1e6), file=sys.stderr)
    return 0


code = main(sys.argv[1:])
sys.stdout.flush()
sys.stderr.flush()
os._exit(code)
