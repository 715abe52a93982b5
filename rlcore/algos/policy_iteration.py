"""Policy iteration: exact policy evaluation and greedy improvement on a known finite MDP.

Seed 002, "Policy Evaluation & Improvement" and "Generalized Policy Iteration" (p.31-33; Sutton &
Barto ch. 4.3). Policy evaluation is linear -- "solving the 36 equations with 36 unknowns" (p.27)
-- so it is one linear solve here::

    pi(s) = 0 for every s
    repeat:
        evaluate:  solve (I - gamma P_pi) V = R_pi            P_pi[s, s'] = P(s, pi(s), s')
        improve:   pi'(s) = argmax_a [ R(s, a) + gamma * sum_s' P(s, a, s') V(s') ]
                   (keeping pi(s) where it is already as good: ties do not make it cycle)
    until pi' = pi

The linear system is singular at gamma = 1 for a policy that never reaches a terminal state, so
gamma < 1 here. The first ``update()`` solves the MDP; the trainer evaluates the greedy policy.
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from rlcore.algos.base import StepLearner
from rlcore.errors import require
from rlcore.mdp import action_values, evaluate_policy, model_of

IMPROVEMENT_TOLERANCE = 1e-12


@dataclass
class PolicyIterationConfig:
    name: str = "policy_iteration"
    gamma: float = 0.99
    max_iterations: int = 1000

    def __post_init__(self):
        require(0 < self.gamma < 1, "gamma", self.gamma, "0 < gamma < 1 (policy evaluation is singular at 1)")
        require(self.max_iterations >= 1, "max_iterations", self.max_iterations, "max_iterations >= 1")


class PolicyIteration(StepLearner):
    """Solves the env's MDP in ``update()``; acts greedily on the result."""

    actions = "discrete"
    observations = "any"
    env_model = "required"

    def __init__(
        self,
        config: PolicyIterationConfig,
        observation_space,
        action_space,
        seed: int,
        env_model: gym.Env | None = None,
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
        gamma, states = self.config.gamma, np.arange(len(self.policy))
        iterations, changed = 0, -1
        while changed != 0 and iterations < self.config.max_iterations:
            self.values = evaluate_policy(self.model, self.policy, gamma)
            q = action_values(self.model, self.values, gamma)
            keep = q[states, self.policy] >= q.max(axis=1) - IMPROVEMENT_TOLERANCE
            improved = np.where(keep, self.policy, q.argmax(axis=1))
            changed = int(np.sum(improved != self.policy))
            self.policy, iterations = improved, iterations + 1
        return {"policy_iterations": float(iterations), "changed_actions": float(changed)}

    def state_dict(self) -> dict:
        return {"values": self.values.copy(), "policy": self.policy.copy()}

    def load_state_dict(self, state: dict) -> None:
        self.values, self.policy = state["values"].copy(), state["policy"].copy()
