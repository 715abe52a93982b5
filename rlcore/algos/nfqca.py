"""NFQCA: Neural Fitted Q Iteration with Continuous Actions (Hafner & Riedmiller 2011).

Seed 000, p.10-11. An actor network pi(s) predicts the action, a critic network Q(s, a) its
value. Each update, on *all* transitions collected so far (or, with ``fit_transitions``, a uniform
sample of that many, drawn anew for every update), ``q_iterations`` times:

1. critic targets  y_i = r_i + gamma * Q(s'_i, pi(s'_i))      (y_i = r_i when s'_i is terminal)
2. fit Q(s_i, a_i) ~ y_i, full-batch Rprop until the loss stops falling (NFQ-style)
3. fit the actor by back-propagating the critic's gradient through it:
   maximise mean_i Q(s_i, pi(s_i)), i.e. theta_pi += alpha * dQ/da * dpi/dtheta_pi,
   less ``saturation_penalty * mean_i z_i^2`` on the actor's pre-tanh output z: a saturated
   tanh passes no gradient, and an actor stuck at full force never recovers;

then collect more episodes with pi(s) + Gaussian exploration noise and start over.

Values are learned in units of (1 - gamma), so that with rewards in [0, 1] they lie in [0, 1].
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np
import torch
from torch import nn

from rlcore import sizes
from rlcore.algos.base import StepLearner, check_finite_weights
from rlcore.buffer import TransitionBuffer
from rlcore.errors import check_discount, check_hidden_layers, check_input_scale, require
from rlcore.fitting import minimise_rprop
from rlcore.networks import ACTIVATIONS, Standardizer, mlp


@dataclass
class NFQCAConfig:
    name: str = "nfqca"
    gamma: float = 0.98
    actor_hidden: list[int] = field(default_factory=list)
    critic_hidden: list[int] = field(default_factory=lambda: [20, 20])
    activation: str = "tanh"
    exploration_noise: float = 0.2
    saturation_penalty: float = 0.01
    q_iterations: int = 10
    critic_epochs: int = 30
    actor_epochs: int = 10
    tolerance: float = 1e-4
    patience: int = 10
    fit_transitions: int = 0
    input_scale: list[float] = field(default_factory=list)

    def __post_init__(self):
        check_discount(self.gamma)
        check_hidden_layers("actor_hidden", self.actor_hidden)
        check_hidden_layers("critic_hidden", self.critic_hidden)
        require(self.activation in ACTIVATIONS, "activation", self.activation, f"one of {sorted(ACTIVATIONS)}")
        require(self.exploration_noise >= 0, "exploration_noise", self.exploration_noise, "exploration_noise >= 0")
        require(self.saturation_penalty >= 0, "saturation_penalty", self.saturation_penalty, "saturation_penalty >= 0")
        require(self.q_iterations >= 1, "q_iterations", self.q_iterations, "q_iterations >= 1")
        require(self.critic_epochs >= 1, "critic_epochs", self.critic_epochs, "critic_epochs >= 1")
        require(self.actor_epochs >= 1, "actor_epochs", self.actor_epochs, "actor_epochs >= 1")
        require(self.tolerance >= 0, "tolerance", self.tolerance, "tolerance >= 0")
        require(self.patience >= 1, "patience", self.patience, "patience >= 1")
        require(self.fit_transitions >= 0, "fit_transitions", self.fit_transitions, "0 (all) or a sample size >= 1")
        check_input_scale(self.input_scale)


class Actor(nn.Module):
    """pi(s) in [-1, 1]^n (tanh), scaled to the action space's bounds by the caller."""

    def __init__(self, standardizer: Standardizer, obs_dim: int, action_dim: int, hidden: list[int], activation: str):
        super().__init__()
        self.standardizer = standardizer
        self.net = mlp(obs_dim, hidden, action_dim, activation)
        # Start near pi(s) = 0, so that the first episodes explore around a neutral policy
        # rather than a saturated push to one side.
        torch.nn.init.uniform_(self.net[-1].weight, -3e-3, 3e-3)
        torch.nn.init.zeros_(self.net[-1].bias)

    def preactivation(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(self.standardizer(obs))

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return torch.tanh(self.preactivation(obs))


class Critic(nn.Module):
    """Q(s, a) with the state standardised and the action in [-1, 1]."""

    def __init__(self, standardizer: Standardizer, obs_dim: int, action_dim: int, hidden: list[int], activation: str):
        super().__init__()
        self.standardizer = standardizer
        self.net = mlp(obs_dim + action_dim, hidden, 1, activation)

    def forward(self, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        return self.net(torch.cat([self.standardizer(obs), action], dim=-1)).squeeze(-1)


class NFQCA(StepLearner):
    """NFQCA with Gaussian exploration noise on the actor's action."""

    actions = "continuous"

    @classmethod
    def memory_use(cls, config, observation_space, action_space) -> dict[str, int]:
        obs_dim, action_dim = observation_space.shape[0], action_space.shape[0]
        return {
            "critic_hidden": sizes.mlp_bytes(obs_dim + action_dim, config.critic_hidden, 1),
            "actor_hidden": sizes.mlp_bytes(obs_dim, config.actor_hidden, action_dim),
        }

    def __init__(self, config: NFQCAConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        self.config = config
        obs_dim, action_dim = observation_space.shape[0], action_space.shape[0]
        self.low, self.high = action_space.low, action_space.high
        self.rng = np.random.default_rng(seed)
        check_input_scale(config.input_scale, obs_dim)
        standardizer = Standardizer(obs_dim, config.input_scale)
        self.actor = Actor(standardizer, obs_dim, action_dim, config.actor_hidden, config.activation)
        self.critic = Critic(standardizer, obs_dim, action_dim, config.critic_hidden, config.activation)
        self.buffer = TransitionBuffer(obs_dim, (action_dim,))

    def act(self, obs: np.ndarray, explore: bool) -> np.ndarray:
        with torch.no_grad():
            unit_action = self.actor(torch.from_numpy(np.asarray(obs, dtype=np.float32))).numpy()
        if explore:
            noise = self.config.exploration_noise * self.rng.standard_normal(unit_action.shape)
            unit_action = np.clip(unit_action + noise, -1.0, 1.0)
        return (self.low + (unit_action + 1) * (self.high - self.low) / 2).astype(np.float32)

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        unit_action = 2 * (np.asarray(action) - self.low) / (self.high - self.low) - 1
        self.buffer.add(obs, unit_action, reward, next_obs, terminated)

    def update(self) -> dict[str, float]:
        config, gamma = self.config, self.config.gamma
        batch = self.buffer.tensors(config.fit_transitions, self.rng)
        obs, actions, next_obs = batch["obs"], batch["actions"], batch["next_obs"]
        self.critic.standardizer.fit(obs)

        def actor_loss() -> torch.Tensor:
            preactivation = self.actor.preactivation(obs)
            penalty = config.saturation_penalty * preactivation.pow(2).mean()
            return -self.critic(obs, torch.tanh(preactivation)).mean() + penalty

        for _ in range(config.q_iterations):
            with torch.no_grad():
                next_value = self.critic(next_obs, self.actor(next_obs))
                targets = (1 - gamma) * batch["rewards"] + gamma * (1 - batch["terminated"]) * next_value

            def critic_loss(targets=targets) -> torch.Tensor:
                return nn.functional.mse_loss(self.critic(obs, actions), targets)

            q_loss, critic_epochs = minimise_rprop(
                critic_loss, self.critic.net.parameters(), config.critic_epochs, config.tolerance, config.patience
            )
            self.critic.net.requires_grad_(False)
            negative_q, actor_epochs = minimise_rprop(
                actor_loss, self.actor.net.parameters(), config.actor_epochs, config.tolerance, config.patience
            )
            self.critic.net.requires_grad_(True)
        losses = {
            "critic_loss": q_loss,
            "actor_loss": negative_q,
            "critic_epochs": float(critic_epochs),
            "actor_epochs": float(actor_epochs),
        }
        check_finite_weights(self.actor, self.critic)
        return losses

    def state_dict(self) -> dict:
        return {
            "actor": self.actor.state_dict(),
            "critic": self.critic.state_dict(),
            "buffer": self.buffer.state_dict(),
            "rng": self.rng.bit_generator.state,
        }

    def load_state_dict(self, state: dict) -> None:
        self.actor.load_state_dict(state["actor"])
        self.critic.load_state_dict(state["critic"])
        self.buffer.load_state_dict(state["buffer"])
        self.rng.bit_generator.state = state["rng"]
