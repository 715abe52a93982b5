"""Continuous states to table rows: a uniform grid of boxes, as for tabular Q-learning on the cart-pole.

Seed 002, "Drawbacks of standard RL" (p.52): "discretizing is possible, but deciding on the
granularity of the discretization is difficult". Dimension i is cut into ``bins[i]`` equal
intervals between ``low[i]`` and ``high[i]``; values beyond the range fall into the outermost
interval, and a dimension with one bin is ignored. The box index is row-major over dimensions.
"""

from __future__ import annotations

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
        self.last_cell = (self.bins - 1).astype(np.float64)

    def __call__(self, obs: np.ndarray) -> int:
        cells = np.floor((np.asarray(obs, dtype=np.float64) - self.low) / self.width)
        # np.minimum / np.maximum rather than np.clip: the same cells, at a third less cost per step
        return int(np.minimum(np.maximum(cells, 0.0), self.last_cell) @ self.strides)
