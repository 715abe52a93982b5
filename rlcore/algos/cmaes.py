"""CMA-ES on the flat policy parameters (Hansen & Ostermeier 2001), the evolutionary baseline.

Seed 001, sec. 2.3 and 3. Each iteration, with the ``cma`` library's ask / tell:

1. sample ``population`` parameter vectors theta_k ~ m + sigma * N(0, C)
2. roll each out once (no action noise) and measure its return J(theta_k)
3. update the mean m, the step size sigma and the covariance C from the ranking of the J(theta_k).

The greedy policy is the distribution mean m.
"""

from __future__ import annotations

import sys
import warnings
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from rlcore.algos.base import EpisodicLearner
from rlcore.algos.episodic import PolicySearchConfig, episode_returns, initial_parameters, policy_layout
from rlcore.episode import Episode
from rlcore.errors import require
from rlcore.rollout import RolloutTask


def _import_cma():
    """``cma`` without its optional plotting (matplotlib) and its surrogate models' Kendall
    tau (scipy.stats, which it replaces by its own): an ES run uses neither, and they take 2 s to
    import. A module set to None in ``sys.modules`` is one Python does not import."""
    skipped = [name for name in ("matplotlib", "scipy.stats") if name not in sys.modules]
    sys.modules.update(dict.fromkeys(skipped))
    try:
        with warnings.catch_warnings():  # cma warns on import when matplotlib is missing
            warnings.filterwarnings("ignore", message="Could not import matplotlib")
            import cma
    finally:
        for name in skipped:
            del sys.modules[name]
    return cma


cma = _import_cma()


@dataclass
class CMAESConfig(PolicySearchConfig):
    name: str = "cmaes"
    population: int = 8
    sigma0: float = 1.5

    def __post_init__(self):
        super().__post_init__()
        require(self.population >= 2, "population", self.population, "population >= 2")
        require(self.sigma0 > 0, "sigma0", self.sigma0, "sigma0 > 0")


class CMAES(EpisodicLearner):
    square_matrix = True  # its covariance C

    def __init__(self, config: CMAESConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        self.config = config
        self.layout = policy_layout(config, observation_space, action_space)
        theta0 = initial_parameters(self.layout, np.random.default_rng(seed))
        options = {"popsize": config.population, "seed": seed + 1, "verbose": -9}
        self.strategy = cma.CMAEvolutionStrategy(theta0, config.sigma0, options)
        self._candidates: list[np.ndarray] = []

    def ask(self) -> list[RolloutTask]:
        self._candidates = self.strategy.ask()
        return [RolloutTask(theta=np.asarray(theta)) for theta in self._candidates]

    def tell(self, episodes: list[Episode]) -> dict[str, float]:
        returns = episode_returns(episodes)
        self.strategy.tell(self._candidates, list(-returns))  # cma minimises
        return {"population_return_mean": float(returns.mean()), "sigma": float(self.strategy.sigma)}

    def greedy_parameters(self) -> np.ndarray:
        return np.asarray(self.strategy.mean)

    def state_dict(self) -> dict:
        return {"strategy": self.strategy}

    def load_state_dict(self, state: dict) -> None:
        self.strategy = state["strategy"]
