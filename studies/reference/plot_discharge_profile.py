# SPDX-License-Identifier: MIT
"""The fluid's slice profiles of column snapshots: the superficial velocity (discharge) and the excess pore
pressure against height, with the bed (floor to its top, max z + r) shaded, and the bed's discharge
(fluidise.bed.bed_discharge) against the lattice's mean. In a steady flow every slice carries the same
lattice mass flux: a free fluid whose discharge varies along z is not steady (a tall column's ringing);
a steady difference between the bed and the free fluid is the profile's fluid-fraction weighting of the
bed's partly solid cells (README, the reference run).

usage: /usr/bin/python3 studies/reference/plot_discharge_profile.py SNAPSHOT.h5 [SNAPSHOT.h5 ...] -o PNG
       (PYTHONPATH=build/python)
"""
import os
import sys

import numpy as np

from fluidise.bed import bed_discharge, bed_top
from fluidise.snapshot import read_snapshot


def main(argv):
    if "-o" not in argv or argv.index("-o") == len(argv) - 1 or argv.index("-o") == 0:
        print(__doc__.strip().split("usage: ")[-1], file=sys.stderr)
        return 2
    out = argv[argv.index("-o") + 1]
    paths = [a for i, a in enumerate(argv) if a != "-o" and (i == 0 or argv[i - 1] != "-o")]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax_q, ax_p) = plt.subplots(1, 2, figsize=(10, 5.5), sharey=True)
    for path in paths:
        try:
            s = read_snapshot(path)
            f = s["fluid"]
        except (ValueError, OSError, KeyError) as e:
            print("plot_discharge_profile: %s: no fluid profile (%s)" % (path, e), file=sys.stderr)
            return 2
        z, q, p = (np.asarray(f[k]) for k in ("z", "discharge_velocity", "pressure"))
        top = bed_top(s["position"], s["radius"])
        qb = bed_discharge(z, q, 0.0, top)
        name = os.path.splitext(os.path.basename(path))[0]
        line, = ax_q.plot(1e3 * q, 1e3 * z, label="%s: bed %.3f, lattice mean %.3f mm/s" % (name, 1e3 * qb, 1e3 * q.mean()))
        ax_q.axvline(1e3 * qb, color=line.get_color(), ls=":")
        ax_p.plot(p, 1e3 * z, color=line.get_color())
        print("%s: bed discharge %.4g m/s, lattice mean %.4g m/s, free fluid %.4g-%.4g m/s"
              % (path, qb, q.mean(), q[(z < 0) | (z > top)].min(), q[(z < 0) | (z > top)].max()), file=sys.stderr)
    for ax in (ax_q, ax_p):
        ax.axhspan(0, 1e3 * top, color="0.9", zorder=0)
        ax.grid(alpha=0.3)
    ax_q.set_xlabel("superficial velocity [mm/s]")
    ax_q.set_ylabel("z [mm] (shaded: the bed)")
    ax_p.set_xlabel("excess pore pressure [Pa]")
    ax_q.legend(fontsize=7, loc="upper right")
    fig.suptitle("slice profiles of the fluid: in a steady flow every slice carries the same discharge", fontsize=10)
    fig.tight_layout()
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
