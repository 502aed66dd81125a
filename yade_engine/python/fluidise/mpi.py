# SPDX-License-Identifier: MIT
"""The DEM on YADE's own MPI engine (``yade.mpy``), the lattice on the master rank.

Launch: ``mpiexec -n N yade -n -x script.py`` with N >= 2. Every rank runs the script; the workers
(ranks 1..N-1) call :func:`serve` right after their imports and from then on only execute what the
master (rank 0) sends them through mpy's command loop (``mpy.mpirun``, ``mpy.mergeScene`` and the
worker functions of this module). The master builds the scene as in a serial run and gives each grain to
a worker (:func:`distribute`, ``Body.subdomain``); :class:`MpiDry` runs the dry stages (deposition,
friction) under ``mpy.mpirun``, and :class:`MpiPsmEngine`, a :class:`fluidise.yade.PsmEngine` whose DEM
runs under ``mpy.mpirun``, couples the fluid. The Coupler knows no MPI and no YADE: it gets and returns
the same arrays as in the serial engine.

The exchange, once per LBM step, inside YADE's engine loop (the engine's PyRunner, every n_sub DEM
steps, just before NewtonIntegrator, on every rank at the same iteration): each worker packs the
(position, velocity, angular velocity) of the coupled grains it owns into one float64 buffer, the
master receives them with one ``MPI_Gatherv`` on mpy's communicator, runs the Coupler, and returns
(force, torque) with one ``MPI_Scatterv``; the workers set them with ``O.forces.setPermF/setPermT``, so
they hold for exactly the next n_sub DEM steps, as in the serial engine; while the master steps the
lattice the workers wait asleep. Buffer collectives of mpi4py rather than mpy's own means, by
measurement (``tests/mpi/bench_exchange.py``, 600 grains, 1 / 2 workers on the 2-core VM): Gatherv +
Scatterv 0.011 / 0.027 ms per exchange; pickled ``comm.gather/scatter`` of per-grain tuples (the way
mpy sends its force messages) 0.44 / 0.18 ms; ``mpy.sendCommand`` (a command string the worker
executes, a pickled reply; it only reaches workers waiting in mpy's command loop, i.e. between
``mpirun`` calls, and that loop polls every 1 ms) 14 / 6 ms. sendCommand is used for what happens once
per chunk of LBM steps: the grains' states for the steady-state test, the DEM step of the current
contacts, the overlaps at a stage end.

Between ``mpirun`` calls the master holds only the walls (mpy erases the workers' bodies on the
master); :meth:`MpiPsmEngine.merge` brings the whole scene back (``mpy.mergeScene``) for a snapshot or a
checkpoint, and the next ``advance`` splits it again (each worker keeps its grains and their loads).
A scene saved after a merge holds mpy's subdomain bodies: ``fluidise.yade.strip_subdomains`` after
loading it.

mpy's first split rebuilds every contact a subdomain boundary cuts and every grain-wall contact (the
workers import those bodies afresh), which would restart their tangential (Mindlin) history from zero:
:func:`split_keeping_contacts` does the first split itself and gives those contacts back their saved
memory on the workers, so that a distributed run, and a distributed run resumed from a checkpoint,
follows the serial one to round-off (tests/mpi).
"""
import builtins
import os
import sys
import time

import numpy as np

from yade import mpy

from .column import C_DRY, dem_cost
from .yade import (PsmEngine, contact_memory, counted_contacts, force_balance, remembered_contacts, set_friction,
                   stable_dem_step, unbalanced_of)

MPI = mpy.MPI                # mpi4py.MPI, imported by mpy
comm = mpy.comm              # mpy's intracommunicator (MPI_COMM_WORLD split once, the same ranks)
rank = mpy.rank
size = mpy.numThreads
_STATE, _LOAD = 9, 6         # doubles per grain: pos, vel, angVel; force, torque
POLL_S = 1e-4                # the workers' sleep between tests of the loads' arrival [s]
# The master's bodies are the fixed walls, whose forces nobody reads on the master (a snapshot takes the
# wall contacts' forces from the merged interactions): mpy's per-step summation of them on the master (a
# Python loop over every wall-touching grain, a serial cost) is switched off on every rank. Measured with
# 3000 grains on 2 workers: 4.17 -> 2.95 ms per DEM step, the grains' states bit-identical.
mpy.ACCUMULATE_FORCES = False


class MpiError(RuntimeError):
    """A distributed run that cannot start (too few ranks, a worker that failed)."""


# ---- life cycle ---------------------------------------------------------------------------------
def serve():
    """On a worker: execute the master's commands until it sends "exit", then finalize and exit 0.
    A failing command aborts the whole job (MPI_Abort) with the worker's message on stderr."""
    if rank == 0:
        raise MpiError("serve() is for the workers (ranks >= 1)")
    mpy.TIMEOUT = 0          # no self-kill while the master runs the lattice or writes files
    try:
        mpy.spawnedProcessWaitCommand()
    except BaseException as e:  # noqa: BLE001 - any failure must stop every rank
        print("[mpi] worker %d failed: %s: %s" % (rank, type(e).__name__, e), file=sys.stderr, flush=True)
        comm.Abort(1)
    finish(0)


def start():
    """On the master: check that there are workers and let mpy's mpirun/mergeScene drive them."""
    if rank != 0:
        raise MpiError("start() is for the master (rank 0)")
    if size < 2:
        raise MpiError("--mpi needs at least 2 MPI ranks (mpiexec -n N yade -n -x ..., N >= 2: the master "
                       "runs the lattice, N - 1 workers the DEM); this process has %d" % size)
    mpy.waitingCommands = True   # mpirun and mergeScene now send their command to the workers first
    mpy.TIMEOUT = 0


def finish(code):
    """Leave: the master tells the workers to exit; every rank finalizes MPI and exits with ``code``."""
    sys.stdout.flush()
    sys.stderr.flush()
    if rank == 0 and size > 1:
        mpy.sendCommand("slaves", "exit", wait=False)
    MPI.Finalize()
    os._exit(code)


def abort(code, message=None):
    """Stop every rank now (a failure on the master while the workers wait inside the engine loop)."""
    if message:
        print(message, file=sys.stderr, flush=True)
    sys.stdout.flush()
    sys.stderr.flush()
    comm.Abort(code)


def call_outside(module, function, *args, **kw):
    """``module.function(*args, **kw)`` (JSON arguments) in a child Python process outside MPI (the
    MPI launcher's variables removed): VTK, which the column report loads for its ParaView files,
    crashes with a segmentation fault when imported inside an MPI rank (measured with Debian's
    OpenMPI 4.1 and python3-vtk9). Raises MpiError with the child's stderr when it fails."""
    import json
    import subprocess
    import tempfile
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "HYDRA_", "PMI_"))}
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(dict(module=module, function=function, args=args, kw=kw), f, default=float)
    code = ("import importlib, json, sys; a = json.load(open(sys.argv[1])); "
            "getattr(importlib.import_module(a['module']), a['function'])(*a['args'], **a['kw'])")
    try:
        r = subprocess.run(["/usr/bin/python3", "-c", code, f.name], env=env, capture_output=True, text=True)
    finally:
        os.unlink(f.name)
    if r.stderr.strip():
        print(r.stderr.strip(), file=sys.stderr)
    if r.returncode != 0:
        raise MpiError("%s.%s outside MPI failed (exit %d)" % (module, function, r.returncode))


def is_split(O):
    """True while the grains live on the workers (between mpirun calls without a merge)."""
    return bool(getattr(O, "splitted", False))


def distribute(O, ids, workers=None):
    """Give each grain of ``ids`` to a worker (``Body.subdomain`` 1..workers) by recursive coordinate
    bisection: the grains are cut across the longest extent of their centres into two groups sized in
    proportion to the workers each gets, and so on (equal counts per worker; slabs for 2 workers, blocks
    once a slab would be thinner than a grain, which would make every grain a mirror of several
    subdomains). The other bodies (walls) stay on the master (subdomain 0). Labels the scene's
    InsertionSortCollider "collider": mpy calls it by that name, and without it the split silently loses
    every contact with the master's bodies (the walls). Returns the number of grains per worker."""
    workers = workers or size - 1
    for e in O.engines:  # mpy's parallelCollide calls the engine labelled "collider" (a stale default otherwise)
        if type(e).__name__ == "InsertionSortCollider":
            e.label = "collider"
            builtins.collider = e
    pos = np.array([[O.bodies[i].state.pos[k] for k in range(3)] for i in ids])
    parts = bisect(pos, workers)
    for part, members in enumerate(parts):
        for k in members:
            O.bodies[ids[k]].subdomain = part + 1
    return [len(m) for m in parts]


def bisect(pos, parts):
    """Index arrays of ``parts`` groups of the points ``pos`` (n,3): recursive coordinate bisection."""
    def split(idx, n):
        if n == 1:
            return [idx]
        p = pos[idx]
        axis = int(np.argmax(p.max(axis=0) - p.min(axis=0)))
        order = idx[np.argsort(p[:, axis], kind="stable")]
        n_lo = n // 2
        cut = int(round(len(idx) * n_lo / n))
        return split(order[:cut], n_lo) + split(order[cut:], n - n_lo)
    return split(np.arange(len(pos)), parts)


# ---- the first split, keeping the contacts' memory ---------------------------------------------
def split_keeping_contacts(O):
    """mpy's first split of the master's whole scene (``mpy.splitScene`` on every rank), then the
    contacts it drops given back on the workers with their memory. mpy's split keeps the contacts
    between two grains of one worker but rebuilds those a subdomain boundary cuts and every grain-wall
    contact (the worker imports those bodies afresh), whose tangential (Mindlin) history would restart
    from zero: each worker creates every contact of the table that has a grain it owns and that it
    does not hold, with YADE's functors, and sets the saved elastic shear force, friction,
    stiffnesses and normal force (fluidise.yade.contact_memory / remembered_contacts). Returns the contacts
    (kept by mpy, restored, not restorable: a body missing on the worker) summed over the workers."""
    table = contact_memory(O)
    mpy.sendCommand("slaves", "splitScene()", wait=False)  # mpy's command loop runs in mpy's namespace
    mpy.splitScene()
    mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].restore_cut_contacts()", wait=False)
    comm.bcast(table, root=0)
    counts = comm.gather(None, root=0)[1:]
    kept, restored, missing = (int(sum(c[k] for c in counts)) for k in range(3))
    print("[mpi] split: %d contacts kept by yade.mpy, %d cut or wall contacts restored with their shear "
          "history, %d not restorable" % (kept, restored, missing), file=sys.stderr, flush=True)
    return dict(kept=kept, restored=restored, missing=missing)


def restore_cut_contacts():
    """On a worker, right after the first split: split_keeping_contacts' other half."""
    from yade import O, utils
    table = comm.bcast(None, root=0)
    kept = restored = missing = 0
    for a, b, remember in remembered_contacts(table):
        ba, bb = O.bodies[a], O.bodies[b]
        if ba is None or bb is None:
            if (ba is not None and ba.subdomain == rank) or (bb is not None and bb.subdomain == rank):
                missing += 1
            continue
        if ba.subdomain != rank and bb.subdomain != rank:
            continue          # another worker's contact (between two of its grains mirrored here)
        if O.interactions.has(a, b) and O.interactions[a, b].isReal:
            kept += 1
            continue
        try:
            remember(utils.createInteraction(a, b))
        except RuntimeError:
            missing += 1
            continue
        restored += 1
    comm.gather((kept, restored, missing), root=0)


# ---- cost model of a distributed run ------------------------------------------------------------
# Per LBM step: n_sub DEM steps on W = cores - 1 workers, the exchange, one lattice step on the master
# (the workers sleep meanwhile, so the master's OpenMP threads may use every core of its node):
#   t = n_sub (C_DEM N / W + O_MPY) + C_EX_WORKER N / W + C_EX_MASTER N + cells / (R_CELL threads)
# The rates of the serial estimate (fluidise.column.estimate) and, measured on the 2-core VM (tests/mpi):
# DEM [s per grain-step]: fluidise.column.dem_cost(N), which grows with the grains a process holds (cache)
R_CELL = 4.5e6               # lattice [cells/s per thread] (column.estimate: 9e6 on 2 threads)
C_EX_WORKER = 2.7e-6         # a worker's gather + setPermF/T [s per grain] (DESIGN: 1.5 + 1.2 us)
C_EX_MASTER = 0.15e-6        # master: Gatherv + Scatterv of 15 doubles (0.027 ms / 600 grains measured,
#                              bench_exchange.py) and the reordering [s per grain]
O_MPY_MEASURED = 2.0e-3      # yade.mpy's own cost per DEM step [s] measured here (1.7-2.4 ms with 1-3
#                              workers, 2-4 ranks on 2 shared cores: mostly waiting for a core)
O_MPY_DEDICATED = 1.0e-4     # the same on dedicated cores [s], estimated: 4 mpy PyRunners per step at
#                              13.5 us (measured) plus ~4 collectives; measure it on the cluster
NODE_CORES = 16              # cores of the master's node the lattice can use


def projection(n_grains, cells, n_sub, lbm_steps, serial_hours, cores, overhead=O_MPY_DEDICATED):
    """Wall-time estimate [h] of a run with the DEM on ``cores`` - 1 workers (from the serial estimate's
    numbers: fluidise.column.estimate's n_sub, lbm_steps_max, hours_max). The dry stages (deposition,
    friction) are DEM only, on the same workers: their share of the serial estimate is DEM steps of C_DRY N
    each (fluidise.column.C_DRY), which become C_DRY N / W + overhead (the checks between them, one
    collective per dry_check_steps DEM steps, are left out)."""
    w = max(1, cores - 1)
    t_dem = n_sub * (dem_cost(n_grains / w) * n_grains / w + overhead)
    t_ex = C_EX_WORKER * n_grains / w + C_EX_MASTER * n_grains
    t_fluid = cells / (R_CELL * min(cores, NODE_CORES))
    serial_wet = lbm_steps * (cells / (2 * R_CELL) + n_sub * n_grains * dem_cost(n_grains))
    dry_steps = max(0.0, serial_hours * 3600 - serial_wet) / (C_DRY * n_grains)
    dry = dry_steps * (C_DRY * n_grains / w + overhead)
    wet = lbm_steps * (t_dem + t_ex + t_fluid)
    return dict(cores=cores, workers=w, hours=(wet + dry) / 3600, wet_hours=wet / 3600, dry_hours=dry / 3600,
                per_lbm_step=dict(dem=t_dem, exchange=t_ex, fluid=t_fluid))


def estimate_note(n_grains, cells, est, ranks=None):
    """The --mpi line printed with the serial estimate: this job's ranks and 16/64/256 cores."""
    ranks = ranks or size
    rows = []
    for cores in [ranks] + [c for c in (16, 64, 256) if c != ranks]:
        a = projection(n_grains, cells, est["n_sub"], est["lbm_steps_max"], est["hours_max"], cores)
        b = projection(n_grains, cells, est["n_sub"], est["lbm_steps_max"], est["hours_max"], cores, O_MPY_MEASURED)
        rows.append("%d cores %.3g h (%.3g h at this VM's mpy overhead)" % (cores, a["hours"], b["hours"]))
    dry = projection(n_grains, cells, est["n_sub"], est["lbm_steps_max"], est["hours_max"], ranks)["dry_hours"]
    return ("[column] --mpi estimate (the DEM on cores - 1 workers, the dry stages %.3g h of it on this job's "
            "ranks): %s" % (dry, "; ".join(rows)))


# ---- the dry stages (deposition, friction) ----------------------------------------------------------
class MpiDry:
    """The dry DEM of the column (deposition to equilibrium, then friction) on the workers: the same
    calls as a serial dry stage, each a collective of the workers. Build it while the master holds the
    whole scene; ``run`` splits it at its first call. ``finish`` brings the scene back to the master and
    forgets the split (the workers' scenes included), so that the coupled stages split the dry state
    afresh, as they do for a dry state loaded with --dry-from.

    The unbalanced force is YADE's (``utils.unbalancedForce``: mean |F + m g| over the grains / mean
    contact force), added up from the workers' parts (``fluidise.yade.force_balance``); the DEM step is
    the smallest of the workers' stable steps (``local_contacts``), the serial rule per grain."""

    def __init__(self, O, ids):
        self.O, self.ids = O, list(ids)
        self.per_worker = distribute(O, self.ids)
        mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].register_worker(None, %r, False)" % self.ids,
                        wait=True)

    def run(self, steps, dt):
        """``steps`` DEM steps of ``dt`` [s] on the workers (the master steps its walls alongside)."""
        self.O.dt = dt
        if getattr(self.O, "splittedOnce", False):  # the workers got O.dt with the scene at the first split
            mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].set_dt(%r)" % dt, wait=True)
        else:
            split_keeping_contacts(self.O)  # a cloud has none; a --packing bed may
        mpy.mpirun(steps)

    def balance(self):
        """(unbalanced force, grain-grain contacts) of the whole scene."""
        if not is_split(self.O):
            return unbalanced_of([force_balance(self.O, self.ids)])
        return unbalanced_of(mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].local_balance()", wait=True))

    def stable_step(self, young, poisson, v_design):
        if not is_split(self.O):
            return stable_dem_step(self.O, self.ids, young, poisson, v_design)
        return min(mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].local_contacts(%r, %r, %r)"
                                   % (young, poisson, v_design), wait=True))

    def set_friction(self, mu, mu_wall):
        """fluidise.yade.set_friction on the master's scene and, once split, on every worker's."""
        set_friction(self.O, self.ids, mu, mu_wall)
        if is_split(self.O):
            mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].local_set_friction(%r, %r)" % (mu, mu_wall),
                            wait=True)

    def finish(self):
        """The whole scene on the master (``mpy.mergeScene``: bodies, states, contacts with their shear
        history); then every rank forgets the split. The master's scene keeps mpy's subdomain bodies and
        engines: save it, then load it (``fluidise.yade.strip_subdomains``) before the next split."""
        if is_split(self.O):
            mpy.mergeScene()
        mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].forget_split()", wait=True)
        self.O.splittedOnce = False
        self.O.splitted = False


def forget_split():
    """On a worker: drop the scene and the split, so that the master's next mpirun sends a new scene."""
    global _worker
    from yade import O
    O.reset()
    O.splittedOnce = False
    O.splitted = False
    _worker = None
    return rank


# ---- the master's engine ------------------------------------------------------------------------
class MpiPsmEngine(PsmEngine):
    """A PsmEngine whose grains live on mpy's workers. Build it (and distribute the grains) while the
    master still holds the whole scene; the parameters are PsmEngine's. ``advance(n)`` runs n LBM
    steps under ``mpy.mpirun``; ``merge()`` brings the scene back for snapshots and checkpoints."""

    def __init__(self, O, *args, **kw):
        super().__init__(O, *args, **kw)
        self._index = {b: k for k, b in enumerate(self.ids)}
        self._layout = None          # (counts per rank, engine index of each received grain)
        self.timings.update(mpi_gather=0.0, mpi_scatter=0.0)
        mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].register_worker(%r, %r, %r)"
                        % (self.name, self.ids, self.torque), wait=True)

    def runner(self, dt_dem=None):
        r = super().runner(dt_dem)
        self._sync_runner()
        return r

    def set_dem_step(self, dt_dem):
        n_old = self.n_sub
        n = super().set_dem_step(dt_dem)
        if n != n_old:
            self._sync_runner()
        return n

    def _sync_runner(self):
        """The workers' copy of the runner and O.dt follow the master's (mpy sends the scene to the
        workers only at the first split)."""
        if getattr(self.O, "splittedOnce", False):
            r = self._runner
            mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].set_runner(%r, %d, %d, %r)"
                            % (r.label, r.iterPeriod, r.iterLast, self.O.dt), wait=True)

    def advance(self, lbm_steps=1):
        if self.n_sub is None:
            raise RuntimeError("MpiPsmEngine.advance: attach() first")
        if not getattr(self.O, "splittedOnce", False):
            self.split_counts = split_keeping_contacts(self.O)
        mpy.mpirun(lbm_steps * self.n_sub)

    def merge(self):
        """The whole scene on the master (bodies, states, interactions) until the next advance."""
        if is_split(self.O):
            mpy.mergeScene()
        self._states = [self.O.bodies[i].state for i in self.ids]

    def gather(self):
        if not is_split(self.O):
            self._states = [self.O.bodies[i].state for i in self.ids]
            return super().gather()
        parts = mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].local_states()", wait=True)
        return self._unpack([np.asarray(a, dtype=float) for _, a in parts],
                            [np.asarray(ids, dtype=np.int64) for ids, _ in parts])

    def _unpack(self, bufs, ids_of):
        n = len(self.ids)
        out = np.empty((n, _STATE))
        for ids, buf in zip(ids_of, bufs):
            out[[self._index[i] for i in ids.tolist()]] = buf.reshape(-1, _STATE)
        return out[:, 0:3], out[:, 3:6], out[:, 6:9]

    def exchange(self, lbm_steps=1):
        if not is_split(self.O):   # the master holds the scene (before the first split, after a merge)
            self._states = [self.O.bodies[i].state for i in self.ids]
            return super().exchange(lbm_steps)
        t0 = time.perf_counter()
        if self._layout is None:
            owned = comm.gather(None, root=0)
            counts = np.array([len(o) if o else 0 for o in owned])
            where = np.array([self._index[i] for o in owned[1:] for i in o], dtype=np.int64)
            if len(where) != len(self.ids) or len(set(where.tolist())) != len(self.ids):
                raise MpiError("the workers own %d of the %d coupled grains" % (len(set(where.tolist())),
                                                                                 len(self.ids)))
            self._layout = (counts, where, np.concatenate([[0], np.cumsum(counts)[:-1]]))
        counts, where, displs = self._layout
        recv = np.empty(len(self.ids) * _STATE)
        comm.Gatherv(np.empty(0), [recv, counts * _STATE, displs * _STATE, MPI.DOUBLE], root=0)
        s = np.empty((len(self.ids), _STATE))
        s[where] = recv.reshape(-1, _STATE)
        pos, vel, ang = s[:, 0:3], s[:, 3:6], s[:, 6:9]
        if self._seepage is not None and self._seepage[2] is None:
            self._apply_seepage(pos)
        t1 = time.perf_counter()
        self.coupler.step(np.ascontiguousarray(pos), np.ascontiguousarray(vel), np.ascontiguousarray(ang),
                          self.radius, lbm_steps)
        t2 = time.perf_counter()
        loads = np.zeros((len(self.ids), _LOAD))
        loads[:, 0:3] = self.coupler.forces()
        if self.torque:
            loads[:, 3:6] = self.coupler.torques()
        comm.Iscatterv([np.ascontiguousarray(loads[where]).ravel(), counts * _LOAD, displs * _LOAD, MPI.DOUBLE],
                       np.empty(0), root=0).Wait()
        self._count_exchange(t0, t1, t2, time.perf_counter())

    def stable_step(self, young, poisson, v_design):
        """The workers' DEM step of their grains' current contacts (min over workers; fluidise.dem_step)."""
        r = mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].local_contacts(%r, %r, %r)"
                            % (young, poisson, v_design), wait=True)
        return min(r)

    def overlaps(self):
        """overlap / d of every real contact, each once, from the workers (call it before ``merge``:
        YADE does not carry ScGeom.penetrationDepth across the merge, the merged contacts have NaN)."""
        if not is_split(self.O):
            raise MpiError("MpiPsmEngine.overlaps: the grains are not on the workers")
        r = mpy.sendCommand("slaves", "sys.modules['fluidise.mpi'].local_overlaps()", wait=True)
        return np.concatenate([np.asarray(ov, dtype=float) for ov in r]) if r else np.zeros(0)


# ---- the workers' side (called from the engine loop and from mpy's command loop) -----------------
class _Worker:
    def __init__(self, ids, torque):
        self.ids = list(ids)
        self.torque = torque
        self.owned = None
        self.states = None

    def own(self):
        """The coupled grains this rank owns (fixed once split: mpy does not reallocate here)."""
        from yade import O
        if self.owned is None:
            self.owned = [i for i in self.ids if O.bodies[i] is not None and O.bodies[i].subdomain == rank]
            self.states = [O.bodies[i].state for i in self.owned]
        return self.owned

    def pack(self):
        st = self.states
        n = len(st)
        return np.fromiter((c for s in st for v in (s.pos, s.vel, s.angVel) for c in (v[0], v[1], v[2])),
                           float, _STATE * n)

    def exchange(self):
        from yade import O
        first = self.owned is None
        owned = self.own()
        if first:
            comm.gather(owned, root=0)
        comm.Gatherv(self.pack(), None, root=0)
        loads = np.empty(len(owned) * _LOAD)
        # While the master runs the lattice the workers wait asleep: a blocking MPI wait spins and takes
        # the cores the master's OpenMP threads need (measured: the Coupler 3x slower with 2 spinning
        # workers on 2 cores); POLL_S of latency is nothing next to an LBM step.
        req = comm.Iscatterv(None, loads, root=0)
        while not req.Test():
            time.sleep(POLL_S)
        loads = loads.reshape(-1, _LOAD).tolist()
        setF, setT = O.forces.setPermF, O.forces.setPermT
        for i, l in zip(owned, loads):
            setF(i, l[0:3])
        if self.torque:
            for i, l in zip(owned, loads):
                setT(i, l[3:6])


_worker = None


def register_worker(name, ids, torque):
    """The worker's twin of the master's engine, under the name its PyRunner command calls."""
    global _worker
    _worker = _Worker(ids, torque)
    if name:
        setattr(builtins, name, _worker)
    return rank


def set_dt(dt):
    from yade import O
    O.dt = dt
    return rank


def local_balance():
    """This worker's part of the unbalanced force (fluidise.yade.force_balance over the grains it owns)."""
    from yade import O
    return force_balance(O, _worker.ids, _worker.own())


def local_set_friction(mu, mu_wall):
    from yade import O
    set_friction(O, _worker.ids, mu, mu_wall)
    return rank


def set_runner(label, period, last, dt):
    from yade import O
    for e in O.engines:
        if e.label == label:
            e.iterPeriod, e.iterLast = period, last
    O.dt = dt
    return rank


def local_states():
    """(ids, flat pos/vel/angVel) of the grains this worker owns."""
    ids = _worker.own()
    return ids, _worker.pack()


def local_contacts(young, poisson, v_design):
    """The stable DEM step of the grains this worker owns (fluidise.yade.stable_dem_step): every real
    contact of an owned grain adds its stiffness to that grain (one with a grain of another worker or
    with a wall counts as -1 on the other side, as walls do in the serial step)."""
    from yade import O
    ids = _worker.own()
    return stable_dem_step(O, ids, young, poisson, v_design) if ids else float("inf")


def local_overlaps():
    """overlap / d of the real contacts this worker counts: a contact with a grain is counted by the
    owner of its lower grain id (a contact cut by a subdomain boundary lives on both workers), d is the
    sum of the radii (a grain's diameter against a wall), as contact_state in the column script."""
    from yade import O
    owned = set(_worker.own())
    grains = set(_worker.ids)
    ov = []
    for it, pair in counted_contacts(O, grains, owned):
        d = sum(O.bodies[x].shape.radius for x in pair)
        if len(pair) == 1:
            d *= 2.0
        ov.append(it.geom.penetrationDepth / d)
    return ov
