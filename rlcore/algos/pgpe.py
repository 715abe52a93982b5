"""Policy Gradients with Parameter-based Exploration, symmetric sampling (Sehnke et al. 2010, Alg. 2).

Exploration happens in parameter space: theta ~ N(mu, diag(sigma^2)), one draw per episode, and
each episode runs the deterministic policy f(s; theta). Each iteration, for k = 1..population/2:

1. draw eps_k ~ N(0, diag(sigma^2)) and roll out theta = mu + eps_k and theta = mu - eps_k,
   returns r+_k and r-_k
2. with m the best return seen so far and b a moving-average baseline::

       mu    += alpha_mu    * mean_k  eps_k * (r+_k - r-_k) / (2m - r+_k - r-_k)
       sigma += alpha_sigma * mean_k  (eps_k^2 - sigma^2) / sigma * ((r+_k + r-_k)/2 - b) / (m - b)

The greedy policy is the mean mu.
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


@dataclass
class PGPEConfig(PolicySearchConfig):
    name: str = "pgpe"
    population: int = 10
    sigma0: float = 2.0
    mean_step_size: float = 2.0
    sigma_step_size: float = 0.2
    baseline_decay: float = 0.9

    def __post_init__(self):
        super().__post_init__()
        require(
            self.population >= 2 and self.population % 2 == 0,
            "population",
            self.population,
            "an even number >= 2 (symmetric pairs)",
        )
        require(self.sigma0 > 0, "sigma0", self.sigma0, "sigma0 > 0")
        require(self.mean_step_size > 0, "mean_step_size", self.mean_step_size, "mean_step_size > 0")
        require(self.sigma_step_size >= 0, "sigma_step_size", self.sigma_step_size, "sigma_step_size >= 0")
        require(0 <= self.baseline_decay < 1, "baseline_decay", self.baseline_decay, "0 <= baseline_decay < 1")


class PGPE(EpisodicLearner):
    def __init__(self, config: PGPEConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        self.config = config
        self.layout = policy_layout(config, observation_space, action_space)
        self.rng = np.random.default_rng(seed)
        self.mu = initial_parameters(self.layout, self.rng)
        self.sigma = np.full(self.layout.size, config.sigma0)
        self.baseline: float | None = None
        self.best_return = -np.inf
        self._eps = np.zeros((0, self.layout.size))

    def ask(self) -> list[RolloutTask]:
        pairs = self.config.population // 2
        self._eps = self.sigma * self.rng.standard_normal((pairs, self.layout.size))
        return [RolloutTask(theta=self.mu + sign * eps) for eps in self._eps for sign in (1, -1)]

    def tell(self, episodes: list[Episode]) -> dict[str, float]:
        config = self.config
        returns = episode_returns(episodes).reshape(-1, 2)
        r_plus, r_minus = returns[:, 0], returns[:, 1]
        mean_pair = returns.mean(axis=1)
        self.best_return = max(self.best_return, float(returns.max()))
        if self.baseline is None:
            self.baseline = float(mean_pair.mean())
        m, b = self.best_return, self.baseline
        mean_scale = np.maximum(2 * m - r_plus - r_minus, 1e-8)
        self.mu = self.mu + config.mean_step_size * np.mean(self._eps * ((r_plus - r_minus) / mean_scale)[:, None], 0)
        if m > b:
            sigma_signal = (self._eps**2 - self.sigma**2) / self.sigma
            advantage = (mean_pair - b) / (m - b)
            self.sigma = self.sigma + config.sigma_step_size * np.mean(sigma_signal * advantage[:, None], axis=0)
            self.sigma = np.maximum(self.sigma, 1e-3 * config.sigma0)
        self.baseline = config.baseline_decay * b + (1 - config.baseline_decay) * float(mean_pair.mean())
        return {"population_return_mean": float(returns.mean()), "sigma_mean": float(self.sigma.mean())}

    def greedy_parameters(self) -> np.ndarray:
        return self.mu

    def state_dict(self) -> dict:
        return {
            "mu": self.mu,
            "sigma": self.sigma,
            "baseline": self.baseline,
            "best_return": self.best_return,
            "rng": self.rng.bit_generator.state,
        }

    def load_state_dict(self, state: dict) -> None:
        self.mu, self.sigma = np.asarray(state["mu"]), np.asarray(state["sigma"])
        self.baseline, self.best_return = state["baseline"], state["best_return"]
        self.rng.bit_generator.state = state["rng"]
