# SPDX-License-Identifier: MIT
"""fluidise.analysis from Debian's python3, against known answers:

- the six-grain hand network of tests/analysis/Fixtures.hpp, built here from NumPy arrays and read from
  tests/data/snapshot/hand_network_v1.h5 (written by the snapshot writer before the reader's fast path):
  Z = 7/3, Ms = 1/3, Sc = 3/7 and R = 5/12 in both layers and the bed, counted by hand in
  HandNetworkTest.cpp; ratios of small integers, so equal to 4 ulp;
- the real LIGGGHTS packing of the liggghts_small fixture: the bed's Z equals the mean of LIGGGHTS's own
  compute contact/atom (1e-12 absolute, as in LiggghtsCrossCheckTest.cpp), and every row and key of
  analyse() equals `fluidise analyse --format json` on the converted snapshot. The equality is exact, not
  to a tolerance: both run the same C++ objects and print the same doubles with the shortest round-trip
  representation, which Python's float() reads back bit for bit;
- the report's analyse_series writes series.json and layers.csv byte for byte as the CLI does;
- bad arrays raise ValueError naming the argument (shape, NaN, negative radius, ids out of range);
- the worked example of analysis/README.md runs on that packing and draws its plot;
- two snapshots of a real YADE column (the frictionless test column at rest and at its second stage, with
  /fluid, written by the column's own writer before the reader's fast path: tests/data/snapshot/column_*)
  give the CLI's document (with B_R, i_hyd and the onset) and the report's files, exactly.
usage: python_api.py LIGGGHTS_DIR FLUIDISE_EXE DATA_DIR README
"""
import json
import os
import subprocess
import sys
import tempfile
import warnings

import numpy as np

import fluidise.analysis as fa
from fluidise import column_report

LIGGGHTS, EXE, DATA, README = sys.argv[1:5]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def ulp_equal(a, b, ulps=4):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return bool(np.all(np.abs(a - b) <= ulps * np.spacing(np.maximum(np.abs(a), np.abs(b)))))


def hand_network_arrays():
    """Fixtures.hpp makeHandNetwork: six unit spheres (r = 0.5) in two rows, ids 10..15, mu = 0.5."""
    pos = np.array([[0.5 + k % 3, 0.5, 0.5 if k < 3 else 1.5] for k in range(6)])
    rows = [(0, 1, 1.0, 1.0), (1, 2, 2.0, 0.12), (1, 4, 3.0, 0.33), (3, 4, 1.0, 0.9995), (4, 5, 4.0, 0.0),
            (0, 3, -1.0, 0.0), (0, 4, 0.0, 0.0), (1, 3, 2.0, 1.0), (4, 2, 1.0, 0.0)]
    pairs, fn, ft, pts = [], [], [], []
    for a, b, f, si in rows:
        d = pos[b] - pos[a]
        n = d / np.linalg.norm(d)
        pairs.append((10 + a, 10 + b))
        fn.append(f)                        # compressive magnitude: the force on the first is -f n
        ft.append((0.0, si * 0.5 * abs(f), 0.0))
        pts.append((pos[a][0] + 0.5 * n[0], pos[a][1], pos[a][2] + 0.5 * n[2]))
    return dict(position=pos, radius=np.full(6, 0.5), id=np.arange(10, 16), pairs=np.array(pairs),
                force_normal=np.array(fn), force_tangential=np.array(ft), point=np.array(pts), friction=0.5,
                wall_particle=[12], wall_point=[[2.5, 0.5, 0.0]], wall_force_normal=[5.0],
                box=(0, 3, 0, 1, 0, 2))


def hand_network():
    """Known answers: counted by hand in tests/analysis/HandNetworkTest.cpp."""
    made = fa.from_arrays(**hand_network_arrays())
    old = fa.read(os.path.join(DATA, "hand_network_v1.h5"))
    for name, s in (("arrays", made), ("v1 file", old)):
        net = fa.ContactNetwork(s)
        check(net.num_contacts == 7 and net.num_wall_contacts == 1, name + ": 7 kept contacts, 1 wall")
        check(list(net.counts) == [1, 4, 2, 2, 4, 1], name + ": n_c = 1,4,2,2,4,1")
        layers = fa.Layers(2).compute(s)
        check(list(layers.layer_of) == [2, 2, 2, 1, 1, 1], name + ": bottom row layer 2")
        z = fa.CoordinationNumber().compute(net, layers)
        ms = fa.StableFraction().compute(net, layers)
        si = fa.SlidingIndex().compute(net, layers)
        r = fa.ConstraintRatio().compute(net, layers, z, si)
        for k, v in (("Z", 7 / 3), ("N_c", 3.5), ("Z50", 2.0)):
            check(ulp_equal(z.layers[k], [v, v]), "%s: layer %s = %r, got %r" % (name, k, v, z.layers[k]))
        check(ulp_equal(z.bed["Z"], 7 / 3) and z.bed["N_c"] == 7.0, name + ": bed Z 7/3, N_c 7")
        check(ulp_equal(ms.Ms, [1 / 3, 1 / 3]) and ulp_equal(ms.bed["Ms"], 1 / 3), name + ": Ms = 1/3")
        check(ulp_equal(si.Sc, [3 / 7, 3 / 7]) and ulp_equal(si.bed["Sc"], 3 / 7), name + ": Sc = 3/7")
        check(ulp_equal(r.R, [5 / 12, 5 / 12]) and ulp_equal(r.bed["R"], 5 / 12), name + ": R = 5/12, got %r" % r.R)
        check(int(si.sliding.sum()) == 3, name + ": three sliding contacts (c0, c3, c8)")
        # the one call gives the same numbers as the compute objects
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", fa.AnalysisWarning)  # 1 m slabs of 1 m grains: the REV warning
            row = fa.analyse(s, layers=2)
        check(ulp_equal([l["R"] for l in row["layers"]], [5 / 12, 5 / 12]) and ulp_equal(row["bed"]["Z"], 7 / 3),
              name + ": analyse() R = 5/12, Z = 7/3")
    # the arrays and the old file are the same packing: every metric identical
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fa.AnalysisWarning)
        a, b = fa.analyse(made, layers=2, name="x"), fa.analyse(old, layers=2, name="x")
    check(a == b, "hand network: arrays and the v1 file analyse identically")
    # reading results before compute is an AttributeError
    try:
        fa.CoordinationNumber().Z
        check(False, "Z before compute() must raise")
    except AttributeError:
        pass


def bad_arrays():
    good = hand_network_arrays()

    def expect(change, needle):
        args = dict(good)
        args.update(change)
        try:
            fa.from_arrays(**args)
            check(False, "no error for %s" % needle)
        except ValueError as e:
            check(needle in str(e), "message %r should contain %r" % (str(e), needle))

    expect(dict(position=np.zeros((6, 2))), "position: shape (6,2), expected (N,3)")
    expect(dict(radius=np.full(5, 0.5)), "radius: shape (5,), expected (6,)")
    p = good["position"].copy()
    p[3, 2] = np.nan
    expect(dict(position=p), "position[3]: non-finite value")
    r = good["radius"].copy()
    r[4] = -0.5
    expect(dict(radius=r), "radius[4]: must be finite and positive, is -0.5")
    q = good["pairs"].copy()
    q[2, 1] = 99
    expect(dict(pairs=q), "pairs[2, 1]: id 99 names no particle")
    expect(dict(pairs=good["pairs"][:, :1]), "pairs: shape (9,1), expected (M,2)")
    f = good["force_normal"].copy()
    f[1] = np.inf
    expect(dict(force_normal=f), "force_normal[1]: non-finite value")
    expect(dict(force_tangential=np.zeros((9, 2))), "force_tangential: shape (9,2), expected (9,3)")
    expect(dict(friction=np.full(9, -0.1)), "friction[0]: must be finite and >= 0")
    expect(dict(id=np.array([10, 11, 12, 13, 14, 10])), "id[5]: duplicate particle id 10 (also at row 0)")
    expect(dict(wall_particle=[7]), "wall_particle[0]: id 7 names no particle")
    try:
        fa.read(os.path.join(DATA, "no_such_file.h5"))
        check(False, "no error for a missing file")
    except fa.SnapshotError as e:
        check("no_such_file.h5" in str(e), "a missing file is named: %s" % e)


def run_cli(*args, cwd):
    r = subprocess.run([EXE, *args], cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("fluidise %s failed: %s" % (" ".join(args), r.stderr))
    return r.stdout


def liggghts_packing(tmp):
    dumps = [os.path.join(LIGGGHTS, f) for f in ("atoms.dump", "pairs.dump", "walls.dump")]
    stl = os.path.join(LIGGGHTS, "walls.stl")
    run_cli("convert", "liggghts", *dumps, "-o", "small.h5", "--friction", "0.3", "--walls-stl", stl, cwd=tmp)
    small = os.path.join(tmp, "small.h5")
    cli = json.loads(run_cli("analyse", small, "--layers", "4", "--format", "json", cwd=tmp))
    row = fa.analyse(small, layers=4)
    check(row == cli["snapshots"][0], "analyse(path) equals the CLI's JSON row (every key, every layer)")
    check(len(row["layers"]) == 4 and all("R" in l and "Z" in l and "e" in l for l in row["layers"]),
          "four layers with Z, R, e")
    # the dumps straight into Python: the same importer, the same rows
    snap = fa.from_liggghts(*dumps, friction=0.3, walls_stl=stl)
    direct = fa.analyse(snap, layers=4, name=small)
    check(direct == cli["snapshots"][0], "analyse(from_liggghts(...)) equals the CLI's JSON row")
    # known answer from LIGGGHTS itself: mean of compute contact/atom (c_cn) = bed Z
    with open(dumps[0]) as f:
        lines = f.read().splitlines()
    head = [k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][-1]
    cols = lines[head].split()[2:]
    cn = np.array([float(l.split()[cols.index("c_cn")]) for l in lines[head + 1:] if l.strip()])
    check(abs(row["bed"]["Z"] - cn.mean()) <= 1e-12, "bed Z %r = mean c_cn %r" % (row["bed"]["Z"], cn.mean()))
    # the dict of arrays fluidise.snapshot.read_snapshot (and, inside YADE, gather) gives: its wall rows
    # (id2 = -1) become wall contacts, the kept contacts keep their order, so the sums are the same
    from fluidise import snapshot as fsnap
    check(fa.analyse(fsnap.read_snapshot(small), layers=4, name=small) == cli["snapshots"][0],
          "analyse(read_snapshot dict) equals the CLI's JSON row")
    # the compute objects give the row's numbers (the same C++ objects: exactly)
    net = fa.ContactNetwork(snap)
    layers = fa.Layers(4).compute(snap)
    z = fa.CoordinationNumber().compute(net, layers)
    si = fa.SlidingIndex().compute(net, layers)
    r = fa.ConstraintRatio().compute(net, layers, z, si)
    st = fa.Stress().compute(net, layers)
    e = fa.VoidRatio().compute(snap, layers)
    check(list(z.Z) == [l["Z"] for l in row["layers"]] and list(r.R) == [l["R"] for l in row["layers"]],
          "compute objects: Z and R per layer equal the row's")
    check(list(e.e) == [l["e"] for l in row["layers"]] and e.S2 == row["bed"]["S2"], "void ratio and S2")
    check(list(st.sigma[:, 2, 2]) == [l["sigma"]["zz"] for l in row["layers"]], "sigma_zz per layer")
    check(z.d50 == row["bed"]["d50"], "d50")
    check(np.array_equal(net.counts[np.asarray(layers.layer_of) == 1].mean(), row["layers"][0]["Z"]),
          "per-grain n_c averages to the top layer's Z")
    # a series with a reference and the onset analysis, in full
    copy = os.path.join(tmp, "again.h5")
    snap.write(copy)
    args = [small, copy, "--reference", small, "--layers", "4", "--critical", "--metrics", "z,ms,si,r,br,stress,void"]
    cli2 = json.loads(run_cli("analyse", *args, cwd=tmp))
    api2 = fa.analyse_series([small, copy], reference=small, layers=4, critical=True,
                             metrics=["z", "ms", "si", "r", "br", "stress", "void"])
    check(api2 == cli2, "analyse_series(reference, critical, metrics) equals the CLI's document")
    check(api2["snapshots"][1]["bed"]["B_R"] == 0.0, "B_R of a copy of the reference is 0")
    # the report: series.json and layers.csv byte for byte as the two CLI runs it replaced wrote them
    out = os.path.join(tmp, "report")
    column_report.analyse_series(None, [small, copy], dict(layers=4, boundary=0.0), out)
    base = ["analyse", small, copy, "--reference", small, "--layers", "4", "--exclude-bottom", "0.0"]
    run_cli(*base, "--critical", "-o", "cli_series.json", cwd=tmp)
    run_cli(*base, "--format", "csv", "-o", "cli_layers.csv", cwd=tmp)
    for mine, theirs in (("series.json", "cli_series.json"), ("layers.csv", "cli_layers.csv")):
        with open(os.path.join(out, mine), "rb") as f, open(os.path.join(tmp, theirs), "rb") as g:
            check(f.read() == g.read(), "report %s is byte for byte the CLI's" % mine)


def readme_example(tmp):
    """The python block after the "example: liggghts" marker of analysis/README.md, run in a folder holding
    the fixture's dumps: it must draw layers.png and print the bed's Z, R and e."""
    import contextlib
    import io
    import shutil
    with open(README) as f:
        text = f.read()
    start = text.index("```python", text.index("<!-- example: liggghts")) + len("```python")
    code = text[start:text.index("```", start)]
    check(len(code.strip().splitlines()) <= 20, "the README example stays short")
    work = os.path.join(tmp, "example")
    os.makedirs(work)
    for f in ("atoms.dump", "pairs.dump", "walls.dump", "walls.stl"):
        shutil.copy(os.path.join(LIGGGHTS, f), work)
    here = os.getcwd()
    out = io.StringIO()
    try:
        os.chdir(work)
        with warnings.catch_warnings(), contextlib.redirect_stdout(out):
            warnings.simplefilter("ignore", fa.AnalysisWarning)
            exec(compile(code, "analysis/README.md example", "exec"), {})
    finally:
        os.chdir(here)
    check(os.path.getsize(os.path.join(work, "layers.png")) > 10000, "the example draws layers.png")
    check(out.getvalue().startswith("bed: Z = "), "the example prints the bed: %r" % out.getvalue())


def yade_column(tmp):
    files = [os.path.join(DATA, "column_00_hydrostatic.h5"), os.path.join(DATA, "column_02_stage2.h5")]
    cli = json.loads(run_cli("analyse", *files, "--reference", files[0], "--layers", "3", "--exclude-bottom",
                             "0.001", "--critical", cwd=tmp))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fa.AnalysisWarning)
        api = fa.analyse_series(files, reference=files[0], layers=3, exclude_bottom=0.001, critical=True)
    check(api == cli, "column: analyse_series equals the CLI's document")
    stage = api["snapshots"][1]
    check(all(l["i_hyd"] is not None and l["B_R"] is not None for l in stage["layers"]),
          "column: the stage has i_hyd (from /fluid) and B_R (against the rest state)")
    out = os.path.join(tmp, "column_report")
    column_report.analyse_series(None, files, dict(layers=3, boundary=0.001), out)
    base = ["analyse", *files, "--reference", files[0], "--layers", "3", "--exclude-bottom", "0.001"]
    run_cli(*base, "--critical", "-o", "col_series.json", cwd=tmp)
    run_cli(*base, "--format", "csv", "-o", "col_layers.csv", cwd=tmp)
    for mine, theirs in (("series.json", "col_series.json"), ("layers.csv", "col_layers.csv")):
        with open(os.path.join(out, mine), "rb") as f, open(os.path.join(tmp, theirs), "rb") as g:
            check(f.read() == g.read(), "column report %s is byte for byte the CLI's" % mine)


def main():
    global LIGGGHTS
    hand_network()
    bad_arrays()
    with tempfile.TemporaryDirectory() as tmp:
        # the fixture's files, copied once: a concurrent run of the fixture rewrites them in place
        import shutil
        copy = os.path.join(tmp, "liggghts-small")
        os.makedirs(copy)
        for f in ("atoms.dump", "pairs.dump", "walls.dump", "walls.stl"):
            shutil.copy(os.path.join(LIGGGHTS, f), copy)
        LIGGGHTS = copy
        liggghts_packing(tmp)
        readme_example(tmp)
        yade_column(tmp)
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("fluidise.analysis: OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
