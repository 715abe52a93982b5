"""A known finite MDP and its Bellman backups, the building block of the model-based learners.

Seed 002, "RL: Bellman Equation" and "Model-based reinforcement learning" (p.24-26). The model is
read from an env that exposes ``transitions[s, a, s']``, ``rewards[s, a]`` and ``terminal[s]``
(``rlcore/GridWorld-v0``). Value iteration and policy iteration solve it; the tabular learners
use it, where the env has one, to report their value error against V*.
"""

from __future__ import annotations

from typing import NamedTuple

import gymnasium as gym
import numpy as np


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


def evaluate_policy(model: TabularModel, policy: np.ndarray, gamma: float) -> np.ndarray:
    """V_pi from (I - gamma P_pi) V = R_pi; terminal states are absorbing with zero reward."""
    states = np.arange(len(policy))
    transitions = model.transitions[states, policy]
    rewards = model.rewards[states, policy]
    return np.linalg.solve(np.eye(len(policy)) - gamma * transitions, rewards)
