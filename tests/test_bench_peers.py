"""scripts/bench_peers.py judges Stable-Baselines3 by the trainer's own success test.

The SB3 run itself needs the ``[peers]`` extra and is skipped without it; the success test it
uses is checked with hand-written policies, which need no SB3.
"""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest

import rlcore.envs  # noqa: F401

from .conftest import ROOT


def bench_peers():
    spec = importlib.util.spec_from_file_location("bench_peers", ROOT / "scripts" / "bench_peers.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class Controller:
    """A stand-in for an SB3 model: ``predict(obs, deterministic=True)`` of a fixed state feedback."""

    def __init__(self, gains):
        self.gains = np.asarray(gains)

    def predict(self, obs, deterministic=True):
        return np.clip(np.array([self.gains @ obs / 10.0], np.float32), -1, 1), None


def test_greedy_successes_is_the_trainers_test_from_its_start_states():
    script = bench_peers()
    env = gym.make("rlcore/CartPole-v0")
    balancing = Controller([1.0, 30.0, 2.0, 6.0])  # the env tests' state feedback
    assert script.greedy_successes(balancing, env, seed=3) == (5, pytest.approx(1000, abs=30))
    successes, mean_return = script.greedy_successes(Controller([0, 0, 0, 0]), env, seed=3)
    assert successes == 0 and mean_return < 200  # the pole falls past 12 degrees within seconds


def run_bench_peers(out, peers: str, max_episodes: int, wall_cap: float) -> dict:
    command = [sys.executable, "scripts/bench_peers.py", "--seeds", "1", "--first-seed", "0", "--peers", peers]
    command += ["--rlcore", "", "--max-episodes", str(max_episodes), "--wall-cap", str(wall_cap), "--out", str(out)]
    subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True)
    return {run["learner"]: run for run in json.loads(out.with_suffix(".json").read_text())["runs"]}


def test_sb3_runs_stop_at_the_episode_budget_or_the_wall_cap(tmp_path):
    pytest.importorskip("stable_baselines3", reason='needs the [peers] extra: pip install -e ".[peers]"')
    ppo = run_bench_peers(tmp_path / "ppo", "ppo", max_episodes=1, wall_cap=600)["sb3-ppo"]
    assert ppo["total_episodes"] == 1 and ppo["total_steps"] == 1000 and not ppo["capped"]
    assert ppo["episodes_to_solve"] is None
    sac = run_bench_peers(tmp_path / "sac", "sac", max_episodes=50, wall_cap=2)["sb3-sac"]
    assert sac["capped"] and sac["episodes_to_solve"] is None and sac["total_episodes"] < 50  # a cap is not solved
    assert "| sb3-sac | 0/1 | 1 |" in (tmp_path / "sac.md").read_text()
