# SPDX-License-Identifier: MIT
"""The micromechanics of a granular bed, layer by layer, from Python: compute objects over the C++
analysis library (the same code as ``fluidise analyse``), NumPy arrays in and out, SI units.

Inputs: a :class:`Snapshot`, read from a fluidise HDF5 snapshot (:func:`read`), imported from LIGGGHTS
dumps (:func:`from_liggghts`), built from NumPy arrays (:func:`from_arrays`) or gathered from a YADE
scene (:func:`from_yade`). Then, as in freud, each compute object is built with its parameters,
``compute(...)`` fills it and returns it, and the results are attributes::

    import fluidise.analysis as fa
    snap = fa.read("stage3.h5")
    net = fa.ContactNetwork(snap)                       # particle-particle, compressive contacts
    layers = fa.Layers(10).compute(snap)                # slab 1 at the top
    z = fa.CoordinationNumber().compute(net, layers)
    z.Z, z.bed["Z"], net.counts                         # per layer (n_L,), whole bed, per grain (N,)

For the whole table in one call, :func:`analyse` gives the rows and keys of ``fluidise analyse``'s
JSON (``result["layers"]``, ``result["bed"]``) and :func:`analyse_series` the document of a series
(reference, ``critical`` onset). The conventions (layers numbered 1 at the top, contacts counted, the
metrics' definitions, units) are those of ``fluidise analyse``: analysis/README.md and docs/design.md,
"Metric conventions". Per-layer results are arrays over layers 1..n_L (index 0 = layer 1, the top);
``bed`` holds the whole-bed values. Arrays that view C++ storage (positions, ``layer_of``, ``si``, the
network's CSR arrays) are read-only and keep their owner alive.

Errors: bad arrays raise ValueError naming the argument and row (``radius[3]: must be finite and
positive, is -0.001``); unreadable or invalid files raise :class:`SnapshotError` (a ValueError) naming
the file and dataset; reading a result before ``compute`` raises AttributeError.
"""
import json
import os
import warnings

import numpy as np

from . import _analysis as _a

__all__ = ["Snapshot", "SnapshotError", "LiggghtsError", "AnalysisWarning", "read", "from_arrays", "from_liggghts",
           "from_yade", "from_dict", "ContactNetwork", "Layers", "CoordinationNumber", "StableFraction",
           "SlidingIndex", "ConstraintRatio", "BrokenContacts", "Stress", "VoidRatio", "HydraulicGradient",
           "analyse", "analyse_series", "LIFT_OFF_SIGMA_RATIO"]

#: A bed has lifted off its floor when its bottom layer's sigma'_zz / sigma'_zz0 is below this (the onset's
#: failure test, analysis/CriticalOnset.hpp).
LIFT_OFF_SIGMA_RATIO = _a.LIFT_OFF_SIGMA_RATIO

Snapshot = _a.Snapshot
Snapshot.__doc__ = """One snapshot in memory (schema v1, SI units), as the C++ library holds it.

Read-only NumPy views (no copy): particles ``id`` (N,), ``position`` (N,3) [m], ``radius`` (N,) [m],
``velocity`` (N,3) [m/s], ``angular_velocity`` (N,3) [rad/s]; ``mass`` (N,) [kg] (a computed copy);
contact rows (walls included) ``id1``, ``id2`` (M,) (id2 = -1 for a wall), ``point`` (M,3) [m], ``normal``
(M,3) (unit, from 1 to 2), ``force_normal``, ``force_tangential`` (M,3) [N] (the force ON id1),
``friction`` (M,); ``fluid_z``, ``fluid_pressure`` (K,) [m, Pa] or None. Also ``time`` [s], ``step``,
``source``, ``domain`` (``box_min``, ``box_max`` [m], ``gravity`` [m/s^2], ``periodic``), ``has_fluid``,
``num_particles``, ``num_contacts``; ``write(path)`` writes it as an HDF5 snapshot (atomically)."""

SnapshotError = _a.SnapshotError
LiggghtsError = _a.ImportError  # a LIGGGHTS dump that cannot be imported ("FILE:LINE: what"); a ValueError


class AnalysisWarning(UserWarning):
    """A note or warning of the analysis (a metric left out for lack of input, a slab thinner than the
    REV rule's 2 d_max): the text ``fluidise analyse`` prints on stderr."""


_AXES = {"x": 0, "y": 1, "z": 2, 0: 0, 1: 1, 2: 2}


def _axis(axis):
    try:
        return _AXES[axis]
    except (KeyError, TypeError):
        raise ValueError("axis: %r is not x, y or z" % (axis,)) from None


def read(path):
    """Read and validate a fluidise HDF5 snapshot (schema v1). Raises SnapshotError naming the file and
    the dataset at fault."""
    return Snapshot.read(os.fspath(path))


def from_arrays(position, radius, pairs=None, force_normal=None, friction=None, force_tangential=None, id=None,
                normal=None, point=None, velocity=None, angular_velocity=None, density=None, mass=None,
                wall_particle=None, wall_point=None, wall_force_normal=None, wall_force_tangential=None,
                box=None, periodic=(False, False, False), gravity=(0.0, 0.0, -9.81), time=0.0, source="arrays"):
    """A snapshot from NumPy arrays (SI units; copied once into the library's layout).

    Particles: ``position`` (N,3) [m], ``radius`` (N,) [m], optional ``id`` (N,) unique ids >= 0 (default
    0..N-1, the rows), ``velocity`` and ``angular_velocity`` (N,3) [m/s, rad/s], ``density`` (N,) or a
    scalar [kg/m^3] (default 2650; uniform density leaves every metric unchanged) or ``mass`` (N,) [kg].
    Contacts: ``pairs`` (M,2) the two particles' ids; ``force_normal`` (M,3) the normal force on the first
    particle [N] or (M,) the compressive magnitude f_n [N] (force on the first = -f_n n); ``friction`` (M,)
    or a scalar Coulomb mu; optional ``force_tangential`` (M,3) on the first particle [N] (default 0),
    ``normal`` (M,3) unit, first to second (default from the centres, minimum image on periodic axes),
    ``point`` (M,3) [m] (default (x1 r2 + x2 r1)/(r1 + r2), LIGGGHTS's contact point).
    Walls (excluded from every metric, as the analysis's conventions want): ``wall_particle`` (W,) ids,
    ``wall_point`` (W,3) [m], ``wall_force_normal`` (W,3) or (W,) [N], ``wall_force_tangential`` (W,3).
    ``box``: (x0, x1, y0, y1, z0, z1) the walls' inner faces [m] (default: the spheres' bounding box;
    required on periodic axes); ``periodic``: three flags; ``gravity`` [m/s^2]; ``time`` [s].

    Raises ValueError naming the argument and row: a wrong shape, a non-finite value, a radius <= 0,
    an id in ``pairs`` that names no particle, a duplicate id or contact, a non-unit normal.
    """
    def scalar_or_array(v):
        return None if v is None else np.atleast_1d(np.asarray(v, dtype=float))

    if pairs is not None:
        pairs = np.asarray(pairs)
        if pairs.size == 0:
            pairs = pairs.reshape(0, 2)
        if pairs.dtype.kind == "f":
            if not np.all(np.isfinite(pairs)) or np.any(pairs != np.round(pairs)):
                raise ValueError("pairs: particle ids must be integers")
            pairs = pairs.astype(np.int64)
    if id is not None:
        id = np.asarray(id)
        if id.dtype.kind == "f":
            if not np.all(np.isfinite(id)) or np.any(id != np.round(id)):
                raise ValueError("id: particle ids must be integers")
            id = id.astype(np.int64)
    if box is not None:
        box = tuple(float(b) for b in np.asarray(box, dtype=float).ravel())
        if len(box) != 6:
            raise ValueError("box: expected 6 values (x0, x1, y0, y1, z0, z1), got %d" % len(box))
    return Snapshot.from_arrays(position, radius, pairs, force_normal, scalar_or_array(friction), force_tangential,
                                id, normal, point, velocity, angular_velocity, scalar_or_array(density), mass,
                                wall_particle, wall_point, wall_force_normal, wall_force_tangential, box,
                                tuple(bool(p) for p in periodic), tuple(float(g) for g in gravity), float(time),
                                str(source))


def from_dict(d, source="yade"):
    """A snapshot from the dict of arrays of :func:`fluidise.snapshot.gather` (or
    :func:`fluidise.snapshot.read_snapshot`): its contact rows with ``id2 = -1`` become wall contacts."""
    id2 = np.asarray(d["id2"], dtype=np.int64)
    pp, wall = id2 >= 0, id2 < 0
    id1 = np.asarray(d["id1"], dtype=np.int64)
    pick = lambda key, mask: np.asarray(d[key], dtype=float).reshape(-1, 3)[mask]
    lo, hi = d["box_min"], d["box_max"]
    return from_arrays(d["position"], d["radius"], pairs=np.stack([id1[pp], id2[pp]], axis=1).reshape(-1, 2),
                       force_normal=pick("force_normal", pp), friction=np.asarray(d["friction"], dtype=float)[pp],
                       force_tangential=pick("force_tangential", pp), id=d["id"], normal=pick("normal", pp),
                       point=pick("point", pp), velocity=d.get("velocity"), angular_velocity=d.get("angular_velocity"),
                       mass=d.get("mass"), wall_particle=id1[wall] if wall.any() else None,
                       wall_point=pick("point", wall) if wall.any() else None,
                       wall_force_normal=pick("force_normal", wall) if wall.any() else None,
                       wall_force_tangential=pick("force_tangential", wall) if wall.any() else None,
                       box=(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]), periodic=d.get("periodic", (0, 0, 0)),
                       gravity=d.get("gravity", (0.0, 0.0, -9.81)), time=d.get("time", 0.0), source=source)


def from_yade(O, box=None):
    """A snapshot of the YADE scene ``O`` (inside YADE): every sphere and real interaction, gathered as
    :func:`fluidise.snapshot.gather` does (forces on id1, normals from id1 to id2, SI). ``box``: the
    walls' inner faces ((x0,y0,z0), (x1,y1,z1)) [m], required for a non-periodic scene."""
    from .snapshot import gather
    return from_dict(gather(O, box))


def from_liggghts(atoms, pairs, walls=None, friction=None, box=None, walls_stl=None, pair_columns="",
                  wall_columns="", timestep=0.0, density=2650.0, gravity=(0.0, 0.0, -9.81)):
    """A snapshot from LIGGGHTS 3.8 dumps, through the importer of ``fluidise convert liggghts``:
    ``atoms`` (dump custom with id x y z radius ...), ``pairs`` (dump local of compute pair/gran/local),
    optional ``walls`` (compute wall/gran/local). ``friction``: the Coulomb mu of every contact (not in the
    dumps; required). The box (the walls' inner faces [m]): ``box`` (x0, x1, y0, y1, z0, z1) or the
    bounding box of the ASCII STL ``walls_stl``. ``pair_columns``/``wall_columns``: the compute's keywords
    when they cannot be detected; ``timestep`` [s] gives the time; ``density`` [kg/m^3] when the atoms
    dump has neither mass nor density. Raises LiggghtsError (a ValueError) "FILE:LINE: what"."""
    if friction is None:
        raise ValueError("friction: required (LIGGGHTS does not dump the Coulomb coefficient)")
    return Snapshot.from_liggghts(os.fspath(atoms), os.fspath(pairs), os.fspath(walls) if walls else "",
                                  float(friction), None if box is None else tuple(float(b) for b in box),
                                  os.fspath(walls_stl) if walls_stl else "", pair_columns, wall_columns,
                                  float(timestep), float(density), tuple(float(g) for g in gravity))


def _snapshot_of(source):
    if isinstance(source, Snapshot):
        return source
    if isinstance(source, (str, os.PathLike)):
        return read(source)
    if isinstance(source, dict):
        return from_dict(source) if "id2" in source else from_arrays(**source)
    raise TypeError("source: expected a snapshot path, a fluidise.analysis.Snapshot or a dict of arrays, got %s"
                    % type(source).__name__)


class _Compute:
    """freud's pattern: parameters in the constructor, ``compute(...)`` returns self, results after it."""

    _results = ()

    def __init__(self):
        self._computed = False

    def _need(self):
        if not self._computed:
            raise AttributeError("%s: call compute() before reading its results" % type(self).__name__)

    def __getattr__(self, name):
        # per-layer results by key (arrays over layers 1..n_L); only after compute()
        if name.startswith("_") or name not in type(self)._results:
            raise AttributeError("%s has no attribute %r" % (type(self).__name__, name))
        self._need()
        return self._layers[name]

    def _store(self, groups, n):
        self._layers = {k: (v[:n] if not isinstance(v, list) else v[:n]) for k, v in groups.items()}
        self._bed = {k: (v[n] if not isinstance(v, list) else v[n]) for k, v in groups.items()}
        self._computed = True

    @property
    def bed(self):
        """The whole-bed values (the union of the slabs), a dict by the same keys as the per-layer arrays."""
        self._need()
        return dict(self._bed)

    @property
    def layers(self):
        """The per-layer results, a dict of arrays over layers 1..n_L (index 0 = layer 1, the top)."""
        self._need()
        return dict(self._layers)


class ContactNetwork:
    """The contacts the metrics count (particle-particle, compressive normal force f_n = -F_n . n > 0;
    wall and tensile contacts dropped), in CSR form per particle, built once per snapshot and shared by
    every metric. Read-only arrays: ``counts`` (N,) n_c per particle (snapshot order), ``offsets``
    (N+1,) and ``incident`` (2 N_c,) the CSR incidences, ``first``/``second`` (N_c,) particle rows of each
    kept contact, ``source`` (N_c,) its row in the snapshot's contacts, ``normal_force`` f_n and
    ``tangential_force`` |F_t| (N_c,) [N]; ``num_contacts`` N_c, ``num_wall_contacts``. Raises ValueError
    when a contact names an unknown particle."""

    def __init__(self, snapshot):
        self.snapshot = _snapshot_of(snapshot)
        self._net = _a.ContactNetwork(self.snapshot)

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self._net, name)


class Layers:
    """Horizontal slabs (analysis/README.md, "Layers"): the bed from the floor (``z_range[0]``, default the
    box's lower face) plus ``exclude_bottom`` [m] to the top (``z_range[1]``, default max(z + r)) split into
    ``layers`` equal slabs numbered 1 at the top; a particle belongs to the slab of its centre.

    After ``compute(snapshot, reference=None)`` (``reference``: a computed Layers whose bounds are reused,
    so slabs do not move as a bed expands): ``layer_of`` (N,) the layer of each particle (0: none),
    ``z_min``/``z_max`` (n_L,) the slab faces [m], ``sizes`` (n_L,) grains per slab, ``bounds`` (floor, lo,
    hi [m], area [m^2], height [m]), ``volume`` of a slab and ``bed_volume`` [m^3], ``num_layers``."""

    def __init__(self, layers=10, axis="z", z_range=None, exclude_bottom=0.0):
        self.num_layers = int(layers)
        self.axis = _axis(axis)
        floor, top = (None, None) if z_range is None else (z_range[0], z_range[1])
        self._bins = _a.LayerBinning(self.num_layers, self.axis, None if floor is None else float(floor),
                                     None if top is None else float(top), float(exclude_bottom))
        self._computed = False

    def compute(self, snapshot, reference=None):
        snapshot = _snapshot_of(snapshot)
        if reference is None:
            self._bins.compute(snapshot)
        else:
            reference._need()
            self._bins.compute(snapshot, reference._bins.bounds)
        self._snapshot = snapshot  # the binning refers to nothing else; kept for the user's convenience
        self._computed = True
        return self

    def _need(self):
        if not self._computed:
            raise AttributeError("Layers: call compute() before reading its results")

    @property
    def layer_of(self):
        self._need()
        return self._bins.layer_of

    @property
    def bounds(self):
        self._need()
        return self._bins.bounds

    @property
    def z_min(self):
        self._need()
        b = self._bins.bounds
        return np.array([b.z_min(l) for l in range(1, self.num_layers + 1)])

    @property
    def z_max(self):
        self._need()
        b = self._bins.bounds
        return np.array([b.z_max(l) for l in range(1, self.num_layers + 1)])

    @property
    def sizes(self):
        self._need()
        return np.array([self._bins.size(l) for l in range(1, self.num_layers + 1)], dtype=np.int64)

    @property
    def volume(self):
        self._need()
        return self._bins.volume

    @property
    def bed_volume(self):
        self._need()
        return self._bins.bed_volume


def _net(network):
    return network._net if isinstance(network, ContactNetwork) else network


class CoordinationNumber(_Compute):
    """Z = sum of n_c over a layer's particles / N_p (n_c counts contacts with any particle); per layer
    ``Z``, ``N_c`` (half the incidences), ``N_p``, ``Z_d50``/``Z_d85`` (grains with d >= d50 / d85),
    ``Z50`` (median n_c), ``Z_in_layer`` (contacts within the layer only), ``Z_cdf`` (list of arrays:
    fraction with n_c <= k); ``d50``, ``d85`` [m] the sample's mass-based sizes; ``bed``; NaN for an
    empty layer. Per grain n_c: ContactNetwork.counts. Haq et al. (2023); analysis/CoordinationNumber.hpp."""

    _results = ("Z", "N_c", "N_p", "Z_d50", "Z_d85", "Z50", "Z_in_layer", "Z_cdf")

    def __init__(self):
        super().__init__()
        self._cpp = _a.CoordinationNumber()

    def compute(self, network, layers):
        layers._need()
        self._cpp.compute(_net(network), layers._bins)
        self._store(self._cpp.groups(layers.num_layers), layers.num_layers)
        return self

    @property
    def d50(self):
        self._need()
        return self._cpp.d50

    @property
    def d85(self):
        self._need()
        return self._cpp.d85


class StableFraction(_Compute):
    """Ms = (layer grains with n_c >= ``min_contacts``, default 4) / N_p; per layer ``Ms`` and ``stable``
    (counts), ``bed``; per grain ``is_stable`` (N,) bool. Haq et al. (2023)."""

    _results = ("Ms", "stable")

    def __init__(self, min_contacts=4):
        super().__init__()
        self._cpp = _a.StableFraction(int(min_contacts))

    def compute(self, network, layers):
        layers._need()
        self._cpp.compute(_net(network), layers._bins)
        self._store(self._cpp.groups(layers.num_layers), layers.num_layers)
        self._is_stable = self._cpp.stable(_net(network))
        return self

    @property
    def is_stable(self):
        self._need()
        return self._is_stable


class SlidingIndex(_Compute):
    """Si = |f_t| / (mu f_n) per kept contact (``si``, (N_c,), in ContactNetwork order; mu = 0 gives 1),
    ``sliding`` (N_c,) bool: Si >= 1 - ``tolerance`` (default 1e-3). Per layer, counting each contact once
    per incident layer particle: ``Sc`` (sliding fraction), ``incidences``, ``Si_mean``, ``Si_max``,
    ``mean_fn`` [N] (the strong/weak threshold), ``N_strong``, ``N_weak``, ``Sc_strong``, ``Sc_weak``,
    ``Si_hist`` ((n_L, bins) counts over [0, 1), Si >= 1 in the last bin); ``bed``."""

    _results = ("Sc", "incidences", "sliding_incidences", "Si_mean", "Si_max", "mean_fn", "N_strong", "N_weak",
                "Sc_strong", "Sc_weak", "Si_hist")

    def __init__(self, tolerance=1e-3, bins=20):
        super().__init__()
        self._cpp = _a.SlidingIndex(float(tolerance), int(bins))

    def compute(self, network, layers):
        layers._need()
        self._cpp.compute(_net(network), layers._bins)
        g = self._cpp.groups(layers.num_layers)
        g["sliding_incidences"] = g.pop("sliding")
        self._store(g, layers.num_layers)
        return self

    @property
    def si(self):
        self._need()
        return self._cpp.si

    @property
    def sliding(self):
        self._need()
        return self._cpp.sliding


class ConstraintRatio(_Compute):
    """R = Z (3 - 2 Sc) / 12 per layer (``R``) and ``bed`` (Haq et al. 2023: R = 1 at the onset of
    fluidisation), from a computed CoordinationNumber and SlidingIndex of the same layers."""

    _results = ("R",)

    def __init__(self):
        super().__init__()
        self._cpp = _a.ConstraintRatio()

    def compute(self, network, layers, coordination, sliding):
        coordination._need()
        sliding._need()
        self._cpp.compute(_net(network), layers._bins, coordination._cpp, sliding._cpp)
        self._store(self._cpp.groups(layers.num_layers), layers.num_layers)
        return self


class BrokenContacts(_Compute):
    """B_R = 100 x (reference incidences of a layer, binned with the reference's own layers, whose id pair is
    no longer in contact) / (reference incidences) [%]: ``B_R``, ``broken``, ``reference_incidences`` per
    layer, ``bed``; ``broken_of`` (N,) per grain of the current snapshot. ``compute(network,
    reference_layers, reference_network)``."""

    _results = ("B_R", "broken", "reference_incidences")

    def __init__(self):
        super().__init__()
        self._cpp = _a.BrokenContacts()

    def compute(self, network, reference_layers, reference_network):
        reference_layers._need()
        self._cpp.compute(_net(network), reference_layers._bins, _net(reference_network))
        self._store(self._cpp.groups(reference_layers.num_layers), reference_layers.num_layers)
        return self

    @property
    def broken_of(self):
        self._need()
        return self._cpp.broken_of


class Stress(_Compute):
    """Love-Weber stress per layer, ``sigma`` ((n_L, 3, 3) [Pa], compression positive, [a, b] = branch a,
    force b, not symmetrised), ``K`` = (sigma_xx + sigma_yy) / (2 sigma_zz) (about the layering axis);
    ``bed``. V = slab area between the lateral walls x slab height."""

    _results = ("sigma", "K")

    def __init__(self):
        super().__init__()
        self._cpp = _a.Stress()

    def compute(self, network, layers):
        layers._need()
        self._cpp.compute(_net(network), layers._bins)
        self._store(self._cpp.groups(layers.num_layers), layers.num_layers)
        return self


class VoidRatio(_Compute):
    """e = (V - Vs) / Vs per layer (``e``; ``solid_volume`` Vs [m^3], exact spherical segments for grains
    crossing a face), ``bed``, and ``S2`` = sum_k (e_k - e_avg)^2 / (n_L - 1). ``compute(snapshot, layers)``."""

    _results = ("e", "solid_volume")

    def __init__(self):
        super().__init__()
        self._cpp = _a.VoidRatio()

    def compute(self, snapshot, layers):
        layers._need()
        self._cpp.compute(_snapshot_of(snapshot), layers._bins)
        self._store(self._cpp.groups(layers.num_layers), layers.num_layers)
        return self

    @property
    def S2(self):
        self._need()
        return self._cpp.S2


class HydraulicGradient(_Compute):
    """i_hyd = (p_bottom - p_top) / (rho_f |g| h) per layer from the snapshot's /fluid excess-pressure
    profile (``i_hyd``, ``p_bottom``, ``p_top`` [Pa]); ``bed`` holds the overall gradient i_o. Needs
    /fluid and layers along z (ValueError otherwise). ``compute(snapshot, layers)``."""

    _results = ("i_hyd", "p_bottom", "p_top")

    def __init__(self):
        super().__init__()
        self._cpp = _a.HydraulicGradient()

    def compute(self, snapshot, layers):
        layers._need()
        self._cpp.compute(_snapshot_of(snapshot), layers._bins)
        self._store(self._cpp.groups(layers.num_layers), layers.num_layers)
        return self


def _series(layers, axis, z_range, exclude_bottom, slide_tol, hist_bins, metrics, critical):
    floor, top = (None, None) if z_range is None else (z_range[0], z_range[1])
    if metrics is not None and not isinstance(metrics, str):
        metrics = ",".join(metrics)
    return _a.SeriesAnalysis(int(layers), _axis(axis), None if floor is None else float(floor),
                             None if top is None else float(top), float(exclude_bottom), float(slide_tol),
                             int(hist_bins), metrics, bool(critical))


def _write_atomically(path, text):
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def analyse_series(sources, reference=None, layers=10, axis="z", z_range=None, exclude_bottom=0.0,
                   slide_tol=1e-3, hist_bins=20, metrics=None, critical=False, prior=None, json_path=None,
                   csv_path=None, names=None):
    """``fluidise analyse SOURCES... [--reference REF] [--critical] [--prior PRIOR]`` in this process: the
    whole JSON document as a dict (``{"schema": 1, "snapshots": [...], "critical": {...}}``), the same
    keys and numbers as the command line's (the same C++ code makes and formats them).

    ``sources``: snapshot paths, Snapshot objects or dicts of arrays (named ``names[k]``, default
    "snapshot k", in the rows' ``"file"``); ``reference``: one such source, whose slab bounds are reused and
    against which B_R is computed. Keywords are the CLI's options: ``layers`` (n_L), ``axis``, ``z_range``
    (floor, top) [m], ``exclude_bottom`` [m], ``slide_tol``, ``hist_bins``, ``metrics`` (e.g. "z,ms,r" or a
    list), ``critical`` (the onset analysis), ``prior`` (an earlier JSON whose rows stand in for sources
    given by the same path). ``json_path``/``csv_path``: also write the CLI's JSON / CSV there (atomically).
    Notes and warnings (the CLI's stderr) are issued as AnalysisWarning. Raises ValueError naming the
    file (or SnapshotError) on bad input, ValueError naming the option on bad options."""
    if isinstance(sources, (str, os.PathLike, Snapshot, dict)):
        sources = [sources]
    s = _series(layers, axis, z_range, exclude_bottom, slide_tol, hist_bins, metrics, critical)
    done = 0

    def flush():
        nonlocal done
        for m in s.messages[done:]:
            warnings.warn(m, AnalysisWarning, stacklevel=3)
        done = len(s.messages)

    try:
        if prior is not None:
            s.set_prior(os.fspath(prior))
        if reference is not None:
            if isinstance(reference, (str, os.PathLike)):
                s.set_reference(os.fspath(reference))
            else:
                s.set_reference(_snapshot_of(reference), "reference")
        for k, src in enumerate(sources):
            if isinstance(src, (str, os.PathLike)):
                s.add(os.fspath(src))
            else:
                s.add(_snapshot_of(src), names[k] if names else "snapshot %d" % k)
            flush()
    finally:
        flush()
    table = s.finish()
    flush()
    text = table.to_json()
    if json_path is not None:
        _write_atomically(os.fspath(json_path), text)
    if csv_path is not None:
        _write_atomically(os.fspath(csv_path), table.to_csv())
    return json.loads(text)


def analyse(source, layers=10, reference=None, axis="z", z_range=None, exclude_bottom=0.0, slide_tol=1e-3,
            hist_bins=20, metrics=None, name=None):
    """Every metric of one snapshot in one call: the row ``fluidise analyse SOURCE --format json`` writes
    for it, as a dict: ``result["layers"]`` (one dict per layer 1..n_L with "layer", "z_min", "z_max",
    "N_p", "d_max", "N_c", "Z", "Z_d50", "Z_d85", "Z50", "Z_in_layer", "Z_cdf", "Ms", "Sc", "Si_mean",
    "Si_max", "N_strong", "N_weak", "Sc_strong", "Sc_weak", "Si_hist", "R", "B_R" (with a reference),
    "sigma" {"xx", ...} [Pa], "K", "e", "i_hyd" (with /fluid)), ``result["bed"]`` (the same without
    "layer", plus "d50", "d85" [m] and "S2"), "file", "time" [s], "axis". Undefined values are None.

    ``source``: a snapshot path, a Snapshot (e.g. from :func:`from_liggghts`) or a dict of arrays (the
    keywords of :func:`from_arrays`, or a :func:`fluidise.snapshot.gather` dict). The keywords are those
    of :func:`analyse_series`; ``name`` is the row's "file" for a source that is not a path."""
    doc = analyse_series([source], reference=reference, layers=layers, axis=axis, z_range=z_range,
                         exclude_bottom=exclude_bottom, slide_tol=slide_tol, hist_bins=hist_bins, metrics=metrics,
                         names=[name] if name else None)
    return doc["snapshots"][0]
