"""Least-squares policy iteration (Lagoudakis & Parr 2003) with Gaussian RBF or bicycle features.

Seed 002, "Bellman residual" and "LSPI" (p.67-70). Q(s, a) = w^T phi(s, a), where phi(s, a) is
the feature vector of s in the block of action a and zeros elsewhere: with ``basis=rbf`` the RBF
vector of s (:mod:`rlcore.features`; with ``constant`` and ``linear`` also a 1 and the scaled
state), with ``basis=bicycle`` Lagoudakis & Parr's 20 functions of the bicycle's state (seed 002
p.73; the RBF keys are then unused). The first ``n_random_episodes``
training episodes act uniformly at random; the first ``update()`` after them runs policy
iteration on that fixed batch of transitions (s, a, r, s')::

    w = 0;  pi(s) = argmax_a w^T phi(s, a), ties shared equally
    repeat at most max_iterations times:
        A = sum phi(s, a) (phi(s, a) - gamma phi(s', pi(s')))^T + ridge * I     (phi(s', .) = 0 if s' terminal)
        b = sum phi(s, a) r
        w_new = A^-1 b                                                          (LSTDQ)
        stop when ||w_new - w|| < tolerance;  w = w_new

and every later episode acts greedily, pi(s) = argmax_a w^T phi(s, a). Where actions tie,
phi(s', pi(s')) is the mean of their features: the policy that breaks ties at random, as the
authors' Matlab code does, in expectation. So the first iteration, at w = 0, evaluates the
uniformly random policy, and its greedy policy is the paper's "first policy iteration" (on the
bicycle: balancing, not yet riding to the goal; docs/bicycle.md). Needs discrete actions
(``env.actions=discrete``). Episodes are counted from the transitions: one starts wherever an
observation is not the previous transition's next observation.
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from rlcore import sizes
from rlcore.algos.base import StepLearner
from rlcore.errors import check_discount, require
from rlcore.features import BicycleFeatures, RBFConfig, RBFFeatures

BASES = ("rbf", "bicycle")


@dataclass
class LSPIConfig(RBFConfig):
    name: str = "lspi"
    basis: str = "rbf"
    gamma: float = 0.95
    n_random_episodes: int = 100
    max_iterations: int = 20
    tolerance: float = 1e-3
    ridge: float = 1e-3

    def __post_init__(self):
        super().__post_init__()
        require(self.basis in BASES, "basis", self.basis, f"one of {list(BASES)}")
        check_discount(self.gamma)
        require(self.n_random_episodes >= 1, "n_random_episodes", self.n_random_episodes, "n_random_episodes >= 1")
        require(self.max_iterations >= 1, "max_iterations", self.max_iterations, "max_iterations >= 1")
        require(self.tolerance >= 0, "tolerance", self.tolerance, "tolerance >= 0")
        require(self.ridge >= 0, "ridge", self.ridge, "ridge >= 0")


def lstdq(features: np.ndarray, rewards: np.ndarray, next_features: np.ndarray, gamma: float, ridge: float):
    """Solve A w = b: rows of ``features`` are phi(s, a), of ``next_features`` phi(s', pi(s')) (0: terminal)."""
    a_matrix = features.T @ (features - gamma * next_features) + ridge * np.eye(features.shape[1])
    return np.linalg.solve(a_matrix, features.T @ rewards)


def state_action_features(state_features: np.ndarray, actions: np.ndarray, n_actions: int) -> np.ndarray:
    """phi(s, a): the state's features in the block of its action, zeros in the others."""
    n, size = state_features.shape
    features = np.zeros((n, n_actions, size))
    features[np.arange(n), actions] = state_features
    return features.reshape(n, -1)


def greedy_features(state_features: np.ndarray, weights: np.ndarray, n_actions: int) -> np.ndarray:
    """phi(s, pi(s)) of the greedy policy of ``weights``; where actions tie, the mean of theirs."""
    q_values = state_features @ weights.reshape(n_actions, -1).T
    best = q_values == q_values.max(axis=1, keepdims=True)
    shares = best / best.sum(axis=1, keepdims=True)
    return (shares[:, :, None] * state_features[:, None, :]).reshape(len(state_features), -1)


def features_of(config: LSPIConfig, obs_dim: int) -> RBFFeatures | BicycleFeatures:
    """The state features ``config.basis`` names, for observations of ``obs_dim`` values."""
    if config.basis == "rbf":
        return RBFFeatures.from_config(config, obs_dim)
    require(
        obs_dim == BicycleFeatures.obs_dim,
        "algo.basis",
        config.basis,
        f"the bicycle's features need its {BicycleFeatures.obs_dim} observations (env=bicycle), not {obs_dim}",
    )
    return BicycleFeatures()


class LSPI(StepLearner):
    actions = "discrete"

    @classmethod
    def memory_use(cls, config, observation_space, action_space) -> dict[str, int]:
        """LSTD-Q's k x k matrix, k = features per action x actions."""
        if config.basis == "bicycle":
            return {}
        k = (sizes.grid_points(config.centres) + 1) * int(action_space.n)
        return {"centres": k * k * sizes.FLOAT64}

    def __init__(self, config: LSPIConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        self.config = config
        self.n_actions = int(action_space.n)
        self.features = features_of(config, observation_space.shape[0])
        self.rng = np.random.default_rng(seed)
        self.weights = None  # (features.size, n_actions) once policy iteration has run
        self.transitions: list[tuple[np.ndarray, int, float, np.ndarray, bool]] = []
        self.episodes_seen = 0

    def q_values(self, states: np.ndarray) -> np.ndarray:
        return self.features(states) @ self.weights

    def act(self, obs: np.ndarray, explore: bool) -> int:
        if self.weights is None:
            return int(self.rng.integers(self.n_actions))
        return int(self.q_values(obs).argmax())

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        if self.weights is not None:
            return
        if not self.transitions or not np.array_equal(obs, self.transitions[-1][3]):
            self.episodes_seen += 1
        self.transitions.append((np.array(obs, dtype=np.float64), int(action), float(reward), next_obs, terminated))

    def update(self) -> dict[str, float]:
        if self.weights is not None or self.episodes_seen < self.config.n_random_episodes:
            return {}
        config = self.config
        obs, actions, rewards, next_obs, terminated = (
            np.array(column) for column in zip(*self.transitions, strict=True)
        )
        state_features, next_state_features = self.features(obs), self.features(next_obs)
        next_state_features[terminated] = 0.0
        features = state_action_features(state_features, actions, self.n_actions)
        weights = np.zeros(self.features.size * self.n_actions)
        for iterations in range(1, config.max_iterations + 1):  # noqa: B007 (reported below)
            next_features = greedy_features(next_state_features, weights, self.n_actions)
            new_weights = lstdq(features, rewards, next_features, config.gamma, config.ridge)
            weight_change = float(np.linalg.norm(new_weights - weights))
            weights = new_weights
            if weight_change < config.tolerance:
                break
        td_errors = rewards + config.gamma * next_features @ weights - features @ weights
        self.weights = weights.reshape(self.n_actions, -1).T
        self.transitions = []
        losses = {
            "td_error": float(np.mean(td_errors**2)),
            "weight_change": weight_change,
            "policy_iterations": float(iterations),
            "samples": float(len(rewards)),
        }
        return losses

    def state_dict(self) -> dict:
        return {
            "weights": self.weights,
            "transitions": list(self.transitions),
            "episodes_seen": self.episodes_seen,
            "rng": self.rng.bit_generator.state,
        }

    def load_state_dict(self, state: dict) -> None:
        self.weights = state["weights"]
        self.transitions = list(state["transitions"])
        self.episodes_seen = state["episodes_seen"]
        self.rng.bit_generator.state = state["rng"]
