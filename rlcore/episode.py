"""The one episode loop: the trainer, the rollout workers and evaluation all run episodes here.

It needs numpy and gymnasium only, so that rollout worker processes import neither torch nor a
learner. The caller gives the policy (obs -> action) and, to learn or record, an ``observe``
callback that sees every transition (s, a, r, s', terminated) with the action as the policy
returned it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np

Observe = Callable[[np.ndarray, Any, float, np.ndarray, bool], None]


@dataclass
class Episode:
    """One episode; observations, actions (and SDE's Theta_e) only when recorded, frames when rendered."""

    episode_return: float
    length: int
    success: bool
    observations: np.ndarray | None = None
    actions: np.ndarray | None = None
    rewards: np.ndarray | None = None
    exploration_matrix: np.ndarray | None = None
    frames: list[np.ndarray] = field(default_factory=list)


def run_episode(
    env: gym.Env,
    policy: Callable[[np.ndarray], Any],
    seed: int | None = None,
    observe: Observe | None = None,
    float32_actions: bool = False,
    frame_every: int = 0,
) -> Episode:
    """Reset the env (with ``seed``), act until the episode terminates or is truncated.

    ``float32_actions`` steps the env with the action cast to float32 (the rollouts' flat
    policies compute in float64); ``frame_every=k`` renders the first frame and every k-th step's.
    """
    obs, _ = env.reset(seed=seed)
    frames = [env.render()] if frame_every else []
    episode_return, length = 0.0, 0
    while True:
        action = policy(obs)
        env_action = action.astype(np.float32) if float32_actions else action
        next_obs, reward, terminated, truncated, info = env.step(env_action)
        if observe is not None:
            observe(obs, action, reward, next_obs, terminated)
        episode_return += reward
        length += 1
        if frame_every and length % frame_every == 0:
            frames.append(env.render())
        if terminated or truncated:
            return Episode(float(episode_return), length, bool(info.get("is_success", False)), frames=frames)
        obs = next_obs
