"""Batched rollouts of many policies, for episodic policy search (FD, PGPE, CMA-ES, REINFORCE, eNAC).

A population of flat parameter vectors is rolled out as whole episodes, split across worker
processes (``workers=2`` uses both cores of a 2-core machine); ``workers=1`` runs the same code in
this process. Each episode carries its own environment seed and exploration seed, so the returns
do not depend on how episodes are split across workers.

The worker processes start only once the rollouts have taken long enough to be worth sharing,
and take a share only once they are ready, so a short run never waits for them. A process that
is itself a pool's worker (a job of Hydra's joblib launcher, say) rolls out in this process
instead, and says so once: its children could not be started there, and its cores are the
pool's already. The workers exit as soon as their parent dies, even by ``kill -9``.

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
import time
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

import rlcore.envs  # noqa: F401  (registers the rlcore/* environments, also in worker processes)
from rlcore.episode import Episode, run_episode
from rlcore.interrupts import interrupts_held

EXPLORATIONS = ("gaussian", "sde")
# Once this process has spent this long rolling out, the workers start (each in about 0.5 s of CPU
# on another core, without holding up this one): a run whose rollouts take less would not win that
# back (a CMA-ES balance run takes about 2 s), and keeps to this process.
START_WORKERS_AFTER_S = 3.0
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
        if not self.hidden:
            ((weight, bias),) = layers
            return linear_policy(weight, bias)
        return lambda obs: self.forward(layers, obs)


def linear_policy(weight: np.ndarray, bias: np.ndarray):
    """obs -> weight @ obs + bias. A policy of one action (the pole-balancing robots') sums in
    python floats, left to right as numpy's dot product of a few numbers does: the same actions,
    1.2 us a step against numpy's 3.0-3.8 on four inputs."""
    if len(weight) != 1:
        return lambda obs: weight @ obs + bias
    first, *rest = weight[0].tolist()
    later_weights = list(enumerate(rest, start=1))
    offset = float(bias[0])

    def act(obs: np.ndarray) -> np.ndarray:
        inputs = obs.tolist()
        total = first * inputs[0]
        for i, w in later_weights:
            total += w * inputs[i]
        return np.array((total + offset,))

    return act


def gaussian_exploration(policy, sigma: np.ndarray, noise_rng: np.random.Generator):
    """obs -> policy(obs) + sigma * N(0, I). With one action in python floats: the same actions
    (a generator draws ``standard_normal()`` and ``standard_normal(1)`` from one stream), 1.9 us a
    step against numpy's 4.3."""
    if len(sigma) != 1:
        return lambda obs: policy(obs) + sigma * noise_rng.standard_normal(len(sigma))
    scale, draw = float(sigma[0]), noise_rng.standard_normal
    return lambda obs: np.array((policy(obs)[0] + scale * draw(),))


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
    act = policy
    if exploration is not None:
        noise_rng = np.random.default_rng(exploration.seed)
        sigma = np.asarray(exploration.sigma)
        if exploration.kind == "gaussian":
            act = gaussian_exploration(policy, sigma, noise_rng)
        else:  # "sde": a = (theta + epsilon) s, epsilon drawn once per episode
            exploration_matrix = noise_rng.standard_normal((layout.obs_dim, layout.action_dim)) * sigma
            exploration_term = linear_policy(exploration_matrix.T, np.zeros(layout.action_dim))

            def act(obs: np.ndarray) -> np.ndarray:
                return policy(obs) + exploration_term(obs)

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


def _serve(connection, env_id: str, env_kwargs: dict, layout: PolicyLayout) -> None:
    """A worker process: says "ready" once its env is made, then rolls out each list of tasks it
    receives and sends back the episodes (or the exception that stopped them)."""
    _exit_with_parent()
    env = gym.make(env_id, **env_kwargs)
    connection.send("ready")
    while True:
        try:
            tasks = connection.recv()
        except EOFError:  # the parent closed its end
            return
        try:
            connection.send([run_task(env, layout, task) for task in tasks])
        except Exception as error:  # the parent re-raises it
            connection.send(error)


def _exit_with_parent() -> None:
    """End this worker as soon as the process that started it is gone."""
    parent = multiprocessing.parent_process()
    threading.Thread(target=lambda: (parent.join(), os._exit(0)), daemon=True).start()


class _Worker:
    """One rollout process, started with ``spawn``: it imports this module, the envs and the main
    script (``train.py`` and ``rlcore.__main__`` import nothing more at the top)."""

    def __init__(self, env_id: str, env_kwargs: dict, layout: PolicyLayout):
        context = multiprocessing.get_context("spawn")
        self.connection, child_end = context.Pipe()
        self.process = context.Process(target=_serve, args=(child_end, env_id, env_kwargs, layout), daemon=True)
        with interrupts_held():  # a Ctrl-C inside the start would leave the child without its start-up data
            self.process.start()
        child_end.close()
        self.ready = False

    def poll_ready(self, timeout: float | None = 0.0) -> bool:
        """Whether the worker has made its env, waiting at most ``timeout`` seconds (None: until it has)."""
        if not self.ready and self.connection.poll(timeout):
            self.ready = self._receive() == "ready"
        return self.ready

    def _receive(self):
        try:
            message = self.connection.recv()
        except EOFError:
            self.process.join(timeout=1.0)
            raise RuntimeError(f"a rollout worker ended (exit code {self.process.exitcode})") from None
        if isinstance(message, Exception):
            raise message
        return message

    def submit(self, tasks: list[RolloutTask]) -> None:
        self.connection.send(tasks)

    def result(self) -> list[Episode]:
        return self._receive()

    def close(self) -> None:
        self.connection.close()
        self.process.terminate()
        self.process.join()


class Rollouts:
    """Rolls out populations of policies on ``workers`` processes: this one and ``workers - 1`` others.

    The other processes start only once this one has spent ``start_workers_after_s`` seconds
    rolling out, and each takes a share of a population only once it is ready: a short run never
    waits for a worker, and never pays for one.
    """

    def __init__(
        self,
        env_id: str,
        env_kwargs: dict,
        layout: PolicyLayout,
        workers: int = 1,
        start_workers_after_s: float = START_WORKERS_AFTER_S,
    ):
        self.env_id, self.env_kwargs, self.layout = env_id, env_kwargs, layout
        self.workers = workers
        self.start_workers_after_s = start_workers_after_s
        self._started: list[_Worker] = []
        self._seconds_alone = 0.0  # rolling out in this process before the workers were ready
        self._env = gym.make(env_id, **env_kwargs)
        if workers > 1 and multiprocessing.parent_process() is not None:
            log.info(f"rollouts run in this process: it is a pool's worker itself (rollout_workers={workers} unused)")
            self.workers = 1
        elif workers > (cpus := len(os.sched_getaffinity(0))):
            self.workers = cpus
            log.info(f"rollouts run on {self.workers} processes, one per CPU (rollout_workers={workers})")

    @property
    def started_workers(self) -> int:
        """How many worker processes have been started so far."""
        return len(self._started)

    def start_workers(self, wait: bool = False) -> None:
        """Start the ``workers - 1`` other processes (if not yet); ``wait`` until they are ready."""
        if not self._started:
            self._started = [_Worker(self.env_id, self.env_kwargs, self.layout) for _ in range(self.workers - 1)]
            log.info(f"rollouts shared from now on with {len(self._started)} worker process(es)")
        if wait:
            for worker in self._started:
                worker.poll_ready(timeout=None)

    def run(self, tasks: list[RolloutTask]) -> list[Episode]:
        """Episodes in the order of ``tasks``."""
        ready = [worker for worker in self._started if worker.poll_ready()]
        if not ready:
            start = time.perf_counter()
            episodes = [run_task(self._env, self.layout, task) for task in tasks]
            self._seconds_alone += time.perf_counter() - start
            if self.workers > 1 and self._seconds_alone >= self.start_workers_after_s:
                self.start_workers()
            return episodes
        # Interleaved shares balance long and short episodes; this process rolls out the first.
        shares = len(ready) + 1
        chunks = [tasks[i::shares] for i in range(shares)]
        for worker, chunk in zip(ready, chunks[1:], strict=True):
            worker.submit(chunk)
        results = [[run_task(self._env, self.layout, task) for task in chunks[0]]]
        results += [worker.result() for worker in ready]
        episodes: list[Episode] = [None] * len(tasks)  # type: ignore[list-item]
        for i, chunk in enumerate(results):
            episodes[i::shares] = chunk
        return episodes

    def close(self) -> None:
        for worker in self._started:
            worker.close()
        self._started = []
        self._env.close()
