# SPDX-License-Identifier: MIT
"""Tables and figures of the moving-grain drag study: ten Cate et al. (2002) settling sphere and Richardson &
Zaki (1954) hindered settling, per fluid-solid setting.

usage: /usr/bin/python3 studies/drag/moving/moving_report.py [RESULTS] [DOCS]
       (RESULTS = results/drag/moving, DOCS = docs/drag)

Reads RESULTS/ten_cate_*/settling_table.csv (studies/drag/moving/settling_sphere.py --setting ...) and
RESULTS/hindered/hindered_runs.csv (studies/drag/moving/hindered_settling.py) and writes
DOCS/moving_ten_cate.csv, DOCS/moving_ten_cate.png (error of the maximum settling velocity against ten
Cate's measurement in the 100 mm box, vs cells per d), DOCS/moving_hindered.csv and DOCS/moving_hindered.png
(U/u_t against 1 - c, log-log, with the Richardson-Zaki line n = 4.8 and each setting's fitted n).
Hindered settling, per setting and drive (hindered_settling.py --drive body|seepage): U = <U_p> - j, the
grains' velocity relative to the lattice's total volume flux j (the throughput); u_t from the single-sphere
run, (1 - c1) K U_1 (body) or K U_1 (seepage) with c1 = V / L^3 and Hasimoto's K; U_RZ, the velocity under
the mixture's buoyancy, is (1 - c) U (body) or U (seepage); n is the least-squares slope of log(U_RZ / u_t)
against log(1 - c) through the origin. Also given: the slope with a free intercept, n without the (1 - c)
factor, and n of U_q = <U_p> - (c <U_p> + q) with q the fluid-weighted superficial velocity
(discharge_velocity).
Settings are written COLLISION:TAU:OPERATOR:WEIGHTING:SHIFT[:OVERD] by the run scripts (radius r + (SHIFT + OVERD
/ d) dx; OVERD is 0 for a five-field setting and for tables without the column); the figures label them in
full, e.g. "D: bgk 0.56 nt gap -0.0298+0.6907/d", the letter being that of the ten_cate_<letter> folder.
"""
import csv
import glob
import math
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

N_RZ = 4.8  # Richardson & Zaki exponent at low Re [-]


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def overd(r):
    """radius_shift_over_d of a row (0 where the column is missing or empty)."""
    v = r.get("radius_shift_over_d")
    return float(v) if v not in (None, "") else 0.0


def label(r, letters=None):
    """The full setting of a row: 'bgk 0.56 nt gap -0.0298+0.6907/d' (no '/d' term when OVERD = 0)."""
    a = overd(r)
    text = "%s %g %s %s %g%s" % (r["collision"], float(r["tau"]), r["solid_operator"], r["weighting"],
                                 float(r["radius_shift"]), "%+g/d" % a if a else "")
    letter = (letters or {}).get(r["setting"])
    return "%s: %s" % (letter, text) if letter else text


def letters_of(res):
    """setting string -> letter of its ten_cate_<letter> folder."""
    out = {}
    for p in sorted(glob.glob(os.path.join(res, "ten_cate_*", "settling_table.csv"))):
        letter = os.path.basename(os.path.dirname(p))[len("ten_cate_"):]
        for r in read(p):
            out.setdefault(r["setting"], letter)
    return out


def hasimoto_K(c):
    return 1.0 / (1 - 1.7601 * c ** (1.0 / 3.0) + c - 1.5593 * c ** 2)


def ten_cate(res, docs):
    rows = []
    for p in sorted(glob.glob(os.path.join(res, "ten_cate_*", "settling_table.csv"))):
        rows += read(p)
    if not rows:
        return
    letters = letters_of(res)
    for r in rows:
        r["radius_shift_over_d"] = "%g" % overd(r)
    keys = ["setting", "collision", "tau", "solid_operator", "weighting", "radius_shift", "radius_shift_over_d",
            "case", "cells",
            "w_max", "w_max_exp", "error", "re", "max_mach", "lbm_steps", "wall", "status"]
    fmt = dict(w_max="%.5f", re="%.2f", max_mach="%.3f", wall="%.1f")
    with open(os.path.join(docs, "moving_ten_cate.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["setting", "collision", "tau", "solid_operator", "weighting", "radius_shift_dx",
                    "radius_shift_over_d_dx", "case",
                    "cells_per_d", "w_max_m_per_s", "w_max_exp_m_per_s", "error_pct", "Re", "max_Mach",
                    "lbm_steps", "wall_s", "status"])
        for r in rows:
            w.writerow(["%+.2f" % (100 * float(r[k])) if k == "error" else fmt[k] % float(r[k]) if k in fmt else r[k]
                        for k in keys])
    settings = sorted({r["setting"] for r in rows}, key=lambda s: [r["setting"] for r in rows].index(s))
    cases = sorted({r["case"] for r in rows})
    fig, axes = plt.subplots(1, len(settings), figsize=(4.0 * len(settings), 3.6), squeeze=False, sharey=True)
    for k, s in enumerate(settings):
        ax = axes[0][k]
        for case in cases:
            sel = sorted([r for r in rows if r["setting"] == s and r["case"] == case and r["status"] == "ok"],
                         key=lambda r: int(r["cells"]))
            if sel:
                ax.plot([int(r["cells"]) for r in sel], [100 * float(r["error"]) for r in sel], "o-",
                        label="%s (Re %.0f)" % (case, float(sel[0]["re"])))
        ax.axhline(0, color="k", lw=0.8)
        ax.set_title(label(next(r for r in rows if r["setting"] == s), letters), fontsize=9)
        ax.set_xlabel("cells per diameter")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("error of max settling velocity [%]")
    axes[0][0].legend(fontsize=7)
    res_cells = sorted({int(r["cells"]) for r in rows})
    print("ten Cate error of w_max [%%] (%s)" % ", ".join("%d cells/d" % n for n in res_cells))
    for s in settings:
        cells = []
        for case in cases:
            for n in res_cells:
                sel = [r for r in rows if r["setting"] == s and r["case"] == case and int(r["cells"]) == n]
                cells.append("%s/%d %s" % (case, n, "%+.1f" % (100 * float(sel[-1]["error"])) if sel and
                                           sel[-1]["status"] == "ok" else "-" if not sel else sel[-1]["status"][:7]))
        print("  %s: %s" % (label(next(r for r in rows if r["setting"] == s), letters), ", ".join(cells)))
    fig.suptitle("ten Cate et al. (2002) sphere in the 100 mm box", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "moving_ten_cate.png"), dpi=110)
    plt.close(fig)


def hindered(res, docs):
    path = os.path.join(res, "hindered", "hindered_runs.csv")
    if not os.path.exists(path):
        return
    rows = read(path)
    letters = letters_of(res)
    latest = {}
    for r in rows:  # the last run of a (setting, drive, c) counts; "key" is "setting drive"
        r["key"] = "%s %s" % (r["setting"], r["drive"])
        latest[(r["key"], float(r["c_target"]))] = r
    keys = []
    for r in rows:
        if r["key"] not in keys:
            keys.append(r["key"])
    out, singles, fits = [], {}, {}
    for key in keys:
        single = latest.get((key, 0.0))
        if single is None or not single.get("Uj"):
            continue
        c1 = float(single["c"])
        body = single["drive"] == "body"
        K = hasimoto_K(c1)
        f1 = (1 - c1) if body else 1.0
        u_t = f1 * K * float(single["Uj"])       # primary: U_j = <U_p> - j
        u_t_q = f1 * K * float(single["U"])      # check: U = <U_p> - (c <U_p> + q), q from discharge_velocity
        singles[key] = dict(r=single, u_t=u_t, u_t_q=u_t_q, K=K)
        sel = sorted([r for (kk, c), r in latest.items() if kk == key and c > 0 and r.get("Uj")],
                     key=lambda r: float(r["c"]))
        for r in sel:
            c = float(r["c"])
            f = (1 - c) if body else 1.0
            Uj, Uq, Up = float(r["Uj"]), float(r["U"]), float(r["Up"])
            out.append(dict(key=key, r=r, c=c, U=Uj, u_t=u_t, U_ut=Uj / u_t, URZ=f * Uj / u_t, rz=(1 - c) ** N_RZ,
                            Re=float(r["Re"]) * Uj / Up if Up else float("nan"), Uq=Uq, URZq=f * Uq / u_t_q))
        pts = [o for o in out if o["key"] == key]
        if len(pts) >= 2:
            x = np.log([1 - o["c"] for o in pts])
            fit0 = lambda y: float((x * y).sum() / (x * x).sum())  # noqa: E731  (through the origin)
            y = np.log([o["URZ"] for o in pts])
            A = np.vstack([x, np.ones_like(x)]).T
            (n1, b1), *_ = np.linalg.lstsq(A, y, rcond=None)
            yq = np.array([o["URZq"] for o in pts])
            fits[key] = dict(n=fit0(y), n_free=float(n1), intercept=float(b1),
                             n_raw=fit0(np.log([o["U_ut"] for o in pts])),
                             n_q=fit0(np.log(yq)) if (yq > 0).all() else float("nan"))
    if not out:
        return
    head = ["setting", "drive", "collision", "tau", "solid_operator", "weighting", "radius_shift_dx",
            "radius_shift_over_d_dx", "c", "N",
            "U_m_per_s", "u_t_m_per_s", "U_over_u_t", "U_RZ_over_u_t", "(1-c)^4.8", "Re", "lbm_steps",
            "window_lbm_steps", "spread", "drift", "wall_s", "U_q_m_per_s", "U_q_RZ_over_u_t_q", "drift_U_q",
            "momentum_over_grains", "max_Mach", "n_fit", "n_fit_free_intercept", "n_fit_without_1-c",
            "n_fit_U_q"]
    with open(os.path.join(docs, "moving_hindered.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(head)
        for o in out:
            r, ft = o["r"], fits.get(o["key"], {})
            w.writerow([r["setting"], r["drive"], r["collision"], r["tau"], r["solid_operator"], r["weighting"],
                        r["radius_shift"], "%g" % overd(r), "%.4f" % o["c"], r["N"], "%.5g" % o["U"], "%.5g" % o["u_t"],
                        "%.4f" % o["U_ut"], "%.4f" % o["URZ"], "%.4f" % o["rz"], "%.4f" % o["Re"], r["lbm_steps"],
                        r["window"], "%.4f" % float(r["Uj_spread"]), "%+.4f" % float(r["Uj_drift"]),
                        "%.0f" % float(r["wall_s"]), "%.5g" % o["Uq"], "%.4f" % o["URZq"],
                        "%+.4f" % float(r["U_drift"]), "%+.3f" % float(r["momentum_rel"]),
                        "%.2g" % float(r["max_mach"]), "%.3f" % ft.get("n", np.nan),
                        "%.3f" % ft.get("n_free", np.nan), "%.3f" % ft.get("n_raw", np.nan),
                        "%.3f" % ft.get("n_q", np.nan)])
        for key, sg in singles.items():  # the isolated-sphere runs that give u_t
            r = sg["r"]
            w.writerow([r["setting"], r["drive"], r["collision"], r["tau"], r["solid_operator"], r["weighting"],
                        r["radius_shift"], "%g" % overd(r), "%.4f" % float(r["c"]), r["N"], "%.5g" % float(r["Uj"]),
                        "%.5g" % sg["u_t"], "", "", "", "%.4f" % float(r["Re"]), r["lbm_steps"], r["window"],
                        "%.4f" % float(r["Uj_spread"]), "%+.4f" % float(r["Uj_drift"]), "%.0f" % float(r["wall_s"]),
                        "%.5g" % float(r["U"]), "", "%+.4f" % float(r["U_drift"]), "", "%.2g" % float(r["max_mach"]),
                        "", "", "", ""])
    fig, axes = plt.subplots(1, 2, figsize=(10.5, 4.4), sharey=True)
    xx = np.linspace(0.45, 1.0, 50)
    for ax, drive in zip(axes, ("seepage", "body")):
        ax.plot(xx, xx ** N_RZ, "k-", lw=1, label="Richardson-Zaki n = 4.8")
        for key in keys:
            pts = [o for o in out if o["key"] == key]
            if not pts or pts[0]["r"]["drive"] != drive:
                continue
            ft = fits.get(key)
            text = label(pts[0]["r"], letters) + (": n = %.2f (free intercept: %.2f)" % (ft["n"], ft["n_free"])
                                                   if ft else "")
            line, = ax.plot([1 - o["c"] for o in pts], [o["URZ"] for o in pts], "o", label=text)
            if ft:
                ax.plot(xx, xx ** ft["n"], "--", color=line.get_color(), lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("1 - c")
        ax.set_title("drive: %s%s" % (drive, " (U_RZ = U)" if drive == "seepage" else " (U_RZ = (1 - c) U)"),
                     fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("U_RZ / u_t")
    fig.suptitle("hindered settling, d = 5 cells, periodic 8 d box, U = <U_p> - j", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(docs, "moving_hindered.png"), dpi=110)
    plt.close(fig)
    for key, ft in fits.items():
        r0 = next(o["r"] for o in out if o["key"] == key)
        print("%s, %s: n = %.3f (free intercept %.3f, intercept %+.3f; without (1 - c): %.3f; U_q: %.3f)"
              % (label(r0, letters), r0["drive"], ft["n"], ft["n_free"], ft["intercept"], ft["n_raw"], ft["n_q"]))


def main():
    res = sys.argv[1] if len(sys.argv) > 1 else "results/drag/moving"
    docs = sys.argv[2] if len(sys.argv) > 2 else "docs/drag"
    os.makedirs(docs, exist_ok=True)
    ten_cate(res, docs)
    hindered(res, docs)


main()
