# SPDX-License-Identifier: MIT
"""`fluidise export` read back with VTK's own XML readers (Debian python3-vtk9), no YADE.

Three snapshots of a 4 x 4 x 5 simple-cubic stack of touching grains (written through the compiled
module's write_snapshot, the path YADE uses): two with the lattice fields of a real Coupler
(fields=True), one without a fluid. References and tolerances are stated at each check; values
that are copied (positions, ids, float32 fields) must come back exactly.

Run: PYTHONPATH=<build>/python FLUIDISE_CLI=<build>/bin/fluidise /usr/bin/python3 export_roundtrip.py
"""
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from fluidise import _fluidise, views

R = 0.5e-3                      # grain radius [m]
NX, NY, NZ = 4, 4, 5            # grains per axis
BOX = ((0.0, 0.0, 0.0), (NX * 2 * R, NY * 2 * R, NZ * 2 * R + 1e-3))
DX = 0.25e-3                    # lattice spacing [m]: 16 x 16 x 24 cells


def stack(time, step, squeeze, tensile_every=0):
    """Touching grains on a simple cubic lattice, one contact per neighbour pair and one floor
    contact per bottom grain; the normal force of the pair (a, b) grows with depth and with a, scaled
    by ``squeeze``, the tangential force is 40 % of mu f_n on every third contact. With
    ``tensile_every`` = k, every k-th particle pair carries a tensile force (no longer a contact of
    the analysis: broken against a reference where it was compressive)."""
    ids, pos = [], []
    for k in range(NZ):
        for j in range(NY):
            for i in range(NX):
                ids.append(len(ids) + 100)
                pos.append(((2 * i + 1) * R, (2 * j + 1) * R, (2 * k + 1) * R))
    pos = np.array(pos)
    rows = []
    index = {(round(p[0] / R), round(p[1] / R), round(p[2] / R)): n for n, p in enumerate(pos)}
    for (a, p) in enumerate(pos):
        key = (round(p[0] / R), round(p[1] / R), round(p[2] / R))
        for d in ((2, 0, 0), (0, 2, 0), (0, 0, 2)):
            b = index.get((key[0] + d[0], key[1] + d[1], key[2] + d[2]))
            if b is None:
                continue
            n = np.array(d, dtype=float) / 2.0
            fn = squeeze * (1.0 + 0.1 * a) * (NZ * 2 * R - p[2]) / R   # [N]
            pairs = sum(1 for r in rows if r[1] >= 0)
            if tensile_every and pairs % tensile_every == 0:
                fn = -fn
            t = np.array([n[1], n[2], n[0]])                            # perpendicular to n
            ft = 0.4 * 0.3 * fn * t if len(rows) % 3 == 0 else np.zeros(3)
            rows.append((ids[a], ids[b], p + R * n, n, -fn * n, ft, 0.3))
        if p[2] < 1.5 * R:   # floor contact: normal towards the wall (-z), force on the grain +z
            rows.append((ids[a], -1, p - (0, 0, R), np.array([0.0, 0.0, -1.0]), np.array([0.0, 0.0, 2.0 * squeeze]),
                         np.zeros(3), 0.3))
    m = len(rows)
    return dict(time=time, step=step, gravity=(0.0, 0.0, -9.81), box_min=BOX[0], box_max=BOX[1], periodic=(0, 0, 0),
                id=np.array(ids, dtype=np.int64), position=pos, radius=np.full(len(ids), R),
                velocity=np.outer(np.arange(len(ids)), (1e-4, -2e-4, 3e-4)),
                angular_velocity=np.outer(np.arange(len(ids)), (0.5, 0.25, -0.125)),
                mass=np.full(len(ids), 2650 * 4 / 3 * np.pi * R ** 3),
                id1=np.array([r[0] for r in rows], dtype=np.int64), id2=np.array([r[1] for r in rows], dtype=np.int64),
                point=np.array([r[2] for r in rows]).reshape(m, 3), normal=np.array([r[3] for r in rows]).reshape(m, 3),
                force_normal=np.array([r[4] for r in rows]).reshape(m, 3),
                force_tangential=np.array([r[5] for r in rows]).reshape(m, 3),
                friction=np.array([r[6] for r in rows]))


def coupler_for(arrays):
    """A real PSM lattice over the box with the grains mapped and a few steps of seepage."""
    p = _fluidise.CouplerParams()
    p.box_min, p.box_max, p.dx = BOX[0], BOX[1], DX
    p.boundary = ("walls", "walls", "periodic")
    p.gravity = (0.0, 0.0, 0.0)
    p.threads = 1
    c = _fluidise.Coupler(p)
    c.set_seepage(200.0, 0.0, BOX[1][2])
    z = np.zeros_like(arrays["position"])
    c.step(arrays["position"], z, z, arrays["radius"], lbm_steps=3)
    return c


def read(reader_cls, path):
    r = reader_cls()
    r.SetFileName(str(path))
    r.Update()
    assert r.GetErrorCode() == 0, path
    return r.GetOutput()


def arrays_of(data):
    return {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}


def check_particles(path, s):
    g = read(vtk.vtkXMLUnstructuredGridReader, path)
    n = len(s["id"])
    assert g.GetNumberOfPoints() == n and g.GetNumberOfCells() == n, (g.GetNumberOfPoints(), n)
    assert {g.GetCellType(i) for i in range(n)} == {vtk.VTK_VERTEX}
    pd = arrays_of(g.GetPointData())
    # copied values: exact
    assert np.array_equal(vtk_to_numpy(g.GetPoints().GetData()), s["position"])
    assert np.array_equal(pd["id"], s["id"])
    assert np.array_equal(pd["radius"], s["radius"])
    assert np.array_equal(pd["velocity"], s["velocity"])
    assert np.array_equal(pd["angular_velocity"], s["angular_velocity"])
    # n_c by the analysis's rule (compressive particle-particle contacts), counted here independently
    fn = -np.einsum("ij,ij->i", s["force_normal"], s["normal"])
    kept = (s["id2"] >= 0) & (fn > 0)
    nc = np.zeros(n, dtype=int)
    row = {i: k for k, i in enumerate(s["id"])}
    for a, b in zip(s["id1"][kept], s["id2"][kept]):
        nc[row[a]] += 1
        nc[row[b]] += 1
    assert np.array_equal(pd["coordination_number"], nc)
    assert np.array_equal(pd["stable"], (nc >= 4).astype(np.uint8))
    return pd


def check_contacts(path, s):
    g = read(vtk.vtkXMLUnstructuredGridReader, path)
    m = len(s["id1"])
    assert g.GetNumberOfCells() == m and g.GetNumberOfPoints() == 2 * m, (g.GetNumberOfCells(), m)
    assert {g.GetCellType(i) for i in range(m)} == {vtk.VTK_LINE}
    cd = arrays_of(g.GetCellData())
    assert np.array_equal(cd["id1"], s["id1"]) and np.array_equal(cd["id2"], s["id2"])
    # f_n = -F_n . n: one dot product of the stored doubles; tolerance 1e-15 relative (unit normals)
    fn = -np.einsum("ij,ij->i", s["force_normal"], s["normal"])
    assert np.allclose(cd["normal_force"], fn, rtol=1e-15, atol=0)
    assert np.allclose(cd["tangential_force"], np.linalg.norm(s["force_tangential"], axis=1), rtol=1e-15, atol=0)
    # Si = |f_t| / (mu f_n) = 0.4 on every third counted contact (tolerance: round-off of the quotient),
    # 0 otherwise; NaN on the rows the analysis does not count (walls, tensile pairs)
    wall = s["id2"] < 0
    kept = ~wall & (fn > 0)
    assert np.array_equal(cd["wall"], wall.astype(np.uint8))
    assert np.array_equal(cd["network"], kept.astype(np.uint8))
    assert np.all(np.isnan(cd["sliding_index"][~kept]))
    si = cd["sliding_index"][kept]
    assert np.all((np.abs(si - 0.4) < 1e-12) | (si == 0)), si
    assert (si > 0).any()
    assert not cd["sliding"].any()
    # every line starts at the centre of id1 and ends at id2's centre or at the wall contact point
    pts = vtk_to_numpy(g.GetPoints().GetData()).reshape(m, 2, 3)
    row = {i: k for k, i in enumerate(s["id"])}
    start = s["position"][[row[i] for i in s["id1"]]]
    end = np.where(wall[:, None], s["point"], s["position"][[row.get(i, 0) for i in s["id2"]]])
    assert np.array_equal(pts[:, 0], start)
    # the end point is x1 + (x2 - x1) (minimum image): one rounding of a ~5e-3 m sum, < 2e-18 m
    assert np.allclose(pts[:, 1], end, rtol=0, atol=2e-18)
    return cd


def check_fluid(path, snap_path, coupler):
    im = read(vtk.vtkXMLImageDataReader, path)
    f = _fluidise.read_snapshot(snap_path)["fluid"]["field"]
    nx, ny, nz = f["size"]
    assert tuple(coupler.grid_size) == (nx, ny, nz)
    assert im.GetDimensions() == (nx, ny, nz)
    # spacing and origin exactly as stored (printed with 17 digits); origin = box_min + dx/2
    assert im.GetSpacing() == (DX, DX, DX), im.GetSpacing()
    assert np.allclose(im.GetOrigin(), np.array(BOX[0]) + DX / 2, rtol=0, atol=1e-18)
    b = im.GetBounds()  # cell centres: [box_min + dx/2, box_max - dx/2] to round-off (1e-15 m)
    for a in range(3):
        assert abs(b[2 * a] - (BOX[0][a] + DX / 2)) < 1e-15 and abs(b[2 * a + 1] - (BOX[1][a] - DX / 2)) < 1e-15, b
    pd = arrays_of(im.GetPointData())
    # VTK's x-fastest points against the snapshot's (nx, ny, nz) arrays: exact float32
    p = pd["pressure"].reshape(nz, ny, nx).transpose(2, 1, 0)
    assert np.array_equal(p, f["pressure"])
    u = pd["velocity"].reshape(nz, ny, nx, 3).transpose(2, 1, 0, 3)
    assert np.array_equal(u, f["velocity"])
    eps = pd["solid_fraction"].reshape(nz, ny, nx).transpose(2, 1, 0)
    assert np.array_equal(eps, coupler.fluid_field()["solid_fraction"])
    # solid volume = the grains' volume to the PSM mapping accuracy (docs/design.md, "Lattice Boltzmann with partially saturated cells": < 1e-3)
    vol = eps.sum(dtype=np.float64) * DX ** 3
    assert abs(vol / (NX * NY * NZ * 4 / 3 * np.pi * R ** 3) - 1) < 1e-3, vol
    # the seepage's mean gradient is in the excess pressure: the bottom exceeds the top
    assert p[:, :, 0].mean() > p[:, :, -1].mean()


def main():
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        stages = [stack(0.0, 0, 1.0), stack(0.25, 1000, 0.8), stack(0.5, 2000, 0.5, tensile_every=5)]
        couplers = [coupler_for(stages[0]), coupler_for(stages[1]), None]
        names = [tmp / "stage0.h5", tmp / "stage1.h5", tmp / "stage2.h5"]
        for a, c, n in zip(stages, couplers, names):
            _fluidise.write_snapshot(str(n), a, "synthetic", c, c is not None)
        out = tmp / "vtk"
        res = views.export(names, out, layers=5, reference=names[0])

        # the .pvd lists every file once, at its snapshot's time, and nothing else
        pvd = ET.parse(res["series"]).getroot()
        assert pvd.get("type") == "Collection"
        listed = [(float(d.get("timestep")), d.get("file")) for d in pvd.iter("DataSet")]
        expected = [(0.0, "stage0_particles.vtu"), (0.0, "stage0_contacts.vtu"), (0.0, "stage0_fluid.vti"),
                    (0.25, "stage1_particles.vtu"), (0.25, "stage1_contacts.vtu"), (0.25, "stage1_fluid.vti"),
                    (0.5, "stage2_particles.vtu"), (0.5, "stage2_contacts.vtu")]
        assert listed == expected, listed
        assert sorted(os.listdir(out)) == sorted([f for _, f in expected] + ["series.pvd"]), os.listdir(out)

        for k, (a, v) in enumerate(zip(stages, res["snapshots"])):
            pd = check_particles(v["particles"], a)
            check_contacts(v["contacts"], a)
            # broken contacts (B_R's rule): the reference's (stage 0) contacts of a grain whose pair is
            # no longer a compressive contact, counted here from the two snapshots' arrays
            ref = stages[0]
            now = {(i, j) for i, j, f in zip(a["id1"], a["id2"], -np.einsum("ij,ij->i", a["force_normal"], a["normal"]))
                   if j >= 0 and f > 0}
            broken = np.zeros(len(a["id"]), dtype=int)
            row = {i: r for r, i in enumerate(a["id"])}
            for i, j in zip(ref["id1"], ref["id2"]):
                if j >= 0 and (i, j) not in now and (j, i) not in now:
                    broken[row[i]] += 1
                    broken[row[j]] += 1
            assert np.array_equal(pd["broken_contacts"], broken), k
            assert (broken.sum() > 0) == (k == 2), k   # only the last stage loses contacts
            # layers: 5 slabs of the reference's bed (floor 0, top max z + r): one per grain row
            rowz = np.round(a["position"][:, 2] / (2 * R) - 0.5).astype(int)
            assert np.array_equal(pd["layer"], NZ - rowz), pd["layer"]
        check_fluid(res["snapshots"][0]["fluid"], str(names[0]), couplers[0])
        check_fluid(res["snapshots"][1]["fluid"], str(names[1]), couplers[1])
        assert res["snapshots"][2]["fluid"] is None   # no /fluid/field: particles and contacts only

        # strong contacts: f_n above the bed's mean over incidences (walls excluded), computed here
        a = stages[0]
        fn = -np.einsum("ij,ij->i", a["force_normal"], a["normal"])
        pp = a["id2"] >= 0
        cd = check_contacts(res["snapshots"][0]["contacts"], a)
        assert np.array_equal(cd["strong"], (pp & (fn > fn[pp].mean())).astype(np.uint8))

        # the force-chain picture: every counted contact drawn, on a fixed scale
        png = tmp / "chains.png"
        st = views.render_force_chains(res["snapshots"][0]["contacts"], res["snapshots"][0]["particles"], png,
                                       title="rest", fn_max=fn.max())
        assert st["contacts"] == int(pp.sum()) and st["particles"] == len(a["id"]), st
        assert st["fn_max"] == fn.max()
        import matplotlib.image
        img = matplotlib.image.imread(str(png))
        assert 300 < img.shape[1] <= 900 and img.shape[0] > 300, img.shape   # ~5 in wide at 150 dpi, cropped
        slab = views.render_force_chains(res["snapshots"][0]["contacts"], res["snapshots"][0]["particles"],
                                         tmp / "slab.png", depth=1.5)
        # a slab 1.5 d deep around the middle (y = 2 mm) holds the two middle rows of grains (y = 1.5,
        # 2.5 mm) and the contacts whose midpoint (the contact point) lies within 0.75 mm of it: those in
        # the two rows and between them (y = 1.5, 2.0, 2.5 mm; the next ones are 0.25 mm outside)
        assert slab["particles"] == 2 * NX * NZ, slab
        assert slab["contacts"] == int((pp & (np.abs(a["point"][:, 1] - 2e-3) <= 0.75e-3)).sum()), slab

        # a truncated snapshot: named error, exit status 1, and no file at all
        cut = tmp / "cut.h5"
        data = names[1].read_bytes()
        cut.write_bytes(data[: len(data) // 2])
        bad = tmp / "bad"
        try:
            views.export([names[0], cut], bad)
            raise AssertionError("no error for a truncated snapshot")
        except views.ExportError as e:
            assert e.returncode == 1 and "cut.h5" in str(e), (e.returncode, str(e))
        assert not bad.exists()
        # into an existing folder: its files stay as they were
        before = sorted(os.listdir(out))
        try:
            views.export([cut], out)
            raise AssertionError("no error for a truncated snapshot")
        except views.ExportError as e:
            assert e.returncode == 1
        assert sorted(os.listdir(out)) == before
    print("export round trip: OK")


if __name__ == "__main__":
    sys.exit(main())
