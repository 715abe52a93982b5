"""Wire one experiment together and run it: env + algorithm + logger + trainer -> summary.json.

``run(cfg, run_dir)`` is what ``train.py`` calls for every Hydra job. It resumes from
``checkpoint.pt`` when the run directory has one, does nothing when the run has already finished
(``summary.json`` exists), and returns the metric that sweeps optimise.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import logging
import os
import random
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from threadpoolctl import threadpool_limits

import rlcore
import rlcore.envs  # noqa: F401  (registers the rlcore/* environments)
from rlcore.algos import ALGORITHMS
from rlcore.algos.base import Learner, check_learner_fits_env
from rlcore.config import Experiment, validate
from rlcore.errors import BadInput, ConfigError
from rlcore.logger import RunLogger
from rlcore.provenance import git_commit
from rlcore.rollout import Rollouts
from rlcore.sizes import check_memory
from rlcore.trainer import CHECKPOINT_FILE, Trainer, checkpoint_identity

SUMMARY_FILE = "summary.json"
LOCK_FILE = ".lock"
HPARAM_METRICS = ["eval/mean_reward", "eval/success_rate", "rollout/ep_rew_mean"]
log = logging.getLogger(__name__)


def seed_everything(seed: int) -> None:
    """One seed for python, numpy and torch (environments are seeded by the trainer)."""
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def build(experiment: Experiment) -> tuple[gym.Env, gym.Env, Learner]:
    """The training env, the evaluation env and the learner; raises ConfigError where the learner's
    declared needs (rlcore/algos/base.py) rule the env out, or its config does not fit the env."""
    env = gym.make(experiment.env.id, **experiment.env.make_kwargs(training=True))
    eval_env = gym.make(experiment.env.id, **experiment.env.make_kwargs())
    algo_class, _ = ALGORITHMS[experiment.algo.name]
    try:
        check_learner_fits_env(algo_class, experiment.algo.name, env)
        use = algo_class.memory_use(experiment.algo, env.observation_space, env.action_space)
        check_memory(use, experiment.algo, prefix="algo.")
        env_model = {} if algo_class.env_model == "none" else {"env_model": env.unwrapped}
        algo = algo_class(experiment.algo, env.observation_space, env.action_space, experiment.seed, **env_model)
    except ConfigError:
        env.close()
        eval_env.close()
        raise
    return env, eval_env, algo


def objective(summary: dict, experiment: Experiment) -> float:
    """The number a sweep optimises; an unsolved run counts as ``max_episodes + 1`` episodes."""
    if experiment.optimized_metric == "episodes_to_solve":
        solved_at = summary["episodes_to_solve"]
        return float(solved_at if solved_at is not None else experiment.trainer.max_episodes + 1)
    return float(summary["final_eval_return"])


def flat_group(group: str, node: DictConfig) -> dict:
    """``group/key`` entries of one config group, with values TensorBoard accepts."""
    container = OmegaConf.to_container(node)
    return {
        f"{group}/{key}": value if isinstance(value, (int, float, str, bool)) else str(value)
        for key, value in container.items()
    }


def flat_hparams(cfg: DictConfig) -> dict:
    """``algo/gamma``-style hyperparameters with values TensorBoard accepts."""
    hparams = {"seed": int(cfg.seed)}
    for group in ("algo", "env", "trainer"):
        hparams.update(flat_group(group, cfg[group]))
    return hparams


def run_identity(cfg: DictConfig) -> dict:
    """The settings a resumed run must share with the run that wrote the checkpoint (not the budget)."""
    return {key: value for key, value in flat_hparams(cfg).items() if not key.startswith("trainer/")}


def schema_defaults(experiment: Experiment) -> dict:
    """The identity entries of the algo and env schemas' own defaults."""
    defaults = {}
    for group in ("algo", "env"):
        defaults.update(flat_group(group, OmegaConf.structured(type(getattr(experiment, group)))))
    return defaults


def check_same_run(stored: dict, current: dict, run_dir: Path, defaults: dict) -> None:
    """Refuse to resume with other settings. A key the checkpoint lacks (added to the schema after
    the checkpoint was written) counts as its schema default: the old run ran without it."""
    for key, value in current.items():
        started_with = stored[key] if key in stored else defaults.get(key)
        if started_with != value:
            raise ConfigError(
                key.replace("/", "."),
                value,
                f"{run_dir} was started with {started_with!r}; resume with that value or choose a new hydra.run.dir",
            )


def write_json_atomically(path: Path, data: dict) -> None:
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(data, indent=2) + "\n")
    os.replace(tmp, path)


def seed_run_dirs(cfg: DictConfig, run_dir: Path) -> dict[int, Path]:
    """Where a job's runs go: ``run_dir`` itself, or ``run_dir/seed<k>`` for each of ``seeds_per_job`` seeds."""
    if cfg.seeds_per_job == 1:
        return {int(cfg.seed): Path(run_dir)}
    seeds = range(cfg.seed, cfg.seed + cfg.seeds_per_job)
    return {seed: Path(run_dir) / f"seed{seed}" for seed in seeds}


def run_seeds(cfg: DictConfig, run_dir: Path) -> float:
    """A job: one run, or ``seeds_per_job`` runs (``run_dir/seed<k>``) and the mean of their metrics."""
    if cfg.seeds_per_job == 1:
        return run(cfg, run_dir)
    metrics = []
    for seed, seed_dir in seed_run_dirs(cfg, run_dir).items():
        seed_cfg = cfg.copy()
        seed_cfg.seed = seed
        metrics.append(run(seed_cfg, seed_dir))
    mean = float(np.mean(metrics))
    log.info(f"mean {cfg.optimized_metric} over seeds {cfg.seed}-{cfg.seed + cfg.seeds_per_job - 1}: {mean:g}")
    return mean


@contextlib.contextmanager
def run_dir_lock(run_dir: Path):
    """One process at a time trains in a run dir; a second one is refused. The lock (``fcntl``)
    goes with the process that holds it, however it ends."""
    run_dir.mkdir(parents=True, exist_ok=True)
    with open(run_dir / LOCK_FILE, "a+") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            lock.seek(0)
            holder = lock.read().strip() or "?"
            raise BadInput(
                f"another process (pid {holder}) is training in {run_dir}; wait for it or choose another hydra.run.dir"
            ) from None
        lock.seek(0)
        lock.truncate()
        lock.write(f"{os.getpid()}\n")
        lock.flush()
        yield


def read_summary(summary_path: Path) -> dict | None:
    """A finished run's summary; one that cannot be read is moved aside (``summary.json.unreadable``)
    and the run goes on from its checkpoint, which writes it again."""
    try:
        summary = json.loads(summary_path.read_text())
        if isinstance(summary, dict) and {"episodes_to_solve", "final_eval_return"} <= summary.keys():
            return summary
    except (ValueError, UnicodeDecodeError):
        pass
    aside = summary_path.with_name(summary_path.name + ".unreadable")
    os.replace(summary_path, aside)
    log.warning(f"{summary_path} cannot be read; it is kept as {aside.name}, and the run goes on from its checkpoint")
    return None


def run(cfg: DictConfig, run_dir: Path) -> float:
    experiment = validate(cfg)
    run_dir = Path(run_dir)
    with run_dir_lock(run_dir):
        return train_in(cfg, experiment, run_dir)


def train_in(cfg: DictConfig, experiment: Experiment, run_dir: Path) -> float:
    """The run in ``run_dir``: nothing if it has finished, a resume if it has a checkpoint."""
    summary_path = run_dir / SUMMARY_FILE
    summary = read_summary(summary_path) if summary_path.exists() else None
    if summary is not None:
        log.info(f"{run_dir} has finished already (summary.json); nothing to do")
        return objective(summary, experiment)

    identity = run_identity(cfg)
    if (run_dir / CHECKPOINT_FILE).exists():
        check_same_run(checkpoint_identity(run_dir / CHECKPOINT_FILE), identity, run_dir, schema_defaults(experiment))
    torch.set_num_threads(experiment.trainer.torch_threads)
    # numpy's BLAS as well: its default of one thread per CPU in each of two runs side by side (a
    # sweep's jobs, a benchmark's) made LSPI's fit on the bicycle 5x slower (docs/benchmarks.md)
    threadpool_limits(experiment.trainer.torch_threads)
    seed_everything(experiment.seed)
    env, eval_env, algo = build(experiment)
    with contextlib.ExitStack() as closing:  # every exit path closes the envs, the workers and the logger
        closing.callback(env.close)
        closing.callback(eval_env.close)
        rollouts = None
        if algo.kind == "episodic":
            rollouts = Rollouts(
                experiment.env.id, experiment.env.make_kwargs(), algo.layout, experiment.trainer.rollout_workers
            )
            closing.callback(rollouts.close)
        trainer = Trainer(env, eval_env, algo, experiment.trainer, run_dir, experiment.seed, rollouts, identity)
        resume_step = None
        if trainer.checkpoint_path.exists():
            trainer.load_checkpoint()
            resume_step = trainer.progress.steps
            log.info(f"resuming from {trainer.checkpoint_path} at episode {trainer.progress.episodes}")
        logger = RunLogger(run_dir, resume_step)
        closing.callback(logger.close)
        if resume_step is None:
            logger.log_hparams(flat_hparams(cfg), HPARAM_METRICS)
        progress = trainer.fit(logger)

    summary = {
        "algo": experiment.algo.name,
        "env": experiment.env.name,
        "task": experiment.env.task,
        "actions": experiment.env.actions,
        "seed": experiment.seed,
        "episodes_to_solve": progress.episodes_to_solve,
        "episodes_to_converge": progress.episodes_to_converge,
        "total_episodes": progress.episodes,
        "total_steps": progress.steps,
        "training_successes": progress.training_successes,
        "iterations": progress.iterations,
        "final_eval_return": progress.last_eval_return,
        "wall_time_s": round(progress.wall_time_s, 3),
        "rlcore_version": rlcore.__version__,
        "commit": git_commit(),
    }
    write_json_atomically(summary_path, summary)
    solved = f"solved after {progress.episodes_to_solve} episodes" if progress.episodes_to_solve else "not solved"
    log.info(f"{solved}; final greedy return {progress.last_eval_return:.1f}; {progress.episodes} episodes in total")
    return objective(summary, experiment)
