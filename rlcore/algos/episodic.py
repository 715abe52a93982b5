"""What episodic policy search shares: the policy settings, layouts and initial parameters.

The learners derive from :class:`~rlcore.algos.base.EpisodicLearner` (ask / tell).

Policies are linear (``policy=linear``: a = W s + b, the paper's controller with no hidden
layer), tanh MLPs (``policy=mlp``), given as one flat parameter vector (rlcore/rollout.py), or
dynamic motor primitives (``policy=dmp``, rlcore/dmp.py): open-loop, one DMP per joint, whose
weights start from an imitation of the environment's demonstration.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np

from rlcore.dmp import DEMONSTRATIONS, DMPLayout, DynamicMotorPrimitives
from rlcore.episode import Episode
from rlcore.errors import check_hidden_layers, require
from rlcore.rollout import PolicyLayout

POLICIES = ("linear", "mlp", "dmp")


@dataclass
class PolicySearchConfig:
    """Policy settings shared by every episodic algorithm's config."""

    policy: str = "linear"
    hidden: list[int] = field(default_factory=lambda: [16])
    basis_functions: int = 31
    demonstration: str = "ball_in_cup"

    def __post_init__(self):
        require(self.policy in POLICIES, "policy", self.policy, f"one of {list(POLICIES)}")
        check_hidden_layers("hidden", self.hidden)
        require(self.basis_functions >= 2, "basis_functions", self.basis_functions, "basis_functions >= 2")
        require(
            self.demonstration in DEMONSTRATIONS,
            "demonstration",
            self.demonstration,
            f"one of {list(DEMONSTRATIONS)}",
        )


def policy_layout(
    config: PolicySearchConfig, observation_space: gym.Space, action_space: gym.Space
) -> PolicyLayout | DMPLayout:
    if config.policy == "dmp":
        return dmp_layout(config, observation_space, action_space)
    hidden = tuple(config.hidden) if config.policy == "mlp" else ()
    return PolicyLayout(observation_space.shape[0], action_space.shape[0], hidden)


def dmp_layout(config: PolicySearchConfig, observation_space: gym.Space, action_space: gym.Space) -> DMPLayout:
    """One DMP per action dimension over the demonstration's duration, its weights fitted to it."""
    dt, trajectory = DEMONSTRATIONS[config.demonstration]()
    require(
        trajectory.shape[1] == action_space.shape[0],
        "algo.demonstration",
        config.demonstration,
        f"it moves {trajectory.shape[1]} joints, the env has {action_space.shape[0]} action dimensions",
    )
    dmp = DynamicMotorPrimitives(
        config.basis_functions, dt * (len(trajectory) - 1), dt, tuple(trajectory[0]), tuple(trajectory[-1])
    )
    return DMPLayout(observation_space.shape[0], dmp, tuple(dmp.imitate(trajectory)))


def initial_parameters(layout: PolicyLayout | DMPLayout, rng: np.random.Generator) -> np.ndarray:
    """A linear policy starts at zero; an MLP at small random weights (zero biases); a DMP at its imitation."""
    if isinstance(layout, DMPLayout):
        return np.array(layout.imitation)
    if not layout.hidden:
        return np.zeros(layout.size)
    theta = []
    for out, inp in layout.layer_shapes:
        theta += [rng.uniform(-1, 1, out * inp) / np.sqrt(inp), np.zeros(out)]
    return np.concatenate(theta)


def episode_returns(episodes: list[Episode]) -> np.ndarray:
    return np.array([episode.episode_return for episode in episodes])
