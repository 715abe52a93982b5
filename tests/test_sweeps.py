"""Multiruns through the launchers and the Optuna sweeper, and the scripts that read their results."""

from __future__ import annotations

import contextlib
import io
import json
import os
import runpy
import subprocess
import sys
from pathlib import Path
from unittest import mock

import numpy as np
import optuna
import pytest
import yaml
from PIL import Image
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from tests.conftest import FORKSERVER, ROOT

TINY = ["trainer.max_episodes=16", "trainer.rollout_workers=1", "trainer.progress=false"]


def train_multirun(sweep_dir: Path, *overrides: str) -> subprocess.CompletedProcess:
    command = [sys.executable, str(ROOT / "train.py"), *overrides, f"hydra.sweep.dir={sweep_dir}"]
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    result = FORKSERVER.run(command, ROOT, env)
    assert result.returncode == 0, f"train.py failed ({result.returncode}):\n{result.stdout}\n{result.stderr}"
    return result


def job_dirs(sweep_dir: Path) -> list[Path]:
    return sorted(p for p in sweep_dir.iterdir() if p.is_dir() and not p.name.startswith("."))


def script(path: str, *args: str) -> str:
    """``python <path> *args`` in this process (its imports are this process's already); its stdout."""
    stdout = io.StringIO()
    with mock.patch.object(sys, "argv", [path, *args]), contextlib.redirect_stdout(stdout):
        runpy.run_path(str(ROOT / path), run_name="__main__")
    return stdout.getvalue()


def assert_real_png(path: Path) -> None:
    image = np.asarray(Image.open(path).convert("RGB"))
    assert image.shape[0] > 200 and image.shape[1] > 300
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 20  # lines, bands, text: not a blank canvas


@pytest.mark.slow
def test_optuna_sweep_stores_the_study_and_continues_it(tmp_path):
    sweep = tmp_path / "sweep"
    # the trials one at a time, in the sweep's process: the launcher's processes are the joblib test's
    overrides = ["-m", "hparams_search=cmaes_optuna", "hydra.launcher.n_jobs=1", "seeds_per_job=2", *TINY]
    train_multirun(sweep, *overrides, "hydra.sweeper.n_trials=3")

    best = yaml.safe_load((sweep / "optimization_results.yaml").read_text())
    assert set(best["best_params"]) == {"algo.population", "algo.sigma0"}
    trials = job_dirs(sweep)
    assert len(trials) == 3
    for trial in trials:  # each trial ran 2 seeds and returned their mean
        runs = [json.loads((trial / f"seed{k}" / "summary.json").read_text()) for k in (0, 1)]
        assert [r["seed"] for r in runs] == [0, 1]
    values = [t.value for t in optuna.load_study(study_name="cmaes_cartpole_balance", storage=storage(sweep)).trials]
    assert best["best_value"] == min(values)

    train_multirun(sweep, *overrides, "hydra.sweeper.n_trials=1")
    study = optuna.load_study(study_name="cmaes_cartpole_balance", storage=storage(sweep))
    assert len(study.trials) == 4


def storage(sweep: Path) -> str:
    return f"sqlite:///{sweep / 'optuna.db'}"


@pytest.mark.slow
def test_the_papers_variants_through_joblib_then_aggregate_plot_and_skip_finished(tmp_path):
    """The Bocsi & Csato preset's two paper variants x 2 seeds on the pole-balancing car, two jobs
    (one per method, of 2 seeds each) at a time through the joblib launcher; then its tables, box
    plots and curves; then the same command again, which finds every run finished."""
    sweep = tmp_path / "sweep"
    budget = ["trainer.max_episodes=20", "trainer.eval_episodes=1", f"hydra.sweep.dir={sweep}"]
    overrides = ["experiment=bocsi_csato", "bocsi_csato=vp_plain,ng_gaussian", "env=polecar", "seed=1000"]
    train_multirun(sweep, "-m", *overrides, "seeds_per_job=2", *budget)
    jobs = job_dirs(sweep)
    names = [f"bocsi_csato={m},env=polecar,seed=1000" for m in ("ng_gaussian", "vp_plain")]
    assert [",".join(j.name.split(",")[:3]) for j in jobs] == names
    runs = [job / f"seed{seed}" for job in jobs for seed in (1000, 1001)]
    for run in runs:
        config = yaml.safe_load((run.parent / ".hydra" / "config.yaml").read_text())
        expected = ("reinforce", "plain") if "vp_plain" in run.parent.name else ("npg", "normalised")
        assert (config["algo"]["name"], config["algo"]["step"]) == expected
        assert config["algo"]["exploration"] == "gaussian" and config["trainer"]["stop_when_converged"]
        assert "episodes_to_converge" in json.loads((run / "summary.json").read_text())
        (events,) = run.glob("events.out.tfevents.*")  # one TensorBoard run per seed, with its hparams
        accumulator = EventAccumulator(str(events))
        accumulator.Reload()
        assert "_hparams_/session_start_info" in accumulator.PluginTagToContent("hparams")
        assert "eval/mean_reward" in accumulator.Tags()["scalars"]
    out = tmp_path / "table"
    for metric in ("episodes_to_solve", "episodes_to_converge"):
        script("scripts/aggregate.py", str(sweep), "--group-by", "bocsi_csato", "--metric", metric, "--out", str(out))
    for stem, metric in (("results", "episodes_to_solve"), ("results_episodes_to_converge", "episodes_to_converge")):
        results = json.loads((out / f"{stem}.json").read_text())
        assert results["metric"] == metric
        assert [m["method"] for m in results["methods"]] == ["ng_gaussian", "vp_plain"]
        for method in results["methods"]:
            low, high = method["failure_rate_ci"]
            assert low <= method["failure_rate"] <= high and method["runs"] == 2
            assert method["iqm_ci"][0] <= method["iqm_failures_at_budget"] <= method["iqm_ci"][1]
        (pair,) = results["differences"]
        assert (pair["a"], pair["b"]) == ("ng_gaussian", "vp_plain")
        assert "IQM (failures at budget) [95% CI]" in (out / f"{stem}.md").read_text()
        assert_real_png(out / f"{metric}.png")

    curves = tmp_path / "curves.png"
    printed = script("scripts/plot.py", str(sweep), "--group-by", "bocsi_csato", "--out", str(curves))
    assert "4 runs in 2 groups" in printed
    assert_real_png(curves)

    stamps = {run: (run / "summary.json").stat().st_mtime_ns for run in runs}
    rerun = train_multirun(sweep, "-m", *overrides, "seeds_per_job=2", *budget)
    assert rerun.stdout.count("has finished already") == 4
    assert stamps == {run: (run / "summary.json").stat().st_mtime_ns for run in runs}
