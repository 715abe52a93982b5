"""Rollout worker processes never outlive their run, and never break a sweep.

Every process a test starts carries a tag in its environment, which its children inherit, so the
processes it left behind can be found in /proc whoever their parent is now.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

from .conftest import ROOT, ctrl_c_as_in_a_terminal, read_summary, train_command

# CMA-ES with its default two rollout processes, for longer than the test waits
LONG_CMAES = ["algo=cmaes", "trainer.max_episodes=100000", "trainer.stop_when_solved=false"]


def tagged_environment() -> tuple[dict, str]:
    tag = uuid.uuid4().hex
    return {**os.environ, "RLCORE_TEST_TAG": tag, "PYTHONHASHSEED": "0"}, tag


def tagged_processes(tag: str) -> list[int]:
    """The live processes whose environment holds ``tag``."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            environ = (proc / "environ").read_bytes()
            state = (proc / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:  # gone, or not ours to read
            continue
        if f"RLCORE_TEST_TAG={tag}".encode() in environ.split(b"\0") and state != "Z":
            found.append(int(proc.name))
    return found


def wait_until_gone(tag: str, seconds: float = 10.0) -> list[int]:
    deadline = time.monotonic() + seconds
    while (left := tagged_processes(tag)) and time.monotonic() < deadline:
        time.sleep(0.2)
    return left


def start_and_wait_for_workers(run_dir: Path, tag_env: dict, tag: str) -> subprocess.Popen:
    """A long CMA-ES run, once its rollout worker is up (three tagged processes or more: the run,
    its worker, and multiprocessing's resource tracker)."""
    process = subprocess.Popen(
        train_command(run_dir, *LONG_CMAES),
        cwd=ROOT,
        env=tag_env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        preexec_fn=ctrl_c_as_in_a_terminal,
    )
    deadline = time.monotonic() + 60
    while len(tagged_processes(tag)) < 3 or not (run_dir / "checkpoint.pt").exists():
        assert process.poll() is None and time.monotonic() < deadline, process.communicate()
        time.sleep(0.2)
    return process


def test_a_finished_run_leaves_no_process(run_dir):
    environment, tag = tagged_environment()
    command = train_command(run_dir, "algo=cmaes", "trainer.max_episodes=40", "trainer.rollout_workers=2")
    subprocess.run(command, cwd=ROOT, env=environment, check=True, capture_output=True)
    assert read_summary(run_dir)["total_episodes"] >= 40
    assert wait_until_gone(tag) == []


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["sigterm", "ctrl-c"])
def test_a_stopped_run_closes_its_workers_and_says_how_to_resume(run_dir, sig):
    environment, tag = tagged_environment()
    process = start_and_wait_for_workers(run_dir, environment, tag)
    process.send_signal(sig)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130
    last_line = err.decode().strip().splitlines()[-1]
    assert last_line == f"error: interrupted; run again with hydra.run.dir={run_dir} to resume"
    assert wait_until_gone(tag) == []


def test_workers_exit_when_their_parent_is_killed(run_dir):
    """kill -9 of the run alone (not its process group): its worker notices and exits."""
    environment, tag = tagged_environment()
    process = start_and_wait_for_workers(run_dir, environment, tag)
    process.kill()
    process.wait()
    assert wait_until_gone(tag) == []


def test_the_readme_parallel_sweep_runs_with_the_default_rollout_workers(tmp_path):
    """Jobs of the joblib launcher are a pool's workers: they roll out in-process and say so."""
    sweep = tmp_path / "sweep"
    environment, tag = tagged_environment()
    command = [sys.executable, "train.py", "-m", "algo=fd,cmaes", "seed=range(2)", "hydra/launcher=joblib"]
    command += ["trainer.max_episodes=16", "trainer.progress=false", f"hydra.sweep.dir={sweep}"]
    result = subprocess.run(command, cwd=ROOT, env=environment, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert "Traceback" not in result.stderr
    jobs = [p for p in sweep.iterdir() if p.is_dir() and not p.name.startswith(".")]
    assert len(jobs) == 4 and all((job / "summary.json").exists() for job in jobs)
    for job in jobs:
        assert "rollouts run in this process" in (job / "train.log").read_text()
    assert wait_until_gone(tag) == []


@pytest.mark.slow
def test_a_submitit_job_shares_its_rollouts_with_workers_and_leaves_no_process(tmp_path):
    """A job of submitit's local launcher is a process of its own: its rollout worker starts
    (after 3 s of rollouts: seed 0 balances the pole for 1000 steps from episode 72 on, and its
    400 episodes train for about 7 s in one process on the 2-core AMD EPYC, 200 for 2.9 s) and
    exits with it."""
    sweep = tmp_path / "sweep"
    environment, tag = tagged_environment()
    command = [sys.executable, "train.py", "-m", "algo=cmaes", "seed=0", "hydra/launcher=submitit_local"]
    command += ["trainer.max_episodes=400", "trainer.stop_when_solved=false", "trainer.rollout_workers=2"]
    command += ["trainer.progress=false", f"hydra.sweep.dir={sweep}"]
    result = subprocess.run(command, cwd=ROOT, env=environment, capture_output=True, text=True)
    assert result.returncode == 0 and "Traceback" not in result.stderr, result.stderr
    jobs = [p for p in sweep.iterdir() if p.is_dir() and not p.name.startswith(".")]
    assert len(jobs) == 1 and (jobs[0] / "summary.json").exists() and (sweep / ".submitit").is_dir()
    assert "rollouts shared from now on with 1 worker process(es)" in (jobs[0] / "train.log").read_text()
    assert wait_until_gone(tag) == []


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_an_interrupt_while_logging_takes_effect_once_the_metrics_are_written(tmp_path, sig):
    """A KeyboardInterrupt inside TensorBoard's queue could leave its writer thread unwoken and the
    run's close hanging: while the logger writes, Ctrl-C and SIGTERM wait, then stop the run."""
    from rlcore.cli import interrupt
    from rlcore.logger import RunLogger

    previous = signal.signal(signal.SIGTERM, interrupt)  # as rlcore-train sets it
    previous_ctrl_c = signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal
    logger = RunLogger(tmp_path, resume_step=None)
    metrics = {"first": 1.0, "second": 2.0}

    class SignalBeforeTheSecondValue(dict):
        def items(self):
            for position, item in enumerate(metrics.items()):
                if position == 1:
                    os.kill(os.getpid(), sig)  # arrives between the two metrics
                yield item

    try:
        with pytest.raises(KeyboardInterrupt):
            logger.log(1, 1, SignalBeforeTheSecondValue())
        logger.close()  # returns at once
    finally:
        signal.signal(signal.SIGTERM, previous)
        signal.signal(signal.SIGINT, previous_ctrl_c)
    rows = (tmp_path / "metrics.csv").read_text().splitlines()
    assert rows[1:] == ["1,1,first,1.0", "1,1,second,2.0"]  # both written: the interrupt waited


# Ctrl-C right after a rollout worker's spawn, before multiprocessing hands the child its start-up
# data: the start completes first, then the interrupt takes effect
INTERRUPTED_START = """
import multiprocessing.resource_tracker, multiprocessing.util, os, signal
from rlcore.rollout import PolicyLayout, _Worker

multiprocessing.resource_tracker.ensure_running()  # its own spawn is not the one under test
spawn = multiprocessing.util.spawnv_passfds

def spawn_then_interrupt(*args):
    pid = spawn(*args)
    os.kill(os.getpid(), signal.SIGINT)
    return pid

multiprocessing.util.spawnv_passfds = spawn_then_interrupt
try:
    _Worker("rlcore/CartPole-v0", {}, PolicyLayout(obs_dim=4, action_dim=1))
except KeyboardInterrupt:
    raise SystemExit(3)
"""


def test_an_interrupt_while_a_worker_starts_leaves_no_traceback_and_no_process():
    environment, tag = tagged_environment()
    process = subprocess.run(
        [sys.executable, "-c", INTERRUPTED_START],
        cwd=ROOT,
        env=environment,
        capture_output=True,
        timeout=120,
        preexec_fn=ctrl_c_as_in_a_terminal,
    )
    assert process.returncode == 3  # the interrupt reached the caller
    assert wait_until_gone(tag) == []
    assert b"Traceback" not in process.stderr, process.stderr.decode()  # once the worker has gone: its output too
