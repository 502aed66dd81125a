#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Error against run time for the lbm solver: plane Poiseuille (body-force driven, BGK and
TRT) and the drag on a simple cubic array of spheres against Zick & Homsy (1982) at c = 0.125 (BGK and
TRT with the default solid operator Eq. 28, TRT with Eq. 33), at several resolutions. Each case is one
call of build/bin/lbm-validate; the script writes <results>/lbm_validation.csv, a PNG plot of
|relative error| against wall-clock time, and prints a Markdown table for the README.

Usage: /usr/bin/python3 studies/lbm/lbm_validation.py RESULTS_DIR [--bin build/bin/lbm-validate] [--quick]
(needs numpy + matplotlib: Debian's /usr/bin/python3)."""
import argparse
import csv
import os
import subprocess
import sys

TAU = 0.8
POISEUILLE_W = [8, 16, 32, 64]
ZH_DIAMETERS = [5, 8, 12, 16, 24]
FIELDS = ["case", "collision", "tau", "resolution", "cells", "error", "value", "reference", "steps", "seconds"]


def run(binary, args):
    """One case; None (with the reason on stderr) when lbm-validate exits 1 because the run reached its
    step cap: a case that did not converge has no error to report."""
    r = subprocess.run([binary] + [str(a) for a in args], capture_output=True, text=True)
    if r.returncode == 1 and "not converged" in r.stderr:
        print("  %s: %s (left out of the table)" % (" ".join(map(str, args)), r.stderr.strip()), file=sys.stderr)
        return None
    if r.returncode != 0:
        raise SystemExit("lbm-validate %s failed (exit %d): %s" % (" ".join(map(str, args)), r.returncode,
                                                                    r.stderr.strip()))
    row = dict(zip(FIELDS, r.stdout.strip().splitlines()[-1].split(",")))
    print("  " + ", ".join(f"{k}={row[k]}" for k in ("case", "collision", "resolution", "error", "seconds")), flush=True)
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="output folder for the CSV and PNG")
    ap.add_argument("--bin", default=os.path.join(os.path.dirname(__file__), "..", "..", "build", "bin", "lbm-validate"))
    ap.add_argument("--quick", action="store_true", help="fewer resolutions (smoke test)")
    a = ap.parse_args()
    os.makedirs(a.results, exist_ok=True)
    widths = POISEUILLE_W[:2] if a.quick else POISEUILLE_W
    diameters = ZH_DIAMETERS[:2] if a.quick else ZH_DIAMETERS

    jobs = []
    for model in ("BGK", "TRT"):
        jobs += [["poiseuille", model, TAU, w] for w in widths]
    for model, op in (("BGK", "eq28"), ("TRT", "eq28"), ("TRT", "eq33")):
        jobs += [["zickhomsy", model, TAU, d, 0.125, op] for d in diameters]
    rows = []
    for j in jobs:
        row = run(a.bin, j)
        if row is not None:
            rows.append(row)

    csv_path = os.path.join(a.results, "lbm_validation.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    series = {}
    for r in rows:
        series.setdefault((r["case"], r["collision"]), []).append(r)
    for (case, model), rs in sorted(series.items()):
        t = [float(r["seconds"]) for r in rs]
        e = [max(abs(float(r["error"])), 1e-16) for r in rs]
        ax.loglog(t, e, "o-", label=f"{case} {model}")
        for r, ti, ei in zip(rs, t, e):
            ax.annotate(r["resolution"], (ti, ei), fontsize=7, textcoords="offset points", xytext=(3, 3))
    ax.set_xlabel("wall-clock time [s]")
    ax.set_ylabel("|relative error|")
    ax.set_title(f"lbm: error against run time (tau = {TAU}; labels = W or cells per diameter)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    png_path = os.path.join(a.results, "lbm_validation.png")
    fig.tight_layout()
    fig.savefig(png_path, dpi=120)

    print("\n| case | collision | resolution | cells | rel. error | steps | time [s] |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['case']} | {r['collision']} | {r['resolution']} | {r['cells']} | {float(r['error']):+.3e} | "
              f"{r['steps']} | {float(r['seconds']):.2f} |")
    print(f"\nwrote {csv_path} and {png_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
