"""The protocol every step-based or batch learner follows, and what they share.

The trainer drives a learner like this (one *iteration*)::

    for each of trainer.episodes_per_iteration episodes:
        begin_episode(algo, explore=True)
        a = algo.act(s, explore=True); step the env; algo.observe(s, a, r, s', terminated)
    losses = algo.update()            # logged as train/<name>
    ... begin_episode(algo, explore=False); algo.act(s, explore=False)    # greedy evaluation

``state_dict()`` holds everything needed to resume: networks, collected data, RNG state.
"""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np
import torch

from rlcore.errors import TrainingDiverged


def begin_episode(algo, explore: bool) -> None:
    """Tell a learner that keeps per-episode state (an optional ``start_episode(explore)``, as the
    hierarchical one has) that an episode starts; every caller of ``act`` does this first."""
    if hasattr(algo, "start_episode"):
        algo.start_episode(explore)


class Algorithm(Protocol):
    def act(self, obs: np.ndarray, explore: bool) -> Any: ...

    def observe(self, obs: np.ndarray, action: Any, reward: float, next_obs: np.ndarray, terminated: bool) -> None: ...

    def update(self) -> dict[str, float]: ...

    def state_dict(self) -> dict[str, Any]: ...

    def load_state_dict(self, state: dict[str, Any]) -> None: ...


def check_finite_losses(losses: dict[str, float]) -> None:
    """Raise :class:`TrainingDiverged` if a loss is NaN or infinite (the trainer checks every update)."""
    for name, value in losses.items():
        if not math.isfinite(value):
            raise TrainingDiverged(f"train/{name} became {value}")


def check_finite_weights(*networks: torch.nn.Module) -> None:
    """Raise :class:`TrainingDiverged` if a network weight is NaN or infinite."""
    for network in networks:
        for name, parameter in network.named_parameters():
            if not torch.isfinite(parameter).all():
                raise TrainingDiverged(f"weight {name} became non-finite")
