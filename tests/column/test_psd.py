# SPDX-License-Identifier: MIT
"""Sieve-curve input of the column (fluidise.psd): values, and errors that name the file and line."""
import math
import os
import sys
import tempfile

from fluidise.psd import PsdError, SieveCurve


def write(text):
    fd, path = tempfile.mkstemp(suffix=".csv")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    return path


failures = []


def check(ok, what):
    print("%s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


# A header line, comments, comma or blank separators; sizes in mm -> m.
c = SieveCurve.read(write("size_mm, percent_finer\n# a comment\n0.30, 0\n0.36 50\n0.45,100\n"))
check(abs(c.d_min - 0.30e-3) < 1e-18 and abs(c.d_max - 0.45e-3) < 1e-18, "d_min, d_max in metres")
# Reference: linear in log(size) between sieve points; d50 is exactly the 50 % point here (1e-15).
check(abs(c.d_at(50) - 0.36e-3) < 1e-15, "d50 on a sieve point")
check(abs(c.d_at(25) - math.sqrt(0.30e-3 * 0.36e-3)) < 1e-15, "d25 = geometric mean of 0.30 and 0.36 mm")
# The mean volume lies between the volumes of the smallest and the largest grain.
v = c.mean_volume()
check(math.pi / 6 * 0.30e-3 ** 3 < v < math.pi / 6 * 0.45e-3 ** 3, "mean grain volume within the curve")

for text, needle in (("0.3, 0\n0.2, 100\n", "point 2"),        # sizes not increasing (second point)
                     ("0.3, 0\n0.4, abc\n", ":2:"),            # not a number on line 2
                     ("0.3, 0\n0.4, 90\n", "100"),             # does not end at 100 %
                     ("0.3, 0, 7\n0.4, 100\n", ":1:")):        # three columns on line 1
    path = write(text)
    try:
        SieveCurve.read(path)
        check(False, "bad curve %r rejected" % text)
    except PsdError as e:
        check(path in str(e), "error names the file: %s" % e)
        check(needle in str(e), "error names the line or point (%s): %s" % (needle, e))

sys.exit(1 if failures else 0)
