# SPDX-License-Identifier: MIT
"""Steady-state test over a sliding window of samples (e.g. discharge velocity, mean grain speed)."""
from collections import deque


class SteadyWindow:
    """Steady when, over the last ``window`` samples, every quantity varies by at most
    ``tol`` x max(|its mean|, its floor): ``(max - min) <= tol * max(|mean|, floor)``.

    ``floors`` (one per quantity, same units) keep a quantity that is ~0 (a bed at rest) from never
    becoming steady through relative noise."""

    def __init__(self, names, window, tol, floors):
        if window < 2:
            raise ValueError("SteadyWindow: window must be >= 2 samples")
        self.names = list(names)
        self.window = int(window)
        self.tol = float(tol)
        self.floors = [float(f) for f in floors]
        self._samples = {n: deque(maxlen=self.window) for n in self.names}

    def add(self, **values):
        for n in self.names:
            self._samples[n].append(float(values[n]))

    def samples(self):
        """The window's samples, oldest first, each a tuple in the order of ``names`` (add them back to
        a new window to continue it, e.g. after a checkpoint)."""
        return [tuple(v) for v in zip(*(self._samples[n] for n in self.names))]

    def spreads(self):
        """Per quantity: (max - min) / max(|mean|, floor) over the window (None until it is full)."""
        out = {}
        for n, floor in zip(self.names, self.floors):
            s = self._samples[n]
            if len(s) < self.window:
                out[n] = None
                continue
            mean = sum(s) / len(s)
            out[n] = (max(s) - min(s)) / max(abs(mean), floor)
        return out

    def steady(self):
        sp = self.spreads()
        return all(v is not None and v <= self.tol for v in sp.values())
