"""Value iteration: dynamic programming on a known finite MDP (Sutton & Barto ch. 4.4).

Seed 002, "RL: Bellman Equation" and "Model-based reinforcement learning" (p.24-26), "RL: Dynamic
Programming" (p.30-31): sweep the Bellman optimality backup over all states until it stops
changing, then act greedily::

    repeat:  V(s) <- max_a [ R(s, a) + gamma * sum_s' P(s, a, s') V(s') ]   for every state s
    until    max_s |change| < tolerance
    pi(s) = argmax_a [ R(s, a) + gamma * sum_s' P(s, a, s') V(s') ]

The model (rlcore/mdp.py: ``transitions[s, a, s']``, ``rewards[s, a]``, ``terminal[s]``) is read
from the env, e.g. ``rlcore/GridWorld-v0``. The first ``update()`` solves the MDP; the trainer then evaluates
the greedy policy as for any learner.
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from rlcore.algos.base import StepLearner
from rlcore.errors import check_discount, require
from rlcore.mdp import action_values, model_of, solve_values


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


class ValueIteration(StepLearner):
    """Solves the env's MDP in ``update()``; acts greedily on the result (exploration is not needed)."""

    actions = "discrete"
    observations = "any"
    env_model = "required"

    def __init__(
        self, config: ValueIterationConfig, observation_space, action_space, seed: int, env_model: gym.Env | None = None
    ):
        self.config = config
        self.model = model_of(env_model)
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
