# SPDX-License-Identifier: MIT
"""A column started from a packing (--packing SNAPSHOT): the unbroken test run's hydrostatic snapshot
re-used as the sample. Reference: that run. The same grains must come back (count, sizes) and, settled
again in the same column, the same porosity within 0.01 (re-settling from rest only compacts the bed
slightly: measured 0.0018).

usage: /usr/bin/python3 tests/column/check_from_packing.py UNBROKEN_DIR FROM_PACKING_DIR
"""
import json
import os
import sys

with open(os.path.join(sys.argv[1], "checkpoint", "meta.json")) as f:
    ref = json.load(f)
with open(os.path.join(sys.argv[2], "checkpoint", "meta.json")) as f:
    got = json.load(f)
bad = []
if len(got["ids"]) != len(ref["ids"]):
    bad.append("%d grains instead of %d" % (len(got["ids"]), len(ref["ids"])))
d_ref = [x for x, _ in ref["params"]["psd_mm"]]
d_got = [x for x, _ in got["params"]["psd_mm"]]
if abs(d_got[0] - d_ref[0]) > 0.01 * d_ref[0] or abs(d_got[-1] - d_ref[-1]) > 0.01 * d_ref[-1]:
    bad.append("size range %.4g-%.4g mm instead of %.4g-%.4g mm" % (d_got[0], d_got[-1], d_ref[0], d_ref[-1]))
dn = abs(got["porosity"] - ref["porosity"])
print("porosity %.4f vs %.4f (|diff| %.4f, tolerance 0.01); %d grains" % (got["porosity"], ref["porosity"], dn,
                                                                         len(got["ids"])))
if not dn <= 0.01:
    bad.append("porosity differs by %.4f" % dn)
if bad:
    raise SystemExit("column from a packing: " + "; ".join(bad))
