"""Shared helpers: run ``train.py`` as a user would, in a process of its own, with a given run dir."""

from __future__ import annotations

import csv
import functools
import importlib.util
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from tests.forkserver import ForkServer

# Offscreen rendering without a display; must be set before mujoco is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")

ROOT = Path(__file__).resolve().parent.parent
# Small, fast budgets for tests: no progress bar, a few episodes per update.
FAST = ["trainer.progress=false"]


def ctrl_c_as_in_a_terminal() -> None:
    """A child's ``preexec_fn``: SIGINT with its default action, as a terminal starts a command,
    whatever disposition the test worker passes on."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def train_command(run_dir: Path, *overrides: str) -> list[str]:
    return [sys.executable, str(ROOT / "train.py"), f"hydra.run.dir={run_dir}", *FAST, *overrides]


# Starts train.py's commands as forks of a process that has imported what they import (tests/forkserver.py).
FORKSERVER = ForkServer()


def train(run_dir: Path, *overrides: str, check: bool = True) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    result = FORKSERVER.run(train_command(run_dir, *overrides), ROOT, env)
    if check and result.returncode != 0:
        raise AssertionError(f"train.py failed ({result.returncode}):\n{result.stdout}\n{result.stderr}")
    return result


def train_in_process(run_dir: Path, *overrides: str) -> None:
    """The run ``train`` makes, through the Python API (``rlcore.train``) in this process: the same
    run directory and numbers (tests/test_front_door.py checks both ways against each other),
    without a new interpreter's start-up of about 2.5 s. For the tests of what a run learns."""
    import rlcore

    rlcore.train(*FAST, *overrides, run_dir=run_dir)


def compose_train(*overrides: str):
    """The config ``train.py`` would compose for these overrides (no ``hydra`` node), in-process."""
    from hydra import compose, initialize_config_dir

    from rlcore.cli import CONFIG_DIR
    from rlcore.config import register_schemas

    register_schemas()
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        return compose("train", overrides=list(overrides))


def read_summary(run_dir: Path) -> dict:
    return json.loads((run_dir / "summary.json").read_text())


def logged(run_dir: Path, tag: str) -> list[float]:
    """The values of one metric in the run's ``metrics.csv``, in the order they were logged."""
    with open(run_dir / "metrics.csv", newline="") as f:
        return [float(row["value"]) for row in csv.DictReader(f) if row["tag"] == tag]


@functools.cache
def evaluate_script():
    """scripts/evaluate.py as a module, loaded on first use (it imports torch, tensorboard, PIL)."""
    spec = importlib.util.spec_from_file_location("evaluate_script", ROOT / "scripts" / "evaluate.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    return script


def evaluate(*argv: str) -> dict:
    """``python scripts/evaluate.py *argv``, in this process; returns its evaluation.json."""
    script = evaluate_script()
    args = script.parse_args(list(argv))
    script.evaluate(args.run_dir, args.episodes, args.video == "true", args.video_episode)
    return json.loads((args.run_dir / "evaluation" / "evaluation.json").read_text())


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """The slow tests first: spread over several processes (``pytest -n 2``), they then do not end
    the run alone on one of them."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)


@pytest.fixture
def run_dir(tmp_path: Path) -> Path:
    return tmp_path / "run"
