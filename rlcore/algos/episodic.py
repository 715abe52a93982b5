"""The protocol of episodic policy search, and the settings its algorithms share.

The trainer drives an episodic learner like this (one *iteration*)::

    tasks = algo.ask()                 # parameter vectors (and exploration) to roll out
    episodes = rollouts.run(tasks)     # batched across worker processes, one env seed each
    losses = algo.tell(episodes)       # logged as train/<name>
    ... greedy evaluation of algo.greedy_parameters()

Policies are linear (``policy=linear``: a = W s + b, the paper's controller with no hidden
layer) or tanh MLPs (``policy=mlp``), given as one flat parameter vector (rlcore/rollout.py).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from rlcore.errors import ConfigError, check_hidden_layers, require
from rlcore.rollout import Episode, PolicyLayout, RolloutTask

POLICIES = ("linear", "mlp")


@dataclass
class PolicySearchConfig:
    """Policy settings shared by every episodic algorithm's config."""

    policy: str = "linear"
    hidden: list[int] = field(default_factory=lambda: [16])

    def __post_init__(self):
        require(self.policy in POLICIES, "policy", self.policy, f"one of {list(POLICIES)}")
        check_hidden_layers("hidden", self.hidden)


class EpisodicAlgorithm(Protocol):
    layout: PolicyLayout

    def ask(self) -> list[RolloutTask]: ...

    def tell(self, episodes: list[Episode]) -> dict[str, float]: ...

    def greedy_parameters(self) -> np.ndarray: ...

    def state_dict(self) -> dict[str, Any]: ...

    def load_state_dict(self, state: dict[str, Any]) -> None: ...


def policy_layout(config: PolicySearchConfig, observation_space: gym.Space, action_space: gym.Space) -> PolicyLayout:
    if not isinstance(action_space, gym.spaces.Box):
        raise ConfigError(
            "env.actions", "discrete", f"algo={config.name} needs continuous actions: use env.actions=continuous"
        )
    hidden = tuple(config.hidden) if config.policy == "mlp" else ()
    return PolicyLayout(observation_space.shape[0], action_space.shape[0], hidden)


def initial_parameters(layout: PolicyLayout, rng: np.random.Generator) -> np.ndarray:
    """A linear policy starts at zero; an MLP at small random weights (zero biases)."""
    if not layout.hidden:
        return np.zeros(layout.size)
    theta = []
    for out, inp in layout.layer_shapes:
        theta += [rng.uniform(-1, 1, out * inp) / np.sqrt(inp), np.zeros(out)]
    return np.concatenate(theta)


def episode_returns(episodes: list[Episode]) -> np.ndarray:
    return np.array([episode.episode_return for episode in episodes])
