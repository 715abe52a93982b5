"""Value iteration: dynamic programming on a known finite MDP (Sutton & Barto ch. 4.4).

Seed 002, "RL: Bellman Equation" and "Model-based reinforcement learning" (p.24-26), "RL: Dynamic
Programming" (p.30-31): sweep the Bellman optimality backup over all states until it stops
changing, then act greedily::

    repeat:  V(s) <- max_a [ R(s, a) + gamma * sum_s' P(s, a, s') V(s') ]   for every state s
    until    max_s |change| < tolerance
    pi(s) = argmax_a [ R(s, a) + gamma * sum_s' P(s, a, s') V(s') ]

The model (``transitions[s, a, s']``, ``rewards[s, a]``, ``terminal[s]``) is read from the env,
e.g. ``rlcore/GridWorld-v0``. The first ``update()`` solves the MDP; the trainer then evaluates
the greedy policy as for any learner.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import gymnasium as gym
import numpy as np

from rlcore.errors import ConfigError, check_discount, require


class TabularModel(NamedTuple):
    """A finite MDP: P[s, a, s'], expected reward R[s, a], and which states are terminal."""

    transitions: np.ndarray
    rewards: np.ndarray
    terminal: np.ndarray


def model_of(env: gym.Env | None) -> TabularModel | None:
    """The env's tables, if it exposes them (as ``rlcore/GridWorld-v0`` does); else None."""
    if env is None or not all(hasattr(env, key) for key in TabularModel._fields):
        return None
    return TabularModel(env.transitions, env.rewards, env.terminal)


def require_model(env: gym.Env | None, algo_name: str) -> TabularModel:
    model = model_of(env)
    if model is None:
        env_id = getattr(getattr(env, "spec", None), "id", type(env).__name__)
        raise ConfigError("env", env_id, f"algo={algo_name} needs the env's transition tables: use env=gridworld")
    return model


def action_values(model: TabularModel, values: np.ndarray, gamma: float) -> np.ndarray:
    """Q(s, a) = R(s, a) + gamma * sum_s' P(s, a, s') V(s'), zero at terminal states."""
    q = model.rewards + gamma * model.transitions @ values
    q[model.terminal] = 0.0
    return q


def solve_values(
    model: TabularModel, gamma: float, tolerance: float, max_sweeps: int, values: np.ndarray | None = None
) -> tuple[np.ndarray, int, float]:
    """V* by synchronous sweeps of the optimality backup: (values, sweeps done, last max change)."""
    values = np.zeros(len(model.terminal)) if values is None else values
    residual = np.inf
    for sweep in range(1, max_sweeps + 1):
        backup = action_values(model, values, gamma).max(axis=1)
        residual = float(np.max(np.abs(backup - values)))
        values = backup
        if residual < tolerance:
            return values, sweep, residual
    return values, max_sweeps, residual


@dataclass
class ValueIterationConfig:
    name: str = "value_iteration"
    gamma: float = 0.99
    tolerance: float = 1e-10
    max_sweeps: int = 100_000

    def __post_init__(self):
        check_discount(self.gamma)
        require(self.tolerance > 0, "tolerance", self.tolerance, "tolerance > 0")
        require(self.max_sweeps >= 1, "max_sweeps", self.max_sweeps, "max_sweeps >= 1")


class ValueIteration:
    """Solves the env's MDP in ``update()``; acts greedily on the result (exploration is not needed)."""

    uses_env_model = True

    def __init__(
        self, config: ValueIterationConfig, observation_space, action_space, seed: int, env_model: gym.Env | None = None
    ):
        self.config = config
        self.model = require_model(env_model, config.name)
        self.values = np.zeros(len(self.model.terminal))
        self.policy = np.zeros(len(self.model.terminal), dtype=np.int64)

    def act(self, obs, explore: bool) -> int:
        return int(self.policy[int(obs)])

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        """The model is known: experience is not needed."""

    def update(self) -> dict[str, float]:
        config = self.config
        self.values, sweeps, residual = solve_values(
            self.model, config.gamma, config.tolerance, config.max_sweeps, self.values
        )
        self.policy = action_values(self.model, self.values, config.gamma).argmax(axis=1)
        return {"sweeps": float(sweeps), "bellman_residual": residual}

    def state_dict(self) -> dict:
        return {"values": self.values.copy(), "policy": self.policy.copy()}

    def load_state_dict(self, state: dict) -> None:
        self.values, self.policy = state["values"].copy(), state["policy"].copy()
