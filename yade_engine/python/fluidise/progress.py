# SPDX-License-Identifier: MIT
"""Progress lines on stderr for long runs: stage, step, simulated time, wall time, estimated time left."""
import sys
import time


def _fmt(seconds):
    seconds = max(0.0, float(seconds))
    if seconds < 120:
        return "%.0fs" % seconds
    if seconds < 7200:
        return "%.1fmin" % (seconds / 60)
    return "%.1fh" % (seconds / 3600)


class Progress:
    """Prints at most every ``every`` wall seconds. ``update(done, total)`` with the fraction of the stage done."""

    def __init__(self, every=5.0, stream=None):
        self.every = every
        self.stream = stream or sys.stderr
        self.stage = ""
        self._t0 = time.monotonic()
        self._stage_t0 = self._t0
        self._last = -1e30

    def start_stage(self, name):
        self.stage = name
        self._stage_t0 = time.monotonic()
        self._last = -1e30
        print("[fluidise] stage %s" % name, file=self.stream, flush=True)

    def update(self, step, sim_time, done=None, total=None, extra="", force=False):
        now = time.monotonic()
        if not force and now - self._last < self.every:
            return
        self._last = now
        wall = now - self._stage_t0
        left = ""
        if done is not None and total and done > 0:
            left = " left~%s" % _fmt(wall * (total - done) / done)
        print("[fluidise] %s step %d t=%.4gs wall %s%s %s" % (self.stage, step, sim_time, _fmt(wall), left, extra),
              file=self.stream, flush=True)
