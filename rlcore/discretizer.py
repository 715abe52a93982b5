"""Continuous states to table rows: a uniform grid of boxes, as for tabular Q-learning on the cart-pole.

Seed 002, "Drawbacks of standard RL" (p.52): "discretizing is possible, but deciding on the
granularity of the discretization is difficult". Dimension i is cut into ``bins[i]`` equal
intervals between ``low[i]`` and ``high[i]``; values beyond the range fall into the outermost
interval, and a dimension with one bin is ignored. The box index is row-major over dimensions.
"""

from __future__ import annotations

import math

import numpy as np

from rlcore.errors import require


def check_boxes(bins: list[int], low: list[float], high: list[float]) -> None:
    """Raise ConfigError unless ``bins``, ``low`` and ``high`` describe a grid of boxes."""
    require(all(b >= 1 for b in bins), "bins", list(bins), "at least 1 bin per state dimension")
    for key, values in (("low", list(low)), ("high", list(high))):
        require(len(values) == len(bins), key, values, f"one value per entry of bins ({len(bins)})")
    require(all(lo < hi for lo, hi in zip(low, high, strict=True)), "high", list(high), "high > low in every dimension")


class StateDiscretizer:
    def __init__(self, bins: list[int], low: list[float], high: list[float]):
        self.bins = np.asarray(bins, dtype=np.int64)
        self.low = np.asarray(low, dtype=np.float64)
        self.width = (np.asarray(high, dtype=np.float64) - self.low) / self.bins
        self.n_states = int(np.prod(self.bins))
        self.strides = np.cumprod(np.concatenate(([1], self.bins[:0:-1])))[::-1]
        # per dimension (low, width, last cell, stride), as python numbers: a step's few dimensions
        # cost less in python than in numpy's calls
        self._dimensions = [
            (float(lo), float(w), float(b - 1), int(st))
            for lo, w, b, st in zip(self.low, self.width, self.bins, self.strides, strict=True)
        ]

    def __call__(self, obs: np.ndarray) -> int:
        box = 0
        for value, (low, width, last_cell, stride) in zip(obs.tolist(), self._dimensions, strict=True):
            box += math.floor(min(max((value - low) / width, 0.0), last_cell)) * stride
        return box
