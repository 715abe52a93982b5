"""Continuous actor-critic with Gaussian RBF features (Doya 2000; Morimoto & Doya 2001, lower level).

Seed 002, "Actor-critic" (p.63) and Morimoto & Doya's lower level (p.66): the critic learns
V(s; w) by gradient descent on the squared TD error, the actor uses the TD error to tell whether
the action it tried was better or worse than expected. With phi(s) the RBF features
(:mod:`rlcore.features`), after every step (s, a, r, s')::

    delta  = r + gamma * V(s'; w) - V(s; w)          (V(s') = 0 when s' is terminal)
    w     += alpha_critic * delta * phi(s)
    theta += alpha_actor * delta * (a - mu(s)) / sigma^2 * phi(s)

where the actor is Gaussian, a ~ N(mu(s), sigma^2) clipped to the action bounds, with mean
mu(s) = clip(theta^T phi(s), -1, 1); greedy actions are mu(s). The critic's weights start at
``initial_value`` (with normalised features: V = initial_value everywhere; 1 / (1 - gamma) is the
value of never falling with rewards near 1), so that falling,
not surviving, makes the TD error. Learning happens in ``observe()``;
``update()`` reports ``td_error``, the mean squared TD error since the previous update.
Needs continuous actions.
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from rlcore.errors import ConfigError, check_discount, require
from rlcore.features import RBFConfig, RBFFeatures


@dataclass
class ActorCriticConfig(RBFConfig):
    name: str = "actor_critic"
    gamma: float = 0.98
    critic_learning_rate: float = 0.1
    actor_learning_rate: float = 0.01
    sigma: float = 0.3
    initial_value: float = 50.0

    def __post_init__(self):
        super().__post_init__()
        check_discount(self.gamma)
        for key in ("critic_learning_rate", "actor_learning_rate", "sigma"):
            require(getattr(self, key) > 0, key, getattr(self, key), f"{key} > 0")


class ActorCritic:
    def __init__(self, config: ActorCriticConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        if not isinstance(action_space, gym.spaces.Box):
            raise ConfigError(
                "env.actions", "discrete", "algo=actor_critic needs continuous actions: use env.actions=continuous"
            )
        self.config = config
        self.low, self.high = action_space.low.astype(np.float64), action_space.high.astype(np.float64)
        self.rbf = RBFFeatures.from_config(config, observation_space.shape[0])
        self.critic_weights = np.full(self.rbf.size, config.initial_value)
        self.actor_weights = np.zeros((self.rbf.size, action_space.shape[0]))
        self.rng = np.random.default_rng(seed)
        self.squared_td_error_sum, self.steps = 0.0, 0

    def mean_action(self, features: np.ndarray) -> np.ndarray:
        return np.clip(features @ self.actor_weights, self.low, self.high)

    def act(self, obs: np.ndarray, explore: bool) -> np.ndarray:
        mean = self.mean_action(self.rbf(obs))
        if explore:
            mean = np.clip(mean + self.config.sigma * self.rng.standard_normal(mean.shape), self.low, self.high)
        return mean.astype(np.float32)

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        config = self.config
        features = self.rbf(obs)
        next_value = 0.0 if terminated else float(self.rbf(next_obs) @ self.critic_weights)
        td_error = reward + config.gamma * next_value - float(features @ self.critic_weights)
        self.critic_weights += config.critic_learning_rate * td_error * features
        exploration = (np.asarray(action, dtype=np.float64) - self.mean_action(features)) / config.sigma**2
        self.actor_weights += config.actor_learning_rate * td_error * np.outer(features, exploration)
        self.squared_td_error_sum += td_error * td_error
        self.steps += 1

    def update(self) -> dict[str, float]:
        """Learning happens step by step in ``observe``; this reports the mean squared TD error."""
        losses = {"td_error": self.squared_td_error_sum / max(self.steps, 1)}
        self.squared_td_error_sum, self.steps = 0.0, 0
        return losses

    def state_dict(self) -> dict:
        return {
            "critic_weights": self.critic_weights.copy(),
            "actor_weights": self.actor_weights.copy(),
            "rng": self.rng.bit_generator.state,
        }

    def load_state_dict(self, state: dict) -> None:
        self.critic_weights = state["critic_weights"].copy()
        self.actor_weights = state["actor_weights"].copy()
        self.rng.bit_generator.state = state["rng"]
