"""Continuous actor-critic with Gaussian RBF features (Doya 2000; Morimoto & Doya 2001, lower level).

Seed 002, "Actor-critic" (p.63) and Morimoto & Doya's lower level (p.66): the critic learns
V(s; w) by gradient descent on the squared TD error; the actor's action is a truncated function
of its linear output plus noise, u = f(theta^T phi(s) + sigma * n), and the TD error tells whether
the noise n made the outcome better or worse than expected. With phi(s) the RBF features
(:mod:`rlcore.features`) and eligibility traces (TD(lambda), Sutton & Barto 12.7 and 13.5), after
every step (s, u, r, s')::

    delta    = r + gamma * V(s'; w) - V(s; w)                 (V(s') = 0 when s' is terminal)
    z_w     <- gamma * lambda * z_w + phi(s);                  w     += alpha_critic * delta * z_w
    z_theta <- gamma * lambda * z_theta + (n / sigma) phi(s);  theta += alpha_actor * delta * z_theta

n / sigma phi(s) is the score d log N(theta^T phi + sigma n; theta^T phi, sigma^2) / d theta of
the Gaussian before the truncation f = clip to the action bounds; using the drawn noise, not the
truncated action, keeps the update unbiased where the action is clipped. Greedy actions are
f(theta^T phi(s)). The traces start at zero in every episode (a new episode: the observation is
not the last transition's next observation). With ``reward=failure`` the learner sees -1 for the
step that ends the episode by failing and 0 otherwise (Barto, Sutton & Anderson 1983), instead of
the env's reward; ``initial_value`` is the critic's starting V(s) (with normalised features: the
same everywhere). Learning happens in ``observe()``; ``update()`` reports ``td_error``, the mean
squared TD error since the previous update. Needs continuous actions.
"""

from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from rlcore import sizes
from rlcore.algos.base import StepLearner
from rlcore.errors import check_discount, require
from rlcore.features import RBFConfig, RBFFeatures

REWARDS = ("env", "failure")


@dataclass
class ActorCriticConfig(RBFConfig):
    name: str = "actor_critic"
    gamma: float = 0.98
    trace_decay: float = 0.9
    critic_learning_rate: float = 0.5
    actor_learning_rate: float = 2.0
    sigma: float = 0.5
    reward: str = "failure"
    initial_value: float = 0.0

    def __post_init__(self):
        super().__post_init__()
        check_discount(self.gamma)
        require(0 <= self.trace_decay <= 1, "trace_decay", self.trace_decay, "0 <= trace_decay <= 1")
        for key in ("critic_learning_rate", "actor_learning_rate", "sigma"):
            require(getattr(self, key) > 0, key, getattr(self, key), f"{key} > 0")
        require(self.reward in REWARDS, "reward", self.reward, f"one of {list(REWARDS)}")


class ActorCritic(StepLearner):
    actions = "continuous"

    @classmethod
    def memory_use(cls, config, observation_space, action_space) -> dict[str, int]:
        """Critic and actor weights with their eligibility traces."""
        features = sizes.grid_points(config.centres) + 1
        return {"centres": 2 * features * (1 + action_space.shape[0]) * sizes.FLOAT64}

    def __init__(self, config: ActorCriticConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        self.config = config
        self.low, self.high = action_space.low.astype(np.float64), action_space.high.astype(np.float64)
        self.rbf = RBFFeatures.from_config(config, observation_space.shape[0])
        n_actions = action_space.shape[0]
        self.critic_weights = np.full(self.rbf.size, config.initial_value)
        self.actor_weights = np.zeros((self.rbf.size, n_actions))
        self.critic_trace, self.actor_trace = np.zeros(self.rbf.size), np.zeros((self.rbf.size, n_actions))
        self.noise = np.zeros(n_actions)  # n of the last exploring action
        self.last_next_obs: np.ndarray | None = None
        self.rng = np.random.default_rng(seed)
        self.squared_td_error_sum, self.steps = 0.0, 0

    def act(self, obs: np.ndarray, explore: bool) -> np.ndarray:
        output = self.rbf(obs) @ self.actor_weights
        if explore:
            self.noise = self.rng.standard_normal(output.shape)
            output = output + self.config.sigma * self.noise
        return np.clip(output, self.low, self.high).astype(np.float32)

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        config = self.config
        if self.last_next_obs is None or not np.array_equal(obs, self.last_next_obs):
            self.critic_trace[:], self.actor_trace[:] = 0.0, 0.0  # a new episode
        self.last_next_obs = np.array(next_obs)
        if config.reward == "failure":
            reward = -1.0 if terminated else 0.0
        features = self.rbf(obs)
        next_value = 0.0 if terminated else float(self.rbf(next_obs) @ self.critic_weights)
        td_error = reward + config.gamma * next_value - float(features @ self.critic_weights)
        decay = config.gamma * config.trace_decay
        self.critic_trace = decay * self.critic_trace + features
        self.actor_trace = decay * self.actor_trace + np.outer(features, self.noise / config.sigma)
        self.critic_weights += config.critic_learning_rate * td_error * self.critic_trace
        self.actor_weights += config.actor_learning_rate * td_error * self.actor_trace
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
