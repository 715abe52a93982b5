"""The learner's own convergence test (Bocsi & Csato count episodes until it fires): what sets
``episodes_to_converge``, and what a run that stops at it does."""

from __future__ import annotations

import numpy as np
import pytest

from rlcore.config import TrainerConfig
from rlcore.errors import ConfigError
from rlcore.run import run
from rlcore.trainer import EVAL_SEED_OFFSET, Progress, Trainer

from .conftest import compose_train, logged, read_summary

REINFORCE = ["algo=reinforce", "trainer.rollout_workers=1", "trainer.progress=false", "trainer.max_episodes=60"]


def train_in_process(run_dir, *overrides: str) -> dict:
    run(compose_train(*REINFORCE, *overrides), run_dir)
    return read_summary(run_dir)


def test_a_metric_test_fires_at_the_first_window_whose_mean_is_at_most_the_threshold(run_dir):
    norms_run = run_dir / "norms"
    train_in_process(norms_run, "trainer.stop_when_solved=false")
    norms = logged(norms_run, "train/gradient_norm")  # one per iteration of 10 episodes
    window = 2
    means = [sum(norms[i - window + 1 : i + 1]) / window for i in range(window - 1, len(norms))]
    threshold = sorted(means)[len(means) // 2]  # the median window: fires somewhere in the run
    first = next(i for i, mean in enumerate(means) if mean <= threshold) + window  # iterations
    summary = train_in_process(
        run_dir / "tested", "trainer.stop_when_solved=false", "trainer.convergence_test=train/gradient_norm",
        f"trainer.convergence_window={window}", f"trainer.convergence_threshold={threshold}",
    )  # fmt: skip
    assert summary["episodes_to_converge"] == 10 * first
    assert summary["total_episodes"] == 60  # the test does not stop the run by itself


def test_a_run_that_stops_when_converged_ends_there_and_a_test_that_never_fires_leaves_none(run_dir):
    never = train_in_process(
        run_dir / "never", "trainer.stop_when_solved=false", "trainer.convergence_test=train/gradient_norm",
        "trainer.convergence_threshold=0",
    )  # fmt: skip
    assert never["episodes_to_converge"] is None and never["total_episodes"] == 60
    stopped = train_in_process(
        run_dir / "stopped", "trainer.stop_when_solved=false", "trainer.stop_when_converged=true",
        "trainer.convergence_test=train/gradient_norm", "trainer.convergence_window=3",
        "trainer.convergence_threshold=1e9",
    )  # fmt: skip
    assert stopped["episodes_to_converge"] == stopped["total_episodes"] == 30


def test_return_change_fires_once_two_windows_of_training_returns_agree(run_dir):
    # CMA-ES balances the pole: its population's returns settle at the episodes' limit (100 steps here)
    converging = ["algo=cmaes", "env.max_episode_steps=100", "trainer.max_episodes=600",
                  "trainer.stop_when_converged=true", "trainer.convergence_window=5",
                  "trainer.convergence_threshold=0.02"]  # fmt: skip
    summary = train_in_process(run_dir, *converging)
    returns = logged(run_dir, "train/population_return_mean")
    assert summary["episodes_to_solve"] is not None and summary["episodes_to_converge"] is not None
    assert summary["total_episodes"] == max(summary["episodes_to_solve"], summary["episodes_to_converge"])
    before, last = sum(returns[-10:-5]) / 5, sum(returns[-5:]) / 5
    assert abs(last - before) <= 0.02 * before and last > 90

    # the same run without the evaluations between the solve and the end
    quiet = train_in_process(run_dir / "quiet", *converging, "trainer.eval_after_solved=false")
    same = ("episodes_to_solve", "episodes_to_converge", "total_episodes", "total_steps", "final_eval_return")
    assert {key: quiet[key] for key in same} == {key: summary[key] for key in same}
    assert logged(run_dir / "quiet", "train/population_return_mean") == returns
    evaluations = logged(run_dir, "eval/success_rate")
    quiet_evaluations = logged(run_dir / "quiet", "eval/success_rate")
    assert summary["total_episodes"] > summary["episodes_to_solve"]  # it went on after the solve ...
    assert quiet_evaluations == evaluations[: evaluations.index(1.0) + 1] + [evaluations[-1]]  # ... unevaluated


def test_a_metric_the_learner_does_not_log_is_refused_naming_those_it_does(run_dir):
    with pytest.raises(ConfigError, match="one of the metrics this learner logs: train/gradient_norm, train/sigma"):
        train_in_process(run_dir, "trainer.convergence_test=train/foo")


def test_an_evaluation_that_stops_at_failure_tries_the_starts_that_failed_last_first():
    """Each evaluation begins with the starts that failed in the ones before (the latest first)
    and ends at its first failure; one that passes runs every start."""
    trainer = object.__new__(Trainer)  # only what _evaluate reads
    trainer.config, trainer.seed, trainer.progress = TrainerConfig(eval_stop_at_failure=True), 0, Progress()
    failing, tried = set(), []

    def greedy_episodes(seeds):
        (start,) = [seed - EVAL_SEED_OFFSET for seed in seeds]
        tried.append(start)
        return [(start / 3 + 0.1, 10, start not in failing)]

    trainer._greedy_episodes = greedy_episodes
    evaluations = []
    for failing_now in ({3}, {3}, {1}, {1, 3}, set()):
        failing.clear()
        failing.update(failing_now)
        tried.clear()
        metrics = trainer._evaluate()
        evaluations.append(list(tried))
    assert evaluations == [[0, 1, 2, 3], [3], [3, 0, 1], [1], [1, 3, 0, 2, 4]]
    assert trainer.progress.episodes_to_solve == 0  # the last one passed, at every start
    # its returns averaged in the starts' order, to the last bit, as an evaluation in order does
    assert metrics["eval/mean_reward"] == float(np.mean([start / 3 + 0.1 for start in range(5)]))
