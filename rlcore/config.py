"""Config schemas (dataclasses registered in Hydra's ConfigStore) and their validation.

Every YAML file of a config group starts from its schema (``defaults: [/schema/<group>/<name>@_here_]``),
so Hydra rejects unknown keys and wrong types while composing; ``validate`` then builds the typed
objects, whose ``__post_init__`` checks ranges, and checks the algorithm against the environment.
"""

from __future__ import annotations

import functools
import math
import os
from dataclasses import dataclass, field, fields
from typing import Any

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING, DictConfig, OmegaConf

from rlcore.algos import ALGORITHMS
from rlcore.dmp import DEMONSTRATION_ENVS
from rlcore.envs import ball_in_cup, bicycle, gridworld, polecar
from rlcore.envs.cartpole import ACTIONS, OBSERVATIONS, TASKS
from rlcore.errors import ConfigError, UnknownKeyError, require
from rlcore.sizes import FLOAT64, check_memory

OPTIMIZED_METRICS = ("episodes_to_solve", "final_eval_return")
MAX_ROLLOUT_WORKERS = 1024  # rlcore/rollout.py starts at most one per CPU of the machine it runs on
MAX_SEED = 2**32 - 1  # numpy's legacy seed range (np.random.seed), which every seed of a job must fit


def usable_cpus() -> int:
    """The CPUs this process may run on (its affinity, which a cluster's job sets)."""
    return len(os.sched_getaffinity(0))


@dataclass
class TrainerConfig:
    max_episodes: int = 300
    episodes_per_iteration: int = 5
    eval_every: int = 1
    eval_episodes: int = 5
    stop_when_solved: bool = True
    stop_when_converged: bool = False
    eval_stop_at_failure: bool = False
    eval_after_solved: bool = True
    eval_success_threshold: float = 1.0
    checkpoint_every: int = 1
    checkpoint_interval_s: float = 0.0
    progress: bool = True
    torch_threads: int = 1
    rollout_workers: int = 2
    convergence_test: str = "return_change"
    convergence_window: int = 10
    convergence_threshold: float = 0.01

    def __post_init__(self):
        for key in (
            "max_episodes",
            "episodes_per_iteration",
            "eval_every",
            "eval_episodes",
            "checkpoint_every",
            "torch_threads",
            "rollout_workers",
            "convergence_window",
        ):
            require(getattr(self, key) >= 1, key, getattr(self, key), f"{key} >= 1")
        cpus = usable_cpus()
        threads = self.torch_threads
        require(threads <= cpus, "torch_threads", threads, f"at most the {cpus} CPUs of this process")
        require(
            self.rollout_workers <= MAX_ROLLOUT_WORKERS,
            "rollout_workers",
            self.rollout_workers,
            f"at most {MAX_ROLLOUT_WORKERS} (a run starts no more than one per CPU)",
        )
        require(
            self.convergence_test == "return_change" or self.convergence_test.startswith("train/"),
            "convergence_test",
            self.convergence_test,
            "return_change, or train/<a metric the learner logs>, e.g. train/gradient_norm",
        )
        require(self.convergence_threshold >= 0, "convergence_threshold", self.convergence_threshold, ">= 0")
        require(
            math.isfinite(self.checkpoint_interval_s) and self.checkpoint_interval_s >= 0,
            "checkpoint_interval_s",
            self.checkpoint_interval_s,
            "seconds >= 0 (0: a checkpoint every checkpoint_every iterations)",
        )
        require(
            0 < self.eval_success_threshold <= 1,
            "eval_success_threshold",
            self.eval_success_threshold,
            "0 < eval_success_threshold <= 1 (the fraction of evaluation episodes that must succeed)",
        )


def check_force_actions(env) -> None:
    """The keys the cart-pole and the pole-balancing car share: their actions (a 10 N force, or a
    choice among ``discrete_forces``) and episode length."""
    require(env.actions in ACTIONS, "actions", env.actions, f"one of {list(ACTIONS)}")
    require(len(env.discrete_forces) >= 2, "discrete_forces", list(env.discrete_forces), "at least two forces")
    forces_fit = all(abs(f) <= 10 for f in env.discrete_forces)
    require(forces_fit, "discrete_forces", list(env.discrete_forces), "forces within the motor's +-10 N")
    require(env.max_episode_steps >= 1, "max_episode_steps", env.max_episode_steps, "max_episode_steps >= 1")


def force_action_kwargs(env) -> dict[str, Any]:
    """The ``gymnasium.make`` arguments of the keys of :func:`check_force_actions` and the task."""
    kwargs = {"task": env.task, "actions": env.actions, "discrete_forces": tuple(env.discrete_forces)}
    return {**kwargs, "max_episode_steps": env.max_episode_steps}


@dataclass
class CartPoleConfig:
    """``rlcore/CartPole-v0``; the keys other than ``name`` and ``id`` go to ``gymnasium.make``."""

    name: str = "cartpole"
    id: str = "rlcore/CartPole-v0"
    task: str = "balance"
    actions: str = "continuous"
    discrete_forces: list[float] = field(default_factory=lambda: [-10.0, 0.0, 10.0])
    max_episode_steps: int = 1000
    train_start_spread: list[float] = field(default_factory=list)
    observation: str = "angle"

    def __post_init__(self):
        require(self.task in TASKS, "task", self.task, f"one of {list(TASKS)}")
        require(self.observation in OBSERVATIONS, "observation", self.observation, f"one of {list(OBSERVATIONS)}")
        check_force_actions(self)
        require(
            len(self.train_start_spread) in (0, 4) and all(h >= 0 for h in self.train_start_spread),
            "train_start_spread",
            list(self.train_start_spread),
            "empty (the task's start) or 4 half-widths >= 0 for [x, theta, x_dot, theta_dot]",
        )

    def make_kwargs(self, training: bool = False) -> dict[str, Any]:
        """The env's arguments; the training env of a step-based learner also gets ``train_start_spread``."""
        kwargs = {**force_action_kwargs(self), "observation": self.observation}
        if training and self.train_start_spread:
            kwargs["start_spread"] = tuple(self.train_start_spread)
        return kwargs


@dataclass
class GridWorldConfig:
    """``rlcore/GridWorld-v0``, a finite MDP with a goal and a fire pit; ``actions`` is always discrete."""

    name: str = "gridworld"
    id: str = "rlcore/GridWorld-v0"
    task: str = "corner"
    actions: str = "discrete"
    size: int = 15
    slip: float = 0.0
    max_episode_steps: int = 200

    def __post_init__(self):
        require(self.task in gridworld.TASKS, "task", self.task, f"one of {list(gridworld.TASKS)}")
        require(self.actions == "discrete", "actions", self.actions, "the gridworld has discrete actions only")
        require(self.size >= 3, "size", self.size, "size >= 3")
        states = self.size**2
        check_memory({"size": states * len(gridworld.MOVES) * states * FLOAT64}, self)  # its model P[s, a, s']
        require(0 <= self.slip <= 1, "slip", self.slip, "0 <= slip <= 1")
        require(self.max_episode_steps >= 1, "max_episode_steps", self.max_episode_steps, "max_episode_steps >= 1")

    def make_kwargs(self, training: bool = False) -> dict[str, Any]:
        return {"size": self.size, "slip": self.slip, "task": self.task, "max_episode_steps": self.max_episode_steps}


@dataclass
class PoleCarConfig:
    """``rlcore/PoleCar-v0``, the pole-balancing car on a floor (no rail); the cart-pole's interface."""

    name: str = "polecar"
    id: str = "rlcore/PoleCar-v0"
    task: str = "balance"
    actions: str = "continuous"
    discrete_forces: list[float] = field(default_factory=lambda: [-10.0, 0.0, 10.0])
    max_episode_steps: int = 1000
    timestep: float = 0.01

    def __post_init__(self):
        require(self.task == "balance", "task", self.task, "the pole-balancing car has one task: balance")
        check_force_actions(self)
        require(
            polecar.steps_per_action(self.timestep) > 0,
            "timestep",
            self.timestep,
            "a physics step in s that divides the 0.02 s control period (e.g. 0.01, 0.002)",
        )

    def make_kwargs(self, training: bool = False) -> dict[str, Any]:
        return {**force_action_kwargs(self), "timestep": self.timestep}


@dataclass
class StandUpConfig:
    """``rlcore/StandUp-v0``, the stand-up leg; one task and continuous torques only."""

    name: str = "standup"
    id: str = "rlcore/StandUp-v0"
    task: str = "standup"
    actions: str = "continuous"
    start_noise: float = 0.02
    max_episode_steps: int = 250

    def __post_init__(self):
        require(self.task == "standup", "task", self.task, "the stand-up leg has one task: standup")
        require(self.actions == "continuous", "actions", self.actions, "the stand-up leg has continuous torques only")
        require(0 <= self.start_noise <= 0.5, "start_noise", self.start_noise, "0 <= start_noise <= 0.5 (rad)")
        require(self.max_episode_steps >= 1, "max_episode_steps", self.max_episode_steps, "max_episode_steps >= 1")

    def make_kwargs(self, training: bool = False) -> dict[str, Any]:
        return {"start_noise": self.start_noise, "max_episode_steps": self.max_episode_steps}


@dataclass
class BallInCupConfig:
    """``rlcore/BallInCup-v0``, the arm with a cup and a ball on a string: ``catch`` (the easy,
    deterministic variant) or ``catch_noisy`` (noisy starts); continuous actions."""

    name: str = "ball_in_cup"
    id: str = "rlcore/BallInCup-v0"
    task: str = "catch"
    actions: str = "continuous"
    max_episode_steps: int = 250

    def __post_init__(self):
        require(self.task in ball_in_cup.TASKS, "task", self.task, f"one of {list(ball_in_cup.TASKS)}")
        require(self.actions == "continuous", "actions", self.actions, "the arm takes continuous accelerations only")
        demonstration_steps = round(ball_in_cup.DEMONSTRATION_DURATION / ball_in_cup.CONTROL_PERIOD)
        require(
            self.max_episode_steps >= demonstration_steps,
            "max_episode_steps",
            self.max_episode_steps,
            f"at least {demonstration_steps} (the demonstration's length)",
        )

    def make_kwargs(self, training: bool = False) -> dict[str, Any]:
        return {"task": self.task, "max_episode_steps": self.max_episode_steps}


@dataclass
class BicycleConfig:
    """``rlcore/Bicycle-v0``, Randløv & Alstrøm's bicycle; 5 discrete actions only.

    The training env of a step-based learner starts from ``train_start_spread`` and cuts its
    episodes at ``train_max_episode_steps`` (Lagoudakis & Parr's short random episodes); evaluation
    episodes start upright and last ``max_episode_steps``."""

    name: str = "bicycle"
    id: str = "rlcore/Bicycle-v0"
    task: str = "balance"
    actions: str = "discrete"
    max_episode_steps: int = 72000
    lean_reward: float = bicycle.LEAN_REWARD
    progress_reward: float = bicycle.PROGRESS_REWARD
    train_start_spread: list[float] = field(default_factory=list)
    train_max_episode_steps: int = 0

    def __post_init__(self):
        require(self.task in bicycle.TASKS, "task", self.task, f"one of {list(bicycle.TASKS)}")
        require(self.actions == "discrete", "actions", self.actions, "the bicycle has discrete actions only")
        require(self.max_episode_steps >= 1, "max_episode_steps", self.max_episode_steps, "max_episode_steps >= 1")
        require(
            len(self.train_start_spread) in (0, 5) and all(h >= 0 for h in self.train_start_spread),
            "train_start_spread",
            list(self.train_start_spread),
            "empty (upright, at rest) or 5 half-widths >= 0 for [omega, omega_dot, theta, theta_dot, heading]",
        )
        require(
            self.train_max_episode_steps >= 0,
            "train_max_episode_steps",
            self.train_max_episode_steps,
            "train_max_episode_steps >= 0 (0: max_episode_steps)",
        )

    def make_kwargs(self, training: bool = False) -> dict[str, Any]:
        kwargs: dict[str, Any] = {
            "task": self.task,
            "max_episode_steps": self.max_episode_steps,
            "lean_reward": self.lean_reward,
            "progress_reward": self.progress_reward,
        }
        if training and self.train_start_spread:
            kwargs["start_spread"] = tuple(self.train_start_spread)
        if training and self.train_max_episode_steps:
            kwargs["max_episode_steps"] = self.train_max_episode_steps
        return kwargs


ENVIRONMENTS = {
    "cartpole": CartPoleConfig,
    "polecar": PoleCarConfig,
    "gridworld": GridWorldConfig,
    "standup": StandUpConfig,
    "ball_in_cup": BallInCupConfig,
    "bicycle": BicycleConfig,
}


@dataclass
class TrainConfig:
    algo: Any = MISSING
    env: Any = MISSING
    trainer: TrainerConfig = field(default_factory=TrainerConfig)
    seed: int = 0
    optimized_metric: str = "episodes_to_solve"
    seeds_per_job: int = 1


@functools.cache
def register_schemas() -> None:
    """Store every schema under ``schema/<group>/<name>`` for the YAML files to extend (once a process)."""
    store = ConfigStore.instance()
    store.store(name="train", node=TrainConfig, group="schema")
    store.store(name="default", node=TrainerConfig, group="schema/trainer")
    for name, (_, config_class) in ALGORITHMS.items():
        store.store(name=name, node=config_class, group="schema/algo")
    for name, config_class in ENVIRONMENTS.items():
        store.store(name=name, node=config_class, group="schema/env")


@dataclass
class Experiment:
    """A validated configuration: typed objects for every group."""

    algo: Any
    env: Any
    trainer: TrainerConfig
    seed: int
    optimized_metric: str
    seeds_per_job: int = 1


def validate(cfg: DictConfig) -> Experiment:
    """Typed, range-checked objects from a composed config; raises :class:`ConfigError`."""
    _reject_unknown_keys("", cfg, TrainConfig, ignore={"hydra"})
    groups = {}
    for group in ("algo", "env", "trainer"):
        _reject_non_finite(group, cfg[group])
        try:
            groups[group] = OmegaConf.to_object(cfg[group])
        except ConfigError as error:
            raise error.under(group) from None
        _reject_unknown_keys(f"{group}.", cfg[group], type(groups[group]))
    _reject_changed_identity(groups["algo"], groups["env"])
    require(cfg.seeds_per_job >= 1, "seeds_per_job", cfg.seeds_per_job, "seeds_per_job >= 1")
    require(cfg.seed >= 0, "seed", cfg.seed, "seed >= 0")
    last_seed = cfg.seed + cfg.seeds_per_job - 1
    require(last_seed <= MAX_SEED, "seed", cfg.seed, f"seed + seeds_per_job - 1 <= {MAX_SEED} (numpy's seed range)")
    require(
        cfg.optimized_metric in OPTIMIZED_METRICS,
        "optimized_metric",
        cfg.optimized_metric,
        f"one of {OPTIMIZED_METRICS}",
    )
    if getattr(groups["algo"], "policy", None) == "dmp":
        require(
            DEMONSTRATION_ENVS[groups["algo"].demonstration] == groups["env"].name,
            "algo.demonstration",
            groups["algo"].demonstration,
            f"it is a demonstration for env={DEMONSTRATION_ENVS[groups['algo'].demonstration]}, "
            f"not env={groups['env'].name}: "
            "use that env, or algo.policy=linear",
        )
    return Experiment(
        seed=int(cfg.seed), optimized_metric=cfg.optimized_metric, seeds_per_job=int(cfg.seeds_per_job), **groups
    )


def _reject_non_finite(group: str, node: DictConfig) -> None:
    """No setting of rlcore is meaningful at NaN or infinity: refuse them before any range check,
    which ``inf`` would pass (``> 0``) and NaN would slip by (every comparison is false)."""
    for key, value in node.items():
        is_list = OmegaConf.is_list(value)
        items = list(value) if is_list else [value]
        if any(isinstance(item, float) and not math.isfinite(item) for item in items):
            raise ConfigError(f"{group}.{key}", items if is_list else value, "a finite number (not nan or inf)")


def _reject_changed_identity(algo, env) -> None:
    """``name`` and ``id`` are set by the chosen group file (``algo=...``, ``env=...``), not by hand."""
    require(
        ALGORITHMS.get(algo.name, (None, None))[1] is type(algo),
        "algo.name",
        algo.name,
        "choose the algorithm with algo=<name>",
    )
    require(ENVIRONMENTS.get(env.name) is type(env), "env.name", env.name, "choose the env with env=<name>")
    default_id = next(f.default for f in fields(env) if f.name == "id")
    require(env.id == default_id, "env.id", env.id, f"env={env.name} is {default_id}: choose the env with env=<name>")


def _reject_unknown_keys(prefix: str, node: DictConfig, schema: type, ignore: frozenset = frozenset()) -> None:
    """Keys added with ``+key=value`` get past Hydra's struct check; refuse them here."""
    allowed = [f.name for f in fields(schema)]
    for key in node:
        if key not in allowed and key not in ignore:
            raise UnknownKeyError(f"{prefix}{key}", node[key], ", ".join(a for a in allowed if a not in ("name", "id")))
