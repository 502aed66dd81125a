#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot the per-layer metrics of a `fluidise analyse --format json` result as one PNG.

usage: /usr/bin/python3 scripts/plot_layers.py RESULT.json OUT.png [--title TEXT]

One panel per metric (Z, Ms, Sc, R, sigma'zz, K, e, B_R, i_hyd when present), layer-mean height on the
vertical axis (the bed as it stands), one line per snapshot of the series.
"""
import argparse
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PANELS = [  # (key, label, reference line or None)
    ("Z", "coordination number Z", 4.0),
    ("Ms", "stable fraction Ms (n_c >= 4)", 0.75),
    ("Sc", "sliding fraction Sc", None),
    ("R", "constraint ratio R", 1.0),
    ("sigma_zz", "sigma'_zz [Pa]", 0.0),
    ("K", "K = (sxx+syy)/(2 szz)", None),
    ("e", "void ratio e", None),
    ("B_R", "broken contacts B_R [%]", None),
    ("i_hyd", "local hydraulic gradient", None),
]


def value(layer, key):
    if key == "sigma_zz":
        return layer.get("sigma", {}).get("zz")
    return layer.get(key)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("result")
    ap.add_argument("png")
    ap.add_argument("--title", default=None)
    a = ap.parse_args(argv)
    with open(a.result) as f:
        data = json.load(f)
    snaps = data["snapshots"]
    present = [p for p in PANELS if any(value(l, p[0]) is not None for s in snaps for l in s["layers"])]
    if not present:
        sys.exit("plot_layers: %s has no per-layer metrics to plot" % a.result)
    ncol = min(3, len(present))
    nrow = (len(present) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.6 * nrow), squeeze=False, sharey=True)
    cmap = plt.get_cmap("viridis")
    for k, (key, label, ref) in enumerate(present):
        ax = axes[k // ncol][k % ncol]
        for j, s in enumerate(snaps):
            rows = [(0.5 * (l["z_min"] + l["z_max"]) * 1e3, value(l, key)) for l in s["layers"]]
            rows = [r for r in rows if r[1] is not None]
            if not rows:
                continue
            z, v = zip(*rows)
            colour = cmap(j / max(1, len(snaps) - 1))
            ax.plot(v, z, "o-", ms=3, color=colour, label=os.path.basename(s.get("file", str(j))))
        if ref is not None:
            ax.axvline(ref, color="0.5", ls="--", lw=0.8)
        ax.set_xlabel(label)
        ax.grid(alpha=0.3)
        if k % ncol == 0:
            ax.set_ylabel("layer centre z [mm]")
    for k in range(len(present), nrow * ncol):
        axes[k // ncol][k % ncol].axis("off")
    if len(snaps) <= 10:
        axes[0][0].legend(fontsize=7)
    fig.suptitle(a.title or os.path.basename(a.result))
    fig.tight_layout()
    tmp = a.png + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, a.png)


if __name__ == "__main__":
    main(sys.argv[1:])
