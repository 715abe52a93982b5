"""Finite-difference policy gradient (seed 000 p.14-18; Peters & Schaal 2008, sec. 3.1).

Each iteration:

1. perturb the parameters: theta_k = theta + dtheta_k,  dtheta_k ~ N(0, perturbation^2 I),
   k = 1..population
2. roll each out once (no action noise) and measure J_k = J(theta_k)
3. estimate the gradient by linear regression *with an intercept column* (seed 000 p.18)::

       Theta = [[dtheta_1^T, 1], ..., [dtheta_K^T, 1]],   beta = (Theta^T Theta)^-1 Theta^T J,
       g = beta[:-1]   (beta[-1] estimates J(theta))

4. ascend along the normalised gradient: theta <- theta + step_size * g / |g|.
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from rlcore.algos.base import EpisodicLearner
from rlcore.algos.episodic import PolicySearchConfig, episode_returns, initial_parameters, policy_layout
from rlcore.episode import Episode
from rlcore.errors import require
from rlcore.rollout import RolloutTask


def regression_gradient(perturbations: np.ndarray, returns: np.ndarray) -> tuple[np.ndarray, float]:
    """Least-squares fit J ~ dtheta^T g + J_ref; returns (g, J_ref)."""
    design = np.hstack([perturbations, np.ones((len(perturbations), 1))])
    beta, *_ = np.linalg.lstsq(design, returns, rcond=None)
    return beta[:-1], float(beta[-1])


@dataclass
class FDConfig(PolicySearchConfig):
    name: str = "fd"
    population: int = 20
    perturbation: float = 0.5
    step_size: float = 0.5

    def __post_init__(self):
        super().__post_init__()
        require(self.population >= 2, "population", self.population, "population >= 2")
        require(self.perturbation > 0, "perturbation", self.perturbation, "perturbation > 0")
        require(self.step_size > 0, "step_size", self.step_size, "step_size > 0")


class FD(EpisodicLearner):
    def __init__(self, config: FDConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        self.config = config
        self.layout = policy_layout(config, observation_space, action_space)
        self.rng = np.random.default_rng(seed)
        self.theta = initial_parameters(self.layout, self.rng)
        self._perturbations = np.zeros((0, self.layout.size))

    def ask(self) -> list[RolloutTask]:
        shape = (self.config.population, self.layout.size)
        self._perturbations = self.config.perturbation * self.rng.standard_normal(shape)
        return [RolloutTask(theta=self.theta + delta) for delta in self._perturbations]

    def tell(self, episodes: list[Episode]) -> dict[str, float]:
        returns = episode_returns(episodes)
        gradient, reference_return = regression_gradient(self._perturbations, returns)
        norm = float(np.linalg.norm(gradient))
        if norm > 0:
            self.theta = self.theta + self.config.step_size * gradient / norm
        return {"gradient_norm": norm, "reference_return": reference_return}

    def greedy_parameters(self) -> np.ndarray:
        return self.theta

    def state_dict(self) -> dict:
        return {"theta": self.theta, "rng": self.rng.bit_generator.state}

    def load_state_dict(self, state: dict) -> None:
        self.theta = np.asarray(state["theta"])
        self.rng.bit_generator.state = state["rng"]
