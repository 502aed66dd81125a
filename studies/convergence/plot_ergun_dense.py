#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""K / K_Ergun of the fixed dense bed against the lattice resolution, by both discharges.

usage: /usr/bin/python3 studies/convergence/plot_ergun_dense.py [CSV] [PNG]
(defaults docs/convergence/ergun_dense.csv and docs/convergence/ergun_dense.png; the CSV's rows are
studies/convergence/ergun_column.py runs: K_throughput_over_K_ergun uses the lattice's mass flux, K_over_K_ergun the
fluid-weighted u_z, the only one of runs that recorded no throughput.) Writes the PNG through a temporary name."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "docs/convergence/ergun_dense.csv"
    out = sys.argv[2] if len(sys.argv) > 2 else "docs/convergence/ergun_dense.png"
    with open(src) as f:
        rows = sorted(csv.DictReader(f), key=lambda r: float(r["cells_per_dmin"]))
    if not rows or "K_throughput_over_K_ergun" not in rows[0]:
        sys.exit("plot_ergun_dense: %s has no K_throughput_over_K_ergun column" % src)
    cells = [float(r["cells_per_dmin"]) for r in rows]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot(cells, [float(r["K_throughput_over_K_ergun"]) for r in rows], "o-", label="the lattice's mass flux (throughput)")
    ax.plot(cells, [float(r["K_over_K_ergun"]) for r in rows], "s--", color="0.5", label="fluid-weighted u_z")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.axvline(5.0, color="r", ls=":", lw=0.8, label="the reference preset (5 cells per d_min)")
    ax.set_xlabel("lattice cells per smallest grain diameter")
    ax.set_ylabel("K / K_Ergun")
    ax.set_title("fixed dense bed, n = %.3f, BGK tau 0.56, Eq. 28" % float(rows[0]["porosity"]), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(out)


main()
