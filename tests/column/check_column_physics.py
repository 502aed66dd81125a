# SPDX-License-Identifier: MIT
"""Physics of a small fluidisation column (scripts/fluidisation_column.py --preset test), from its outputs.

usage: /usr/bin/python3 tests/column/check_column_physics.py RUN_DIR

The test preset is a 600-grain column, 5 d_max wide, with frictionless lateral walls (no silo effect, so
the reference is Terzaghi's one-dimensional balance) and E = 0.3 MPa (stresses < 40 Pa: overlaps < 0.5 %
of the radius); stages at 0.5, 0.75, 0.9, 1.0 and 1.5 x Terzaghi's i_cr of the sample. Exits non-zero
listing every failed check.
"""
import csv
import json
import os
import sys

run = sys.argv[1]
with open(os.path.join(run, "series.json")) as f:
    series = json.load(f)
with open(os.path.join(run, "summary.json")) as f:
    summary = json.load(f)
with open(os.path.join(run, "stages.csv")) as f:
    rows = list(csv.DictReader(f))

i_cr = summary["i_cr_terzaghi"]
snaps = series["snapshots"]
n_l = len(snaps[0]["layers"])
bottom = [n_l - 2, n_l - 1]  # the two bottom layers of five (layer 1 is the top)
failures = []


def check(ok, what):
    print("%s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def stage_at(fraction):
    """Index of the stage whose target i_o is fraction x i_cr."""
    for k, r in enumerate(rows):
        if abs(float(r["i_o_target"]) - fraction * i_cr) < 1e-6 * i_cr:
            return k
    raise SystemExit("no stage at %.2f i_cr in %s" % (fraction, run))


def szz(k, l):
    return snaps[k]["layers"][l]["sigma"]["zz"]


top0 = float(rows[0]["bed_top"])

# Below critical (i_o = 0.5 i_cr). Reference: Terzaghi, sigma'(i) = sigma'0 (1 - i/i_cr) at every depth.
# Tolerance 0.15 (the issue's): wall contacts, grain-scale stress fluctuations of a 600-grain column.
k = stage_at(0.5)
for l in bottom:
    r = szz(k, l) / szz(0, l)
    check(abs(r - 0.5) <= 0.15, "0.5 i_cr: layer %d sigma'zz/sigma'zz0 = %.3f within 0.5 +/- 0.15" % (l + 1, r))
    check(snaps[k]["layers"][l]["R"] > 1, "0.5 i_cr: layer %d R = %.3f > 1" % (l + 1, snaps[k]["layers"][l]["R"]))
check(snaps[k]["bed"]["R"] > 1, "0.5 i_cr: bed R = %.3f > 1" % snaps[k]["bed"]["R"])
dh = abs(float(rows[k]["bed_top"]) - top0) / top0
check(dh < 0.01, "0.5 i_cr: bed height change %.2f %% < 1 %%" % (100 * dh))

# Above critical (i_o = 1.5 i_cr): the bed lifts off / fluidises. References: sigma' of the bottom layer
# below 5 % of hydrostatic (the issue's threshold); R < 1 (Haq et al.'s instability criterion) in the
# two bottom layers; B_R above its value at 0.5 i_cr; the bed top rises by more than 5 % (a static bed
# moves < 1 %, above). The stress test is on the bottom layer only: at a constant head loss above the
# bed's buoyant weight, a bed between frictionless walls lifts as a plug until the top sieve stops it,
# and the plug is then compressed from above by the excess seepage force of the grains below each depth
# (stress growing upwards from ~0 at the plug's bottom), so the second layer keeps part of its stress
# (measured: 19 % at 1.5 i_cr) although R < 1 and B_R ~23 % there.
k2 = stage_at(1.5)
r = szz(k2, n_l - 1) / szz(0, n_l - 1)
check(r < 0.05, "1.5 i_cr: bottom layer sigma'zz/sigma'zz0 = %.4f < 0.05" % r)
for l in bottom:
    R = snaps[k2]["layers"][l]["R"]
    check(R is not None and R < 1, "1.5 i_cr: layer %d R = %s < 1" % (l + 1, R))
    b1, b2 = snaps[k]["layers"][l]["B_R"], snaps[k2]["layers"][l]["B_R"]
    check(b2 > b1, "1.5 i_cr: layer %d B_R %.1f %% > %.1f %% at 0.5 i_cr" % (l + 1, b2, b1))
rise = (float(rows[k2]["bed_top"]) - top0) / top0
check(rise > 0.05, "1.5 i_cr: bed top rose by %.1f %% > 5 %%" % (100 * rise))

# Onset: the zero of the bed's sigma'/sigma'0 line against i_o before failure, within 15 % of Terzaghi's
# (Gs - 1)(1 - n) for this sample's porosity (the tolerance).
m = summary["i_cr_measured"]
check(m is not None and abs(m - i_cr) / i_cr < 0.15,
      "onset i_cr = %s vs Terzaghi %.4f (within 15 %%)" % (None if m is None else "%.4f" % m, i_cr))

# The figures and the summary exist (the main job's deliverables).
for name in ("ihyd_vs_stress", "micro_vs_stress", "Z_distribution", "Si_histogram_bottom",
             "R_vs_gradient_and_stress", "flow_curve"):
    path = os.path.join(run, "figures", name + ".png")
    check(os.path.getsize(path) > 10000 if os.path.exists(path) else False, "figure %s.png written" % name)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all column physics checks passed")
