"""The Python API: ``rlcore.train`` runs one experiment as the CLI does; ``rlcore.load`` gives back
its trained greedy policy.

    result = rlcore.train("algo=nfqca", "env=cartpole", seed=3)
    result.summary["episodes_to_solve"], result.run_dir
    policy = rlcore.load(result.run_dir)
    action = policy(obs)          # policy.reset() before each new episode

``train`` composes the same configs with the same overrides, runs the same checks (raising
:class:`~rlcore.errors.BadInput` with the CLI's one-line message instead of exiting with status 2)
and writes the same run directory: ``.hydra/config.yaml``, ``.hydra/overrides.yaml``,
``train.log``, ``metrics.csv``, TensorBoard events, ``checkpoint.pt`` and ``summary.json``. A run
directory that holds a checkpoint resumes, one that holds a summary is not run again.
"""

from __future__ import annotations

import json
import logging
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import yaml
from hydra.core.hydra_config import HydraConfig
from hydra.core.override_parser.overrides_parser import OverridesParser
from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf.errors import OmegaConfBaseException

from rlcore.algos import ALGORITHMS
from rlcore.algos.base import GreedyPolicy, Learner
from rlcore.cli import check, removed_on_bad_input
from rlcore.config import ENVIRONMENTS, Experiment, TrainConfig, TrainerConfig, validate
from rlcore.errors import BadInput
from rlcore.run import SUMMARY_FILE, build, run_seeds, seed_run_dirs
from rlcore.trainer import CHECKPOINT_FILE, read_checkpoint

LOG_FILE = "train.log"
LOG_FORMAT = "[%(asctime)s][%(name)s][%(levelname)s] - %(message)s"


@dataclass
class Result:
    """What ``train`` returns: the run directory, the summaries of its runs and the sweep metric."""

    run_dir: Path
    summaries: list[dict]
    objective: float

    @property
    def summary(self) -> dict:
        """The summary of a one-seed run (``seeds_per_job=1``, the default)."""
        if len(self.summaries) != 1:
            raise ValueError(f"this job ran {len(self.summaries)} seeds; see result.summaries")
        return self.summaries[0]


def train(*overrides: str, run_dir: str | Path | None = None, **keyword_overrides) -> Result:
    """Train one experiment: ``train("algo=nfqca", "env=cartpole", seed=3)``.

    ``overrides`` are the CLI's ``key=value`` strings; keyword overrides are the same
    (``seed=3``; a dotted key through a dict: ``**{"trainer.max_episodes": 50}``). ``run_dir``
    is the CLI's ``hydra.run.dir``. Raises ``BadInput`` for bad input (nothing is written) and
    ``TrainingDiverged`` when a loss or weight becomes non-finite (the last checkpoint is kept).
    """
    for override in overrides:
        if not isinstance(override, str):
            raise BadInput(f"{override!r} is not an override; write key=value strings, e.g. rlcore.train('seed=3')")
        if override.startswith("-"):
            raise BadInput(
                f"{override} is a flag of train.py, not an override; rlcore.train makes one run "
                "(several: a loop over rlcore.train; a sweep: python train.py -m ...)"
            )
    overrides = [*overrides, *(f"{key}={_override_text(value)}" for key, value in keyword_overrides.items())]
    if run_dir is not None:
        _check_path(run_dir)
        overrides.append(f"hydra.run.dir={run_dir}")
    cfg = check(overrides, multirun=False)
    HydraConfig.instance().set_config(cfg)
    directory = Path(cfg.hydra.run.dir)
    task_cfg = cfg.copy()
    with open_dict(task_cfg):
        del task_cfg["hydra"]
    _write_hydra_files(directory, task_cfg, overrides)
    with _logging_to(directory / LOG_FILE), removed_on_bad_input(directory):
        objective = run_seeds(task_cfg, directory)
    seed_dirs = seed_run_dirs(task_cfg, directory).values()
    summaries = [json.loads((path / SUMMARY_FILE).read_text()) for path in seed_dirs]
    return Result(directory, summaries, objective)


def load(run_dir: str | Path) -> GreedyPolicy:
    """The greedy policy of a run's last checkpoint, obs -> action; raises ``BadInput``."""
    _, learner = load_run(run_dir)
    return GreedyPolicy(learner)


def load_run(run_dir: str | Path) -> tuple[Experiment, Learner]:
    """The validated experiment of a run and its learner, restored from ``checkpoint.pt``."""
    run_dir = Path(_check_path(run_dir))
    for needed in (".hydra/config.yaml", CHECKPOINT_FILE):
        if not (run_dir / needed).exists():
            raise BadInput(f"run_dir={run_dir} is not allowed; it has no {needed}")
    try:
        experiment = load_experiment(run_dir)
    except (OmegaConfBaseException, yaml.YAMLError, KeyError, AttributeError) as error:
        raise BadInput(f"{run_dir / '.hydra' / 'config.yaml'} cannot be read ({type(error).__name__})") from None
    env, eval_env, learner = build(experiment)
    env.close()
    eval_env.close()
    learner.load_state_dict(read_checkpoint(run_dir / CHECKPOINT_FILE, set_aside=False)["algo"])
    return experiment, learner


def load_experiment(run_dir: Path) -> Experiment:
    """The validated experiment of a run, from the config saved in it (keys added to a schema
    since then take their defaults)."""
    saved = OmegaConf.load(run_dir / ".hydra" / "config.yaml")
    cfg = OmegaConf.structured(TrainConfig)
    cfg.algo = OmegaConf.merge(OmegaConf.structured(ALGORITHMS[saved.algo.name][1]), saved.algo)
    cfg.env = OmegaConf.merge(OmegaConf.structured(ENVIRONMENTS[saved.env.name]), saved.env)
    cfg.trainer = OmegaConf.merge(OmegaConf.structured(TrainerConfig), saved.trainer)
    cfg.seed, cfg.optimized_metric = saved.seed, saved.optimized_metric
    return validate(cfg)


def _check_path(run_dir) -> str | os.PathLike:
    """A run directory is a path: a string or a ``pathlib.Path``."""
    if not isinstance(run_dir, (str, os.PathLike)):
        raise BadInput(f"run_dir={run_dir!r} is not allowed; a path (a str or a pathlib.Path)")
    return run_dir


def _override_text(value) -> str:
    """A Python value as Hydra's override grammar writes it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(_override_text(v) for v in value) + "]"
    return str(value)


def _write_hydra_files(run_dir: Path, task_cfg: DictConfig, overrides: list[str]) -> None:
    """``.hydra/config.yaml`` and ``overrides.yaml``, as Hydra writes them for a CLI run."""
    hydra_dir = run_dir / ".hydra"
    hydra_dir.mkdir(parents=True, exist_ok=True)
    (hydra_dir / "config.yaml").write_text(OmegaConf.to_yaml(task_cfg))
    parsed = OverridesParser.create().parse_overrides(overrides)
    task_overrides = [text for text, o in zip(overrides, parsed, strict=True) if not o.is_hydra_override()]
    (hydra_dir / "overrides.yaml").write_text(yaml.safe_dump(task_overrides))


class _logging_to:
    """The run's messages into ``train.log`` (and onto stdout, when nothing else shows them)."""

    def __init__(self, path: Path):
        self.logger = logging.getLogger("rlcore")
        self.handlers = [logging.FileHandler(path)]
        self.handlers[0].setFormatter(logging.Formatter(LOG_FORMAT))
        if not logging.getLogger().handlers:
            self.handlers.append(logging.StreamHandler(sys.stdout))

    def __enter__(self):
        self.level = self.logger.level
        self.logger.setLevel(logging.INFO)
        for handler in self.handlers:
            self.logger.addHandler(handler)

    def __exit__(self, *exc_info):
        for handler in self.handlers:
            self.logger.removeHandler(handler)
            handler.close()
        self.logger.setLevel(self.level)
