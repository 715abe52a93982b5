"""Batched rollouts of many policies, for episodic policy search (FD, PGPE, CMA-ES, REINFORCE, eNAC).

A population of flat parameter vectors is rolled out as whole episodes, split across worker
processes (``workers=2`` uses both cores of a 2-core machine); ``workers=1`` runs the same code in
this process. Each episode carries its own environment seed and exploration seed, so the returns
do not depend on how episodes are split across workers.

A process that is itself a pool's worker (a job of Hydra's joblib launcher, say) rolls out in
this process instead, and says so once: its children could not be started there, and its cores
are the pool's already. The workers exit as soon as their parent dies, even by ``kill -9``.

Policies are evaluated here in numpy from the flat vector (``PolicyLayout``), so that worker
processes need neither torch nor a copy of a network: the layout is the one of
``torch.nn.utils.parameters_to_vector`` on the matching torch module (rlcore/policies.py).

Exploration (seed 000 p.21, p.29), per episode:
  * ``gaussian``: a_t = f(s_t; theta) + eps_t,        eps_t ~ N(0, diag(sigma^2)) at every step
  * ``sde``:      a_t = f(s_t; theta) + Theta_e^T s_t, Theta_e ~ N(0, sigma^2) drawn once per episode
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import threading
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

import rlcore.envs  # noqa: F401  (registers the rlcore/* environments, also in worker processes)
from rlcore.episode import Episode, run_episode

EXPLORATIONS = ("gaussian", "sde")
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PolicyLayout:
    """Shapes of a linear (``hidden=()``) or tanh-MLP policy a = f(s; theta), theta a flat vector."""

    obs_dim: int
    action_dim: int
    hidden: tuple[int, ...] = ()

    @property
    def layer_shapes(self) -> list[tuple[int, int]]:
        widths = [self.obs_dim, *self.hidden, self.action_dim]
        return [(widths[i + 1], widths[i]) for i in range(len(widths) - 1)]

    @property
    def size(self) -> int:
        return sum(out * (inp + 1) for out, inp in self.layer_shapes)

    def layers(self, theta: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """Split theta into (weight, bias) per layer, in torch's parameter order."""
        layers, start = [], 0
        for out, inp in self.layer_shapes:
            weight = theta[start : start + out * inp].reshape(out, inp)
            start += out * inp
            layers.append((weight, theta[start : start + out]))
            start += out
        return layers

    def forward(self, layers: list[tuple[np.ndarray, np.ndarray]], obs: np.ndarray) -> np.ndarray:
        hidden = obs
        for weight, bias in layers[:-1]:
            hidden = np.tanh(weight @ hidden + bias)
        weight, bias = layers[-1]
        return weight @ hidden + bias

    def policy(self, theta: np.ndarray):
        """The policy of one episode, obs -> action (a DMP layout's is time-indexed: rlcore/dmp.py)."""
        layers = self.layers(theta)
        return lambda obs: self.forward(layers, obs)


@dataclass(frozen=True)
class Exploration:
    """Noise added to the policy's action in one episode; ``sigma`` per action dimension."""

    kind: str
    sigma: tuple[float, ...]
    seed: int


@dataclass(frozen=True)
class RolloutTask:
    """One episode to roll out; the trainer fills in ``env_seed``."""

    theta: np.ndarray
    exploration: Exploration | None = None
    record: bool = False
    env_seed: int | None = None


def run_task(env: gym.Env, layout: PolicyLayout, task: RolloutTask) -> Episode:
    """Roll out a = f(s; theta) (+ exploration noise) for one whole episode (rlcore/episode.py)."""
    policy = layout.policy(np.asarray(task.theta, dtype=np.float64))
    exploration = task.exploration
    if exploration is not None:
        noise_rng = np.random.default_rng(exploration.seed)
        sigma = np.asarray(exploration.sigma)
        if exploration.kind == "sde":
            exploration_matrix = noise_rng.standard_normal((layout.obs_dim, layout.action_dim)) * sigma

    def act(obs: np.ndarray) -> np.ndarray:
        action = policy(obs)
        if exploration is None:
            return action
        if exploration.kind == "gaussian":
            return action + sigma * noise_rng.standard_normal(layout.action_dim)
        return action + exploration_matrix.T @ obs

    observations, actions, rewards = [], [], []

    def record(obs, action, reward, next_obs, terminated) -> None:
        observations.append(obs)
        actions.append(action)
        rewards.append(reward)

    episode = run_episode(env, act, task.env_seed, record if task.record else None, float32_actions=True)
    if task.record:
        episode.observations = np.asarray(observations)
        episode.actions = np.asarray(actions)
        episode.rewards = np.asarray(rewards)
        if exploration is not None and exploration.kind == "sde":
            episode.exploration_matrix = exploration_matrix
    return episode


_worker_env: gym.Env | None = None
_worker_layout: PolicyLayout | None = None


def _init_worker(env_id: str, env_kwargs: dict, layout: PolicyLayout) -> None:
    global _worker_env, _worker_layout
    _exit_with_parent()
    _worker_env = gym.make(env_id, **env_kwargs)
    _worker_layout = layout


def _exit_with_parent() -> None:
    """End this worker as soon as the process that started it is gone."""
    parent = multiprocessing.parent_process()
    threading.Thread(target=lambda: (parent.join(), os._exit(0)), daemon=True).start()


def _run_chunk(tasks: list[RolloutTask]) -> list[Episode]:
    return [run_task(_worker_env, _worker_layout, task) for task in tasks]


class Rollouts:
    """Rolls out populations of policies on ``workers`` processes: this one and ``workers - 1`` others."""

    def __init__(self, env_id: str, env_kwargs: dict, layout: PolicyLayout, workers: int = 1):
        self.layout = layout
        self.workers = workers
        self._pool = None
        self._env = gym.make(env_id, **env_kwargs)
        if workers > 1 and multiprocessing.parent_process() is not None:
            log.info(f"rollouts run in this process: it is a pool's worker itself (rollout_workers={workers} unused)")
            self.workers = 1
        if self.workers > 1:
            self._pool = ProcessPoolExecutor(
                max_workers=workers - 1,
                mp_context=multiprocessing.get_context("spawn"),
                initializer=_init_worker,
                initargs=(env_id, env_kwargs, layout),
            )

    def run(self, tasks: list[RolloutTask]) -> list[Episode]:
        """Episodes in the order of ``tasks``."""
        if self._pool is None:
            return [run_task(self._env, self.layout, task) for task in tasks]
        # Interleaved chunks balance long and short episodes; this process rolls out the first.
        chunks = [tasks[i :: self.workers] for i in range(self.workers)]
        futures = [self._pool.submit(_run_chunk, chunk) for chunk in chunks[1:]]
        results = [[run_task(self._env, self.layout, task) for task in chunks[0]]]
        results += [future.result() for future in futures]
        episodes: list[Episode] = [None] * len(tasks)  # type: ignore[list-item]
        for i, chunk in enumerate(results):
            episodes[i :: self.workers] = chunk
        return episodes

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown()
        self._env.close()
