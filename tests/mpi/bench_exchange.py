# SPDX-License-Identifier: MIT
"""What one master <-> workers exchange costs by each mechanism (the choice in fluidise.mpi).

  mpiexec --allow-run-as-root --oversubscribe -n 3 yade -n -x bench_exchange.py [N_GRAINS] [REPEATS]

Per exchange of N grains split evenly over the workers, milliseconds on the master:
  buffers  - MPI_Gatherv of 9 doubles per grain + MPI_Scatterv of 6 (mpi4py, mpy's communicator): the
             mechanism of fluidise.mpi, called by every rank from the same engine-loop step;
  pickled  - comm.gather / comm.scatter of lists of (id, (x,y,z), ...) tuples, as mpy's own force
             messages are sent;
  command  - mpy.sendCommand to the workers (they wait in mpy's command loop) returning their states
             as a NumPy array, then a second one handing them the loads: how a master can reach workers
             between mpirun calls.
The packing of YADE states into the buffers is not included (the serial engine pays it too, ~1.5 ms per
1000 grains; the workers pay it in parallel, each for its own grains).
"""
import sys
import time

import numpy as np

import fluidise.mpi as fm

argv = [a for a in sys.argv[1:] if not a.startswith("-")]
N = int(argv[0]) if argv else 600
REPEATS = int(argv[1]) if len(argv) > 1 else 200
comm, MPI = fm.comm, fm.MPI


def share(n, rank, size):
    return len(np.array_split(np.arange(n), size - 1)[rank - 1])


def buffers(n, repeats):
    rank, size = comm.Get_rank(), comm.Get_size()
    counts = np.array([0] + [share(n, r, size) for r in range(1, size)])
    displs = np.concatenate([[0], np.cumsum(counts)[:-1]])
    mine = counts[rank]
    send = np.random.rand(mine * 9)
    recv = np.empty(n * 9) if rank == 0 else None
    loads = np.random.rand(n * 6) if rank == 0 else None
    got = np.empty(mine * 6)
    comm.Barrier()
    t0 = time.perf_counter()
    for _ in range(repeats):
        if rank == 0:
            comm.Gatherv(np.empty(0), [recv, counts * 9, displs * 9, MPI.DOUBLE], root=0)
            comm.Scatterv([loads, counts * 6, displs * 6, MPI.DOUBLE], np.empty(0), root=0)
        else:
            comm.Gatherv(send, None, root=0)
            comm.Scatterv(None, got, root=0)
    return (time.perf_counter() - t0) / repeats


def pickled(n, repeats):
    rank, size = comm.Get_rank(), comm.Get_size()
    mine = [(i, (0.1, 0.2, 0.3), (0.0, 0.0, 1e-3), (0.0, 0.0, 0.0)) for i in range(share(n, rank, size))] if rank else None
    comm.Barrier()
    t0 = time.perf_counter()
    for _ in range(repeats):
        states = comm.gather(mine, root=0)
        if rank == 0:
            loads = [None] + [[(s[0], (1e-6, 0.0, 0.0), (0.0, 0.0, 0.0)) for s in part] for part in states[1:]]
        else:
            loads = None
        comm.scatter(loads, root=0)
    return (time.perf_counter() - t0) / repeats


import builtins  # noqa: E402
builtins._bench_buffers, builtins._bench_pickled = buffers, pickled  # what the workers' commands call
if fm.rank > 0:
    fm.serve()
fm.start()
res = {}
for name, fn in (("buffers", buffers), ("pickled", pickled)):
    # the workers run the same loop, started through mpy's command loop
    fm.mpy.sendCommand("slaves", "__import__('builtins')._bench_%s(%d, %d)" % (name, N, REPEATS), wait=False)
    res[name] = fn(N, REPEATS)
per = N // (fm.size - 1)
fm.mpy.sendCommand("slaves", "__import__('builtins').__setattr__('_bench_state', __import__('numpy').random.rand(%d))"
                   % (per * 9), wait=True)
t0 = time.perf_counter()
reps = max(10, REPEATS // 10)
for _ in range(reps):
    fm.mpy.sendCommand("slaves", "__import__('builtins')._bench_state", wait=True)
    fm.mpy.sendCommand("slaves", "len(%r)" % ([1e-6] * (per * 6)), wait=True)
res["command"] = (time.perf_counter() - t0) / reps
print("[bench_exchange] %d grains over %d workers: buffers %.3f ms, pickled %.3f ms, command %.3f ms per exchange"
      % (N, fm.size - 1, 1e3 * res["buffers"], 1e3 * res["pickled"], 1e3 * res["command"]), file=sys.stderr)
fm.finish(0)
