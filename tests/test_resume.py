"""Checkpoints: a run killed at any moment resumes where it stopped, with the same results."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest
import torch
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from rlcore.cli import run_job

from .conftest import (
    ROOT,
    compose_train,
    ctrl_c_as_in_a_terminal,
    logged,
    read_summary,
    train,
    train_command,
    train_in_process,
)

# NFQ (networks, a transition buffer, Rprop state to resume) with small fits: 2 fitted-Q iterations of at
# most 20 epochs per update; 8 updates of 5 episodes, never stopping early.
SHORT_RUN = [
    "experiment=nfq_cartpole",
    "algo.q_iterations=2",
    "algo.max_epochs=20",
    "trainer.max_episodes=40",
    "trainer.stop_when_solved=false",
    "seed=7",
]
RESULT_KEYS = [
    "episodes_to_solve",
    "total_episodes",
    "total_steps",
    "training_successes",
    "iterations",
    "final_eval_return",
]


def scalars(run_dir: Path) -> dict[str, list[tuple[int, float]]]:
    """Each tag's (step, value) pairs in the order of the steps. The accumulator reads a resumed
    run's event files in the order of their names, and two writers that one process opens within
    the same second differ only in a counter, which sorts as text ("10" before "9")."""
    accumulator = EventAccumulator(str(run_dir))
    accumulator.Reload()
    return {tag: sorted((e.step, e.value) for e in accumulator.Scalars(tag)) for tag in accumulator.Tags()["scalars"]}


def iterations_in_checkpoint(run_dir: Path) -> int:
    try:
        return torch.load(run_dir / "checkpoint.pt", weights_only=False)["progress"]["iterations"]
    except (FileNotFoundError, EOFError, RuntimeError):
        return 0


def interrupt_after(
    run_dir: Path, iterations: int, sig: signal.Signals, overrides: list[str] = SHORT_RUN
) -> subprocess.CompletedProcess:
    """Start a run in ``run_dir``, send ``sig`` once ``iterations`` are checkpointed, wait for the end.

    The run gets SIGINT's default disposition, as a command typed at a terminal has: a shell
    without job control starts background commands (``make test &``) with SIGINT ignored, and
    the child would inherit that.
    """
    process = subprocess.Popen(
        train_command(run_dir, *overrides),
        cwd=ROOT,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        preexec_fn=ctrl_c_as_in_a_terminal,
    )
    deadline = time.time() + 120
    while iterations_in_checkpoint(run_dir) < iterations and time.time() < deadline and process.poll() is None:
        time.sleep(0.05)
    os.killpg(process.pid, sig)
    _, err = process.communicate(timeout=60)
    return subprocess.CompletedProcess(process.args, process.returncode, "", err)


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory) -> Path:
    run_dir = tmp_path_factory.mktemp("uninterrupted") / "run"
    train_in_process(run_dir, *SHORT_RUN)  # the reference; the runs under test start train.py
    return run_dir


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT], ids=["kill-9", "ctrl-c"])
def test_killed_run_resumes_from_its_checkpoint(uninterrupted, tmp_path, sig):
    run_dir = tmp_path / "killed"
    interrupt_after(run_dir, 3, sig)
    reached = iterations_in_checkpoint(run_dir)
    assert 3 <= reached < 8, "the run should have been stopped part-way"
    assert not (run_dir / "summary.json").exists()

    resumed = train(run_dir, *SHORT_RUN)
    assert f"resuming from {run_dir / 'checkpoint.pt'}" in resumed.stdout

    expected, got = read_summary(uninterrupted), read_summary(run_dir)
    assert {k: got[k] for k in RESULT_KEYS} == {k: expected[k] for k in RESULT_KEYS}
    # TensorBoard: every curve continues with no duplicated and no missing step.
    expected_curves, curves = scalars(uninterrupted), scalars(run_dir)
    assert curves.keys() == expected_curves.keys()
    for tag in ["rollout/ep_rew_mean", "rollout/success_rate", "eval/mean_reward", "train/q_loss", "time/episodes"]:
        assert curves[tag] == expected_curves[tag], tag
    # metrics.csv holds each (step, tag) once.
    with open(run_dir / "metrics.csv") as f:
        rows = [(row["step"], row["tag"]) for row in csv.DictReader(f)]
    assert len(rows) == len(set(rows))


def test_finished_run_is_not_run_again(uninterrupted):
    before = read_summary(uninterrupted)
    again = train(uninterrupted, *SHORT_RUN)
    assert "has finished already" in again.stdout
    assert read_summary(uninterrupted) == before


@pytest.mark.parametrize(
    "diverging_update,kept", [(3, "the last good checkpoint is kept"), (1, "no checkpoint was written")]
)
def test_diverged_loss_stops_and_keeps_the_last_good_checkpoint(tmp_path, monkeypatch, capsys, diverging_update, kept):
    from rlcore.algos.nfq import NFQ
    from rlcore.run import run

    real_update = NFQ.update
    calls = []

    def update_that_diverges(self):
        calls.append(1)
        if len(calls) == diverging_update:
            self.buffer.rewards[:] = float("nan")
        return real_update(self)

    monkeypatch.setattr(NFQ, "update", update_that_diverges)
    cfg = compose_train(*SHORT_RUN, "trainer.progress=false")
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    with pytest.raises(SystemExit) as exit_info:
        run_job(run, cfg, run_dir)
    assert exit_info.value.code == 3
    err = capsys.readouterr().err
    assert err.startswith("error: training diverged: train/q_loss became nan") and str(run_dir) in err
    assert f"; {kept} in {run_dir}" in err  # the message says whether a checkpoint exists
    if diverging_update > 1:
        assert iterations_in_checkpoint(run_dir) == diverging_update - 1
    else:
        assert not (run_dir / "checkpoint.pt").exists()
    assert not (run_dir / "summary.json").exists()


def test_ctrl_c_says_how_to_resume(tmp_path):
    run_dir = tmp_path / "interrupted"
    # a budget it cannot spend before the signal arrives, however loaded the machine
    long_run = [o for o in SHORT_RUN if not o.startswith("trainer.max_episodes")] + ["trainer.max_episodes=5000"]
    interrupted = interrupt_after(run_dir, 1, signal.SIGINT, long_run)
    assert interrupted.returncode == 130
    last_line = interrupted.stderr.strip().splitlines()[-1]
    assert last_line == f"error: interrupted; run again with hydra.run.dir={run_dir} to resume"
    assert (run_dir / "checkpoint.pt").exists()


@pytest.mark.slow
def test_resuming_with_other_settings_is_refused(tmp_path):
    run_dir = tmp_path / "run"
    interrupt_after(run_dir, 1, signal.SIGKILL)
    result = train(run_dir, *SHORT_RUN, "algo.gamma=0.9", check=False)
    assert result.returncode == 2
    assert result.stderr.strip().splitlines()[-1] == (
        f"error: algo.gamma=0.9 is not allowed; {run_dir} was started with 0.98; "
        "resume with that value or choose a new hydra.run.dir"
    )
    assert (run_dir / "checkpoint.pt").exists()  # the interrupted run is kept
    # a larger budget is not a different run
    longer = [o for o in SHORT_RUN if not o.startswith("trainer.max_episodes")] + ["trainer.max_episodes=45"]
    assert train(run_dir, *longer).returncode == 0


@pytest.mark.slow
def test_checkpoint_without_a_newer_key_resumes_at_its_default(tmp_path):
    """A checkpoint written before ``env.train_start_spread`` existed lacks it in its identity; one
    written before ``rollout/success_rate`` was logged lacks that window of training episodes."""
    run_dir = tmp_path / "run"
    interrupt_after(run_dir, 1, signal.SIGKILL)
    checkpoint = torch.load(run_dir / "checkpoint.pt", weights_only=False)
    del checkpoint["identity"]["env/train_start_spread"]
    del checkpoint["recent_successes"]
    torch.save(checkpoint, run_dir / "checkpoint.pt")

    other_value = train(run_dir, *SHORT_RUN, "env.train_start_spread=[1,1,1,1]", check=False)
    assert other_value.returncode == 2
    assert other_value.stderr.strip().splitlines()[-1] == (
        f"error: env.train_start_spread='[1.0, 1.0, 1.0, 1.0]' is not allowed; {run_dir} was started with '[]'; "
        "resume with that value or choose a new hydra.run.dir"
    )
    assert train(run_dir, *SHORT_RUN).returncode == 0
    assert read_summary(run_dir)["total_episodes"] == 40
    assert len(logged(run_dir, "rollout/success_rate")) == 8  # one per update, before and after the resume


@pytest.mark.slow
def test_killed_hierarchical_run_resumes_with_the_same_results(tmp_path):
    """The stand-up learner keeps two levels of tables, critics and actors, and Go-Explore's
    archive: all of them resume."""
    overrides = [
        "experiment=hierarchical_standup",
        "algo.return_probability=0.5",
        "trainer.max_episodes=60",
        "trainer.stop_when_solved=false",
        "seed=3",
    ]
    uninterrupted = tmp_path / "uninterrupted"
    train_in_process(uninterrupted, *overrides)
    run_dir = tmp_path / "killed"
    interrupt_after(run_dir, 3, signal.SIGKILL, overrides)
    assert 3 <= iterations_in_checkpoint(run_dir) < 12, "the run should have been killed part-way"
    train(run_dir, *overrides)
    expected, got = read_summary(uninterrupted), read_summary(run_dir)
    assert {k: got[k] for k in RESULT_KEYS} == {k: expected[k] for k in RESULT_KEYS}
    assert learning_scalars(run_dir) == learning_scalars(uninterrupted)  # train/q_loss included


def learning_scalars(run_dir: Path) -> dict[str, list[tuple[int, float]]]:
    """Every TensorBoard scalar but the wall-clock ones (time/fps)."""
    return {tag: values for tag, values in scalars(run_dir).items() if tag != "time/fps"}


RESUME_SETTINGS = {
    "nfq": ["experiment=nfq_cartpole"],
    "nfqca": ["algo=nfqca"],
    "value_iteration": ["algo=value_iteration", "env=gridworld"],
    "policy_iteration": ["algo=policy_iteration", "env=gridworld"],
    "mc": ["algo=mc", "env=gridworld"],
    "sarsa": ["algo=sarsa", "env=gridworld"],
    "qlearning": ["algo=qlearning", "env=gridworld"],
    "lspi": ["experiment=lspi_cartpole"],
    "actor_critic": ["experiment=actor_critic_cartpole"],
    "hierarchical": ["experiment=hierarchical_standup"],
    "power": ["experiment=power_ball_in_cup"],
    **{name: [f"algo={name}"] for name in ("fd", "pgpe", "cmaes", "reinforce", "enac", "npg")},
}


# NFQ's and NFQCA's fits are most of their tests' time; how many there are changes nothing a checkpoint holds
FEWER_FITS = {"nfq": ["algo.q_iterations=3"], "nfqca": ["algo.q_iterations=3"]}


def test_every_learner_is_covered_by_the_resume_test():
    from rlcore.algos import ALGORITHMS

    assert set(RESUME_SETTINGS) == set(ALGORITHMS)


@pytest.mark.parametrize("name", sorted(RESUME_SETTINGS))
def test_every_learner_resumes_exactly_from_its_checkpoint(name, tmp_path):
    """Half the budget, then the rest from the checkpoint, logs every metric as one whole run does
    (the checkpoint is the one a kill -9 leaves; the process-level kills are tested above)."""
    assert_resumes_exactly([*RESUME_SETTINGS[name], *FEWER_FITS.get(name, [])], tmp_path)


def test_the_stand_up_search_resumes_exactly(tmp_path):
    """The hierarchical learner's candidates, their counts and its option resume: a demonstration
    stands up in the first trials, so that the second half re-tests the swings found."""
    demonstration = "[[3.0,0.0],[3.0,-2.6],[3.0,-2.6],[3.0,-1.6],[2.6,-1.0],[1.6,-0.5],[0.0,0.0]]"
    assert_resumes_exactly(
        [
            "experiment=hierarchical_standup_search",
            f"algo.demonstration={demonstration}",
            "algo.demonstration_trials=4",
            "algo.subgoal_grid=[[0.0,1.6,2.6,3.0],[0.0,-0.5,-1.0,-1.6,-2.6]]",
            "algo.option_tries=2",
        ],
        tmp_path,
    )


def assert_resumes_exactly(overrides: list[str], tmp_path: Path) -> None:
    from rlcore.run import run

    def config(episodes: int):
        settings = [*overrides, f"trainer.max_episodes={episodes}"]
        # every evaluation runs all its episodes, as the one that ends the first half's budget does
        # (with eval_stop_at_failure the whole run's evaluation there would end at a failure)
        settings += ["trainer.eval_every=1", "trainer.eval_stop_at_failure=false"]
        settings += ["trainer.stop_when_solved=false", "trainer.progress=false", "trainer.rollout_workers=1", "seed=5"]
        return compose_train(*settings)

    whole, halves = tmp_path / "whole", tmp_path / "halves"
    run(config(20), whole)
    run(config(10), halves)
    (halves / "summary.json").unlink()  # the run goes on from its checkpoint with the larger budget
    run(config(20), halves)
    assert learning_scalars(halves) == learning_scalars(whole)
    assert {k: read_summary(halves)[k] for k in RESULT_KEYS} == {k: read_summary(whole)[k] for k in RESULT_KEYS}


@pytest.mark.parametrize(
    "settings,written",
    [
        (["trainer.checkpoint_every=3"], [3, 6, 8]),  # the last iteration always writes one
        (["trainer.checkpoint_interval_s=3600"], [8]),  # an hour of training has not passed
    ],
    ids=["every-3-iterations", "an-hour-apart"],
)
def test_checkpoints_are_written_as_often_as_asked(settings, written, tmp_path, monkeypatch):
    from rlcore.run import run
    from rlcore.trainer import Trainer

    real_save, saved_at = Trainer.save_checkpoint, []

    def save_and_count(self):
        saved_at.append(self.progress.iterations)
        real_save(self)

    monkeypatch.setattr(Trainer, "save_checkpoint", save_and_count)
    run(compose_train(*SHORT_RUN, *settings, "trainer.progress=false"), tmp_path / "run")
    assert saved_at == written
    # how often a run checkpoints changes nothing it learns
    summary = {k: read_summary(tmp_path / "run")[k] for k in RESULT_KEYS}
    every_iteration = tmp_path / "every"
    run(compose_train(*SHORT_RUN, "trainer.progress=false"), every_iteration)
    assert summary == {k: read_summary(every_iteration)[k] for k in RESULT_KEYS}
