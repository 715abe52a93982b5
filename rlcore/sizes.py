"""What a learner's tables, networks and populations would take in memory, estimated before any is
allocated, so that a setting the machine cannot hold is refused in one line instead of exhausting it.

Each learner declares its estimate (``Learner.memory_use``: bytes per setting that sizes it);
``check_memory`` compares the largest with the machine's memory.
"""

from __future__ import annotations

import math
import os

from rlcore.errors import ConfigError

FLOAT64, FLOAT32 = 8, 4
TORCH_COPIES = 4  # a network's weights, their gradients and Rprop's two buffers of the same size


def machine_memory_bytes() -> int:
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def mlp_bytes(in_dim: int, hidden, out_dim: int) -> int:
    """A torch MLP ``in_dim -> hidden... -> out_dim`` in training (rlcore/networks.py)."""
    widths = [in_dim, *(int(w) for w in hidden), out_dim]
    parameters = sum((widths[i] + 1) * widths[i + 1] for i in range(len(widths) - 1))
    return parameters * FLOAT32 * TORCH_COPIES


def grid_points(counts) -> int:
    """Points of a grid with ``counts[i]`` points along dimension i (boxes, RBF centres)."""
    return math.prod(int(n) for n in counts)


def check_memory(use: dict[str, int], config, prefix: str = "") -> None:
    """Refuse the setting of ``config`` (key -> bytes it sizes) whose estimate does not fit in
    this machine's memory; the error names the key, e.g. ``algo.critic_hidden``."""
    if not use:
        return
    key, needed = max(use.items(), key=lambda item: item[1])
    available = machine_memory_bytes()
    if needed > available:
        value = getattr(config, key)
        raise ConfigError(
            f"{prefix}{key}",
            list(value) if isinstance(value, (list, tuple)) else value,
            f"with the other sizes it needs about {needed / 2**30:.3g} GiB, more than the "
            f"{available / 2**30:.0f} GiB of this machine",
        )
