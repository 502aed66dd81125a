# SPDX-License-Identifier: MIT
"""A column run's values beside the seed paper's, every number read from the run's own files.

usage: /usr/bin/python3 studies/reference/paper_table.py RUN_DIR OUT.md
       (RUN_DIR: a column run's report: summary.json, stages.csv and layers.csv, e.g. docs/reference, or the
        partial report of a run still going or stopped, e.g. docs/reference-periodic/partial;
       PYTHONPATH: the fluidise package, e.g. build/python)

The states compared are the two of docs/failure.md, "Protocol", found from layers.csv and stages.csv by
fluidise.failure: the onset stage (the first at which a layer's sigma'_zz is below 0.05 of its hydrostatic
value) and the last stage at rest before it (the grains' mean speed below fluidise.failure.REST_SPEED).
Each quantity is counted by one rule in every column: Z counts contacts with any particle (and, in its own
row, with particles of the same layer only), at rest and at the onset alike; layer values stand beside the
paper's layer values (its sliding <= 10 % is the bottom layer's). Gradients are given as i_o and as
i_o / i_T (Terzaghi's gradient of the run's sample).
"""
import csv
import json
import os
import sys

from fluidise import failure
from fluidise.column import PAPER_VALUES


def num(v):
    return float(v) if v not in ("", None) else None


def series_of(layers_csv):
    """The series structure fluidise.failure reads, from the analysis's CSV (one row per snapshot and layer,
    and the bed's)."""
    snaps, by_file = [], {}
    with open(layers_csv) as f:
        for r in csv.DictReader(f):
            if r["file"] not in by_file:
                by_file[r["file"]] = dict(file=r["file"], layers=[], bed=None)
                snaps.append(by_file[r["file"]])
            rec = {k: num(v) for k, v in r.items() if k not in ("file", "layer")}
            rec["sigma"] = dict(xx=rec["sigma_xx"], yy=rec["sigma_yy"], zz=rec["sigma_zz"])
            if r["layer"] == "bed":
                by_file[r["file"]]["bed"] = rec
            else:
                by_file[r["file"]]["layers"].append(rec)
    return dict(snapshots=snaps)


def main(argv):
    if len(argv) != 2:
        raise SystemExit(__doc__)
    run, out = argv
    with open(os.path.join(run, "summary.json")) as f:
        sm = json.load(f)
    with open(os.path.join(run, "stages.csv")) as f:
        rows = list(csv.DictReader(f))
    series = series_of(os.path.join(run, "layers.csv"))
    i_t = sm["i_cr_terzaghi"]
    i_o = [float(r["i_o_target"]) for r in rows]
    v = [float(r["v_mean"]) for r in rows]
    on = failure.onset(series, i_o)
    k_on = on["stage"]
    k_rest = failure.last_at_rest(v, k_on)
    snaps = series["snapshots"]
    p = PAPER_VALUES

    def at(k, key, layer=None):
        if k is None:
            return None
        rec = snaps[k]["bed"] if layer is None else snaps[k]["layers"][layer]
        return rec.get(key)

    def g(k):
        return "-" if k is None else "%s (i_o %.3f = %.3f i_T)" % (rows[k]["stage"], i_o[k], i_o[k] / i_t)

    def f3(x, fmt="%.3f"):
        return "-" if x is None else fmt % x

    ratios = failure.layer_sigma_ratios(series)
    n_l = len(snaps[0]["layers"])
    fl = sm.get("flow") or {}
    lines = [
        "<!-- written by studies/reference/paper_table.py from %s -->" % os.path.normpath(run),
        "",
        "States (docs/failure.md): **at rest** = %s, the last stage whose grains move at < %g m/s; **onset** = %s, "
        "the first stage with a layer below %g of its sigma'_zz0 (layer%s %s; the previous stage: %s). Terzaghi's "
        "i_T = %.4f." % (g(k_rest), failure.REST_SPEED, g(k_on), 0.05, "s" if len(on["layers"]) > 1 else "",
                         ", ".join(map(str, on["layers"])) or "-", g(k_on - 1) if k_on else "-", i_t),
        "",
        "| quantity | paper | at rest | at the onset | source |",
        "|---|---|---|---|---|",
        "| onset gradient | i_cr %.3f (experiment %.3f) | - | i_o %s = %s i_T, fails from the %s | layers.csv: sigma_zz |" % (
            p["i_cr"], p["i_cr_experiment"], f3(on["i_o"]), f3(on["i_o"] / i_t if on["i_o"] else None),
            {True: "bottom", False: "top" if on["from_top"] else "middle", None: "-"}[on["from_bottom"]]),
        "| R, bed | %.2f at onset | %s | %s | layers.csv: R |" % (p["R_onset"], f3(at(k_rest, "R")), f3(at(k_on, "R"))),
        "| M_s, bed | %.2f at onset | %s | %s | layers.csv: Ms |" % (p["Ms_onset"], f3(at(k_rest, "Ms")), f3(at(k_on, "Ms"))),
        "| Z_avg, bed (contacts with any particle) | %.1f at onset | %s | %s | layers.csv: Z |" % (
            p["Z_onset"], f3(at(k_rest, "Z")), f3(at(k_on, "Z"))),
        "| Z_avg, bed (same-layer contacts only) | - | %s | %s | layers.csv: Z_in_layer |" % (
            f3(at(k_rest, "Z_in_layer")), f3(at(k_on, "Z_in_layer"))),
        "| Z50, bed | %d at onset | %s | %s | layers.csv: Z50 |" % (p["Z50_onset"], f3(at(k_rest, "Z50"), "%.0f"),
                                                                    f3(at(k_on, "Z50"), "%.0f")),
        "| sliding, bottom layer | <= %.2f for i_hyd <= 1 | %s (i_hyd %s) | %s (i_hyd %s) | layers.csv: Sc, i_hyd |" % (
            p["sliding_below_i1"], f3(at(k_rest, "Sc", n_l - 1)), f3(at(k_rest, "i_hyd", n_l - 1)),
            f3(at(k_on, "Sc", n_l - 1)), f3(at(k_on, "i_hyd", n_l - 1))),
        "| sliding, bed | %.2f at i_hyd 1.251 | %s | %s | layers.csv: Sc |" % (
            p["sliding_at_1_251"], f3(at(k_rest, "Sc")), f3(at(k_on, "Sc"))),
        "| B_R, top -> bottom layer | %.0f %% -> %.0f %% at onset | %s -> %s %% | %s -> %s %% | layers.csv: B_R |" % (
            p["B_R_onset_top"], p["B_R_onset_bottom"], f3(at(k_rest, "B_R", 0), "%.1f"),
            f3(at(k_rest, "B_R", n_l - 1), "%.1f"), f3(at(k_on, "B_R", 0), "%.1f"), f3(at(k_on, "B_R", n_l - 1), "%.1f")),
        "| sigma'/sigma'0, top -> bottom layer | - | %s -> %s | %s -> %s | layers.csv: sigma_zz |" % (
            f3(ratios[k_rest][0] if k_rest is not None else None), f3(ratios[k_rest][-1] if k_rest is not None else None),
            f3(ratios[k_on][0] if k_on is not None else None), f3(ratios[k_on][-1] if k_on is not None else None)),
        "| K = (sigma'_xx + sigma'_yy) / (2 sigma'_zz), top -> bottom | below 1 | %s -> %s | %s -> %s | layers.csv: K |" % (
            f3(at(k_rest, "K", 0), "%.2f"), f3(at(k_rest, "K", n_l - 1), "%.2f"), f3(at(k_on, "K", 0), "%.2f"),
            f3(at(k_on, "K", n_l - 1), "%.2f")),
        "| Z at the hydrostatic state, top / bottom layer (any particle) | %.3f / %.3f | %s / %s | | layers.csv: Z |" % (
            p["Z_rest_top"], p["Z_rest_bottom"], f3(at(0, "Z", 0)), f3(at(0, "Z", n_l - 1))),
        "| Z at the hydrostatic state, top / bottom layer (same layer) | %.3f / %.3f | %s / %s | | layers.csv: Z_in_layer |" % (
            p["Z_rest_top"], p["Z_rest_bottom"], f3(at(0, "Z_in_layer", 0)), f3(at(0, "Z_in_layer", n_l - 1))),
        "| void ratio at the hydrostatic state, top / bottom layer | - | %s / %s | | layers.csv: e |" % (
            f3(at(0, "e", 0)), f3(at(0, "e", n_l - 1))),
        "| S^2 of the void ratios at the hydrostatic state | %.3g | %s (%s without the top layer) | | summary.json: bed |" % (
            p["S2"], f3(sm["bed"].get("S2_rest"), "%.3g"), f3(sm["bed"].get("S2_rest_below_top"), "%.3g")),
        "| Darcy K below i_T (%s discharge) | (tau 0.56 calibrated against Ergun) | %s mm/s = %s x Ergun | | summary.json: flow |" % (
            fl.get("discharge", "-"), f3(1e3 * fl["K_darcy"] if fl else None), f3(fl.get("K_ratio_ergun"))),
        "",
        "| stage | i_o | i_o / i_T | held [s] | q, fluid-weighted [mm/s] | q, throughput [mm/s] | grains' mean speed [m/s] "
        "| sigma'/sigma'0 bed | bottom layer |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for k, r in enumerate(rows):
        bed = at(k, "sigma_zz")
        lines.append("| %s | %.3f | %.3f | %.3f | %.3f | %s | %.2g | %s | %s |" % (
            r["stage"], i_o[k], i_o[k] / i_t, float(r["stage_time"]), 1e3 * float(r["q"]),
            f3(1e3 * num(r.get("q_throughput")) if num(r.get("q_throughput")) is not None else None), v[k],
            f3(bed / at(0, "sigma_zz") if bed is not None else None), f3(ratios[k][-1])))
    part = sm.get("partial")
    if part:
        stop = part.get("stopped")
        lines += ["", "%d of the run's %d stages completed (summary.json: partial); %s." % (
            part["completed"], part["stages"], "the run is still going" if not stop else
            "the coupler's guards stopped %s (i_o %.3f = %.3f i_T) %.4f s into it: %s" % (
                stop["stage"], stop["i_o"], stop["i_o"] / i_t, stop["t_stage"], stop["reason"]))]
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1:])
