# SPDX-License-Identifier: MIT
"""The compact copy of a column run's dry state: RUN_DIR/checkpoint/dry.npz (fluidise.yade.save_state,
a quarter of YADE's dry.bin.gz) from RUN_DIR/checkpoint/dry.bin.gz, for runs made before the column wrote it
itself. ``--dry-from`` accepts a checkpoint/ with dry.json and dry.npz only.

usage: yade -n -x scripts/compact_dry_state.py RUN_DIR
"""
import inspect
import json
import os
import sys

_here = os.path.dirname(os.path.abspath(inspect.getframeinfo(inspect.currentframe()).filename))
sys.path.append(os.path.join(_here, "..", "build", "python"))  # after $PYTHONPATH, as the column script
import fluidise.yade as fy  # noqa: E402


def main(argv):
    if len(argv) != 1:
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
