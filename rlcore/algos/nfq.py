"""Neural Fitted Q Iteration (Riedmiller 2005), for continuous states and discrete actions.

Seed 000, p.7-9. Each update, on *all* transitions collected so far (or, with
``fit_transitions``, a uniform sample of that many, drawn anew for every update),
``q_iterations`` times:

1. targets  y_i = r_i + gamma * max_a Q(s'_i, a)      (y_i = r_i when s'_i is terminal)
2. fit Q(s_i, a_i) ~ y_i by supervised learning: full-batch Rprop until the loss stops falling
   (Riedmiller's choice), or, with ``optimizer=lbfgs``, a few full-batch L-BFGS iterations,
   each of which moves about as far as many Rprop epochs;

then collect more episodes with the epsilon-greedy policy and start over. Several fitted-Q
iterations per batch of episodes carry values back that many steps before new data is collected.

The Q-network has one output per action. Values are learned in units of (1 - gamma), so that
with rewards in [0, 1] they lie in [0, 1] whatever the discount.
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
from rlcore.fitting import minimise_lbfgs, minimise_rprop
from rlcore.networks import ACTIVATIONS, NumpyForward, Standardizer, mlp

OPTIMIZERS = ("rprop", "lbfgs")  # how each fit minimises the TD loss (rlcore/fitting.py)


@dataclass
class NFQConfig:
    name: str = "nfq"
    gamma: float = 0.98
    hidden: list[int] = field(default_factory=lambda: [20, 20])
    activation: str = "tanh"
    epsilon: float = 0.1
    q_iterations: int = 10
    optimizer: str = "rprop"
    max_epochs: int = 100
    tolerance: float = 1e-4
    patience: int = 10
    fit_transitions: int = 0
    input_scale: list[float] = field(default_factory=list)

    def __post_init__(self):
        check_discount(self.gamma)
        check_hidden_layers("hidden", self.hidden)
        require(self.activation in ACTIVATIONS, "activation", self.activation, f"one of {sorted(ACTIVATIONS)}")
        require(0 <= self.epsilon <= 1, "epsilon", self.epsilon, "0 <= epsilon <= 1")
        require(self.q_iterations >= 1, "q_iterations", self.q_iterations, "q_iterations >= 1")
        require(self.optimizer in OPTIMIZERS, "optimizer", self.optimizer, f"one of {list(OPTIMIZERS)}")
        require(self.max_epochs >= 1, "max_epochs", self.max_epochs, "max_epochs >= 1")
        require(self.tolerance >= 0, "tolerance", self.tolerance, "tolerance >= 0")
        require(self.patience >= 1, "patience", self.patience, "patience >= 1")
        require(self.fit_transitions >= 0, "fit_transitions", self.fit_transitions, "0 (all) or a sample size >= 1")
        check_input_scale(self.input_scale)


class NFQ(StepLearner):
    """NFQ with an epsilon-greedy behaviour policy."""

    actions = "discrete"

    @classmethod
    def memory_use(cls, config, observation_space, action_space) -> dict[str, int]:
        return {"hidden": sizes.mlp_bytes(observation_space.shape[0], config.hidden, int(action_space.n))}

    def __init__(self, config: NFQConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        self.config = config
        self.n_actions = int(action_space.n)
        obs_dim = observation_space.shape[0]
        self.rng = np.random.default_rng(seed)
        check_input_scale(config.input_scale, obs_dim)
        self.q = nn.Sequential(
            Standardizer(obs_dim, config.input_scale), mlp(obs_dim, config.hidden, self.n_actions, config.activation)
        )
        self.greedy_values = NumpyForward(self.q)  # the greedy action at every step, in numpy: ~7x cheaper
        self.buffer = TransitionBuffer(obs_dim, (), np.int64)

    def act(self, obs: np.ndarray, explore: bool) -> int:
        if explore and self.rng.random() < self.config.epsilon:
            return int(self.rng.integers(self.n_actions))
        return int(self.greedy_values(obs).argmax())

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        self.buffer.add(obs, action, reward, next_obs, terminated)

    def update(self) -> dict[str, float]:
        config, gamma = self.config, self.config.gamma
        batch = self.buffer.tensors(config.fit_transitions, self.rng)
        actions = batch["actions"].unsqueeze(1)
        standardize, q_network = self.q
        standardize.fit(batch["obs"])
        with torch.no_grad():  # the same in every iteration and epoch: scaled once per update
            inputs, next_inputs = standardize(batch["obs"]), standardize(batch["next_obs"])
        for _ in range(config.q_iterations):
            with torch.no_grad():
                next_value = q_network(next_inputs).max(dim=1).values
                targets = (1 - gamma) * batch["rewards"] + gamma * (1 - batch["terminated"]) * next_value

            def td_loss(targets=targets) -> torch.Tensor:
                return nn.functional.mse_loss(q_network(inputs).gather(1, actions).squeeze(1), targets)

            if config.optimizer == "lbfgs":
                loss, epochs = minimise_lbfgs(td_loss, q_network.parameters(), config.max_epochs)
            else:
                loss, epochs = minimise_rprop(
                    td_loss, q_network.parameters(), config.max_epochs, config.tolerance, config.patience
                )
        losses = {"q_loss": loss, "fit_epochs": float(epochs)}
        check_finite_weights(self.q)
        self.greedy_values = NumpyForward(self.q)
        return losses

    def state_dict(self) -> dict:
        return {"q": self.q.state_dict(), "buffer": self.buffer.state_dict(), "rng": self.rng.bit_generator.state}

    def load_state_dict(self, state: dict) -> None:
        self.q.load_state_dict(state["q"])
        self.greedy_values = NumpyForward(self.q)
        self.buffer.load_state_dict(state["buffer"])
        self.rng.bit_generator.state = state["rng"]
