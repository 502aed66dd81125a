# SPDX-License-Identifier: MIT
"""ParaView views of snapshots without ParaView: ``fluidise export``'s files and force-chain pictures.

Needs no YADE and no display: :func:`export` writes the files ``fluidise export`` writes, in this process
(the same C++ code, through the module ``fluidise._analysis``); :func:`read_vtu` reads them with VTK's
own reader (Debian ``python3-vtk9``);
:func:`render_force_chains` draws the contact network with matplotlib's Agg backend.

The exported arrays and their meaning are documented in ``docs/views.md`` and
``analysis/export/SnapshotViews.hpp``: contacts carry ``normal_force`` (f_n, compression positive),
``network`` (1 for the contacts the analysis counts), ``sliding``, ``strong``; grains carry ``radius``,
``coordination_number``, ``stable``, ``layer`` and, against a reference, ``broken_contacts``.
"""
import os
import shutil
import sys
from pathlib import Path

import numpy as np


class ExportError(RuntimeError):
    """``fluidise export`` failed; ``returncode`` is its exit status (1 bad input, 2 bad usage) and
    the message is its stderr (it names the file at fault)."""

    def __init__(self, message, returncode):
        super().__init__(message)
        self.returncode = returncode


def cli_path():
    """The ``fluidise`` executable: $FLUIDISE_CLI, else ``bin/fluidise`` next to this package in a build
    tree (``<build>/python/fluidise``) or an install (``<prefix>/lib/pythonX.Y/dist-packages/fluidise``),
    else ``<repo>/build/bin/fluidise`` from the source tree, else ``fluidise`` on PATH."""
    env = os.environ.get("FLUIDISE_CLI")
    if env:
        return env
    here = Path(__file__).resolve().parent
    for candidate in (here.parents[1] / "bin" / "fluidise", here.parents[3] / "bin" / "fluidise",
                      here.parents[2] / "build" / "bin" / "fluidise"):
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    found = shutil.which("fluidise")
    if found:
        return found
    raise ExportError("fluidise executable not found: set FLUIDISE_CLI or build it (cmake --build build)", 2)


def export(snapshots, outdir, layers=None, reference=None, exclude_bottom=None, axis=None, z_range=None,
           slide_tol=None, cli=None):
    """``fluidise export SNAPSHOT... -o OUTDIR`` with the layer options of ``fluidise analyse``, in this
    process (analysis::exportSeries, the code behind the command). ``cli`` is not used (kept for callers
    that pass the command-line tool's path).

    Returns a dict: ``series`` (the .pvd path) and ``snapshots``, one dict per input with the paths
    ``particles``, ``contacts`` and ``fluid`` (None when the snapshot has no /fluid/field).
    Raises :class:`ExportError` (nothing is written then): returncode 1 for bad input (the message names
    the file), 2 for bad options, as the command's exit status.
    """
    from . import _analysis
    snapshots = [os.fspath(s) for s in ([snapshots] if isinstance(snapshots, (str, os.PathLike)) else snapshots)]
    axes = {"x": 0, "y": 1, "z": 2, None: 2}
    if axis not in axes:
        raise ExportError("--axis: '%s' is not x, y or z" % axis, 2)
    lo, hi = (None, None) if z_range is None else (float(z_range[0]), float(z_range[1]))
    try:
        res = _analysis.export_series(snapshots, os.fspath(outdir), 10 if layers is None else int(layers), axes[axis],
                                      lo, hi, 0.0 if exclude_bottom is None else float(exclude_bottom),
                                      1e-3 if slide_tol is None else float(slide_tol),
                                      None if reference is None else os.fspath(reference))
    except (_analysis.SeriesError, _analysis.SnapshotError, _analysis.OutputError) as e:
        raise ExportError(str(e), 1) from None
    except ValueError as e:
        raise ExportError(str(e), 2) from None
    for m in res["messages"]:
        if m.startswith("warning:"):
            sys.stderr.write("fluidise export: %s\n" % m)
    return dict(series=res["series"], snapshots=res["snapshots"])


def _vtk_arrays(data):
    from vtk.util.numpy_support import vtk_to_numpy
    return {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}


def read_vtu(path):
    """A .vtu as NumPy arrays, read with VTK's vtkXMLUnstructuredGridReader: ``points`` (n,3),
    ``connectivity``, ``offsets``, ``types``, ``point_data`` and ``cell_data`` (dicts by array name).
    Raises ValueError when VTK cannot read the file."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    if not Path(path).is_file():
        raise ValueError("%s: no such file" % path)
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(str(path))
    r.Update()
    g = r.GetOutput()
    if r.GetErrorCode() != 0 or g is None:
        raise ValueError("%s: VTK cannot read it as an UnstructuredGrid" % path)
    n = g.GetNumberOfPoints()
    pts = vtk_to_numpy(g.GetPoints().GetData()).reshape(n, 3) if n else np.zeros((0, 3))
    cells = g.GetCells()
    return dict(points=pts,
                connectivity=vtk_to_numpy(cells.GetConnectivityArray()) if g.GetNumberOfCells() else np.zeros(0, int),
                offsets=vtk_to_numpy(cells.GetOffsetsArray())[1:] if g.GetNumberOfCells() else np.zeros(0, int),
                types=np.array([g.GetCellType(i) for i in range(g.GetNumberOfCells())], dtype=np.uint8),
                point_data=_vtk_arrays(g.GetPointData()), cell_data=_vtk_arrays(g.GetCellData()))


def render_force_chains(contacts_vtu, particles_vtu=None, png="force_chains.png", title=None, view_axis=1,
                        depth=None, fn_max=None, max_width=3.0, cmap="inferno_r", figsize=None, dpi=150):
    """Render the contact network of an exported snapshot to ``png`` (no display needed).

    Each contact the analysis counts (``network`` = 1: particle-particle, compressive) is a line
    between the two centres, projected along ``view_axis`` (0 x, 1 y, 2 z; default: looking along y,
    z up), coloured by f_n and as wide as ``max_width * f_n / fn_max`` points (at least 0.15). Grains,
    when ``particles_vtu`` is given, are light grey discs of their radius. ``depth``: keep only a slab of
    that many mean grain diameters around the middle of the sample along ``view_axis`` (None: all).
    ``fn_max`` [N] fixes the colour and width scale, so several states (rest, onset, after onset) can be
    compared on the same scale; default: the largest f_n drawn. ``figsize`` (inches): default 5 wide
    and as tall as the sample's aspect needs (3 to 12).

    Returns a dict: ``contacts`` (lines drawn), ``fn_max`` (the scale used), ``fn_mean`` (of the lines
    drawn), ``particles`` (discs drawn) and ``png``.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import EllipseCollection, LineCollection
    from matplotlib.figure import Figure
    from matplotlib import colors, cm

    c = read_vtu(contacts_vtu)
    pts = c["points"].reshape(-1, 2, 3)
    fn = np.asarray(c["cell_data"]["normal_force"], dtype=float)
    keep = np.asarray(c["cell_data"]["network"]) == 1
    p = read_vtu(particles_vtu) if particles_vtu is not None else None
    if view_axis not in (0, 1, 2):
        raise ValueError("render_force_chains: view_axis must be 0, 1 or 2")
    h, v = {0: (1, 2), 1: (0, 2), 2: (0, 1)}[view_axis]  # the picture's horizontal and vertical axes
    if depth is not None:
        if p is None or len(p["points"]) == 0:
            raise ValueError("render_force_chains: depth needs the particles (their mean diameter)")
        d_mean = 2.0 * float(np.mean(p["point_data"]["radius"]))
        x = p["points"][:, view_axis]
        centre = 0.5 * (x.min() + x.max())
        half = 0.5 * depth * d_mean
        mid = 0.5 * (pts[:, 0, view_axis] + pts[:, 1, view_axis])
        keep &= np.abs(mid - centre) <= half
    segs = pts[keep][:, :, [h, v]]
    f = fn[keep]
    scale = float(fn_max) if fn_max is not None else (float(f.max()) if len(f) else 1.0)
    if not scale > 0:
        scale = 1.0

    extent = [segs.reshape(-1, 2)] if len(segs) else []
    if p is not None and len(p["points"]):
        r = np.asarray(p["point_data"]["radius"])[:, None]
        extent += [p["points"][:, [h, v]] - r, p["points"][:, [h, v]] + r]
    lo, hi = (np.vstack(extent).min(axis=0), np.vstack(extent).max(axis=0)) if extent else (np.zeros(2), np.ones(2))
    if figsize is None:
        aspect = (hi[1] - lo[1]) / (hi[0] - lo[0]) if hi[0] > lo[0] else 1.0
        figsize = (5.0, float(np.clip(4.0 * aspect + 1.0, 3.0, 12.0)))
    fig = Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(111)
    ndisc = 0
    if p is not None and len(p["points"]):
        sel = np.ones(len(p["points"]), dtype=bool)
        if depth is not None:
            sel = np.abs(p["points"][:, view_axis] - centre) <= half
        xy = p["points"][sel][:, [h, v]]
        dia = 2.0 * np.asarray(p["point_data"]["radius"], dtype=float)[sel]
        ax.add_collection(EllipseCollection(dia, dia, np.zeros_like(dia), units="xy", offsets=xy,
                                            offset_transform=ax.transData, facecolors="0.85", edgecolors="none",
                                            alpha=0.45))
        ndisc = int(sel.sum())
    norm = colors.Normalize(vmin=0.0, vmax=scale)
    order = np.argsort(f)  # strong chains drawn last, on top
    lines = LineCollection(segs[order], linewidths=np.maximum(0.15, max_width * f[order] / scale),
                           cmap=cmap, norm=norm, capstyle="round")
    lines.set_array(f[order])
    ax.add_collection(lines)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    names = "xyz"
    ax.set_xlabel("%s [m]" % names[h])
    ax.set_ylabel("%s [m]" % names[v])
    if title:
        ax.set_title(title)
    fig.colorbar(cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, label="normal force $f_n$ [N]", shrink=0.8)
    fig.savefig(str(png), bbox_inches="tight")
    return dict(contacts=int(len(f)), fn_max=scale, fn_mean=float(f.mean()) if len(f) else float("nan"),
                particles=ndisc, png=str(png))
