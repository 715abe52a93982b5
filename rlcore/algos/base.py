"""The learner contract: two base classes that every algorithm derives from, and what they share.

A learner declares what it is and what it needs as class attributes, which ``rlcore.run.build``,
the trainer and evaluation read (nothing probes for methods):

* ``kind``: ``"step"`` (:class:`StepLearner`) or ``"episodic"`` (:class:`EpisodicLearner`);
* ``actions``: the action space it needs, ``"discrete"`` or ``"continuous"``;
* ``observations``: ``"continuous"`` (a Box) or ``"any"`` (a Discrete one too);
* ``env_model``: ``"required"``, ``"optional"`` (used where the env has one) or ``"none"``: whether
  it reads the env's transition tables (rlcore/mdp.py), passed as ``env_model=``.

The trainer drives a step-based or batch learner like this (one *iteration*)::

    for each of trainer.episodes_per_iteration episodes:
        algo.start_episode(explore=True)
        a = algo.act(s, explore=True); step the env; algo.observe(s, a, r, s', terminated)
    losses = algo.update()            # logged as train/<name>
    ... algo.start_episode(explore=False); algo.act(s, explore=False)    # greedy evaluation

and an episodic policy-search learner like this::

    tasks = algo.ask()                 # parameter vectors (and exploration) to roll out
    episodes = rollouts.run(tasks)     # batched across worker processes, one env seed each
    losses = algo.tell(episodes)       # logged as train/<name>
    ... greedy evaluation of algo.greedy_parameters()

``state_dict()`` holds everything needed to resume: networks, collected data, RNG state.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, Any, ClassVar

import gymnasium as gym
import numpy as np
import torch

from rlcore import sizes
from rlcore.errors import ConfigError, TrainingDiverged
from rlcore.mdp import model_of

if TYPE_CHECKING:
    from rlcore.dmp import DMPLayout
    from rlcore.episode import Episode
    from rlcore.rollout import PolicyLayout, RolloutTask


class Learner(ABC):
    """What every learner declares (see the module docstring) and how it is saved."""

    kind: ClassVar[str]
    actions: ClassVar[str]
    observations: ClassVar[str] = "continuous"
    env_model: ClassVar[str] = "none"

    @classmethod
    def memory_use(cls, config, observation_space: gym.Space, action_space: gym.Space) -> dict[str, int]:
        """Bytes its tables, networks or population would take, per setting that sizes them
        (rlcore/sizes.py); checked before the learner is built. Small learners declare none."""
        return {}

    @abstractmethod
    def state_dict(self) -> dict[str, Any]: ...

    @abstractmethod
    def load_state_dict(self, state: dict[str, Any]) -> None: ...


class StepLearner(Learner):
    """Learns from transitions (act / observe) and updates once per iteration."""

    kind = "step"

    def start_episode(self, explore: bool) -> None:
        """Called before the first ``act`` of every episode; a learner with per-episode state
        (the hierarchical one) starts it here."""

    @abstractmethod
    def act(self, obs: np.ndarray, explore: bool) -> Any: ...

    @abstractmethod
    def observe(self, obs: np.ndarray, action: Any, reward: float, next_obs: np.ndarray, terminated: bool) -> None: ...

    @abstractmethod
    def update(self) -> dict[str, float]: ...


class EpisodicLearner(Learner):
    """Searches over a policy's parameters from whole episodes (ask / tell)."""

    kind = "episodic"
    actions = "continuous"
    layout: PolicyLayout | DMPLayout
    square_matrix: ClassVar[bool] = False  # keeps a d x d matrix of the d policy parameters (CMA-ES, NPG, eNAC)

    @classmethod
    def memory_use(cls, config, observation_space, action_space) -> dict[str, int]:
        """The population of parameter vectors, the vectors kept per step, and a d x d matrix."""
        if config.policy == "dmp":  # one DMP per joint: d weights, and the d x d identity of its action_jacobian
            d = action_space.shape[0] * config.basis_functions
            return {"population": config.population * d * sizes.FLOAT64, "basis_functions": d * d * sizes.FLOAT64}
        from rlcore.rollout import PolicyLayout

        hidden = tuple(config.hidden) if config.policy == "mlp" else ()
        d = PolicyLayout(observation_space.shape[0], action_space.shape[0], hidden).size
        policy = d * d if cls.square_matrix else 8 * d
        return {"population": config.population * d * sizes.FLOAT64, "hidden": policy * sizes.FLOAT64}

    @abstractmethod
    def ask(self) -> list[RolloutTask]: ...

    @abstractmethod
    def tell(self, episodes: list[Episode]) -> dict[str, float]: ...

    @abstractmethod
    def greedy_parameters(self) -> np.ndarray: ...


def check_learner_fits_env(learner: type[Learner], name: str, env: gym.Env) -> None:
    """Refuse an env whose model or spaces the learner's declarations rule out (one ConfigError)."""
    env_id = env.spec.id if env.spec is not None else type(env.unwrapped).__name__
    if learner.env_model == "required" and model_of(env.unwrapped) is None:
        raise ConfigError("env", env_id, f"algo={name} needs the env's transition tables: use env=gridworld")
    if learner.actions == "discrete" and not isinstance(env.action_space, gym.spaces.Discrete):
        raise ConfigError("env.actions", "continuous", f"algo={name} needs discrete actions: use env.actions=discrete")
    if learner.actions == "continuous" and not isinstance(env.action_space, gym.spaces.Box):
        raise ConfigError(
            "env.actions", "discrete", f"algo={name} needs continuous actions: use env.actions=continuous"
        )
    if learner.observations == "continuous" and not isinstance(env.observation_space, gym.spaces.Box):
        raise ConfigError("env", env_id, f"algo={name} needs continuous observations; {env_id} has discrete states")


class GreedyPolicy:
    """A trained learner's greedy policy, obs -> action; ``reset()`` before each new episode.

    An episodic learner's is its mean parameters through its layout (a DMP restarts its clock at
    ``reset``), with float32 actions as the rollouts give the env; a step-based learner's is
    ``act(obs, explore=False)`` after ``start_episode(explore=False)``, as in the trainer.
    """

    def __init__(self, learner: Learner):
        self.learner = learner
        self.reset()

    def reset(self) -> None:
        learner = self.learner
        if learner.kind == "episodic":
            parameters_policy = learner.layout.policy(learner.greedy_parameters())
            self._act = lambda obs: np.asarray(parameters_policy(obs), dtype=np.float32)
        else:
            learner.start_episode(explore=False)
            self._act = lambda obs: learner.act(obs, explore=False)

    def __call__(self, obs: np.ndarray) -> Any:
        return self._act(obs)


def check_finite_losses(losses: dict[str, float]) -> None:
    """Raise :class:`TrainingDiverged` if a loss is NaN or infinite (the trainer checks every update)."""
    for name, value in losses.items():
        if not math.isfinite(value):
            raise TrainingDiverged(f"train/{name} became {value}")


def check_finite_weights(*networks: torch.nn.Module) -> None:
    """Raise :class:`TrainingDiverged` if a network weight is NaN or infinite."""
    for network in networks:
        for name, parameter in network.named_parameters():
            if not torch.isfinite(parameter).all():
                raise TrainingDiverged(f"weight {name} became non-finite")
