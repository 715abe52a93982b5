"""Settings and machinery shared by the likelihood-ratio policy gradients (REINFORCE, eNAC, NPG).

Each iteration rolls out ``population`` episodes of the current stochastic policy (Gaussian or
state-dependent exploration, each episode with its own noise seed), computes each episode's
score vector psi_n (rlcore/likelihood.py) and return R_n, and steps theta and log sigma along
an estimate of the (natural) gradient that the algorithm file defines: by default a step of fixed
length along it (``step=normalised``), or ``step_size`` times the estimate itself
(``step=plain``, theta += alpha g: Peters & Schaal 2008's update, whose steps shrink with the
gradient near an optimum).
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from rlcore.algos.base import EpisodicLearner
from rlcore.algos.episodic import PolicySearchConfig, episode_returns, initial_parameters, policy_layout
from rlcore.episode import Episode
from rlcore.errors import require
from rlcore.likelihood import score_vectors
from rlcore.rollout import EXPLORATIONS, Exploration, RolloutTask

STEPS = ("normalised", "plain")


@dataclass
class LikelihoodRatioConfig(PolicySearchConfig):
    population: int = 10
    exploration: str = "gaussian"
    sigma0: float = 0.3
    step_size: float = 0.7
    step: str = "normalised"
    learn_sigma: bool = True

    def __post_init__(self):
        super().__post_init__()
        require(self.population >= 2, "population", self.population, "population >= 2")
        require(self.exploration in EXPLORATIONS, "exploration", self.exploration, f"one of {list(EXPLORATIONS)}")
        require(self.sigma0 > 0, "sigma0", self.sigma0, "sigma0 > 0")
        require(self.step_size > 0, "step_size", self.step_size, "step_size > 0")
        require(self.step in STEPS, "step", self.step, f"one of {list(STEPS)}")


@dataclass
class NaturalGradientConfig(LikelihoodRatioConfig):
    """eNAC's and NPG's defaults: state-dependent exploration, under which the natural gradient of
    a linear policy is well conditioned (rlcore/algos/enac.py)."""

    exploration: str = "sde"
    sigma0: float = 1.0


class LikelihoodRatioMethod(EpisodicLearner):
    """Rolls out the Gaussian policy and steps along ``self.gradient(psi, returns)``."""

    def __init__(self, config: LikelihoodRatioConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        self.config = config
        self.layout = policy_layout(config, observation_space, action_space)
        self.rng = np.random.default_rng(seed)
        self.theta = initial_parameters(self.layout, self.rng)
        self.log_sigma = np.full(self.layout.action_dim, np.log(config.sigma0))

    def gradient(self, psi: np.ndarray, returns: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def ask(self) -> list[RolloutTask]:
        sigma = tuple(np.exp(self.log_sigma).tolist())
        seeds = self.rng.integers(2**31, size=self.config.population)
        explorations = [Exploration(self.config.exploration, sigma, int(seed)) for seed in seeds]
        return [RolloutTask(theta=self.theta, exploration=exploration, record=True) for exploration in explorations]

    def tell(self, episodes: list[Episode]) -> dict[str, float]:
        returns = episode_returns(episodes)
        psi = score_vectors(self.layout, self.theta, self.log_sigma, episodes, self.config.exploration)
        direction = self.gradient(psi, returns)
        if not self.config.learn_sigma:
            direction[self.layout.size :] = 0
        norm = float(np.linalg.norm(direction))
        if norm > 0:
            length = 1.0 / norm if self.config.step == "normalised" else 1.0
            step = self.config.step_size * length * direction
            self.theta = self.theta + step[: self.layout.size]
            self.log_sigma = self.log_sigma + step[self.layout.size :]
        return {"gradient_norm": norm, "sigma_mean": float(np.exp(self.log_sigma).mean())}

    def greedy_parameters(self) -> np.ndarray:
        return self.theta

    def state_dict(self) -> dict:
        return {"theta": self.theta, "log_sigma": self.log_sigma, "rng": self.rng.bit_generator.state}

    def load_state_dict(self, state: dict) -> None:
        self.theta, self.log_sigma = np.asarray(state["theta"]), np.asarray(state["log_sigma"])
        self.rng.bit_generator.state = state["rng"]
