"""Steps per second of rlcore/CartPole-v0 against the raw MuJoCo calls it makes.

Both loops run side by side in one process, interleaved over many short rounds: the environment
returned by ``gym.make`` (with its wrappers) and a bare ``mj_step(model, data, nstep=frame_skip)``
loop on the same model. The overhead ratio is env time / raw time per control step, from the
fastest round of each loop (the estimate least disturbed by other load, as ``timeit`` does); the
median of the per-round ratios is reported beside it. Results go to ``benchmarks/env_step.{json,md}``.

    python scripts/bench_env.py [--steps 2000] [--rounds 51]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np

import rlcore.envs  # noqa: F401
from rlcore.provenance import ROOT, provenance


def time_env(env: gym.Env, steps: int) -> float:
    action = np.zeros(1, np.float32)
    env.reset(seed=0)
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return (time.perf_counter() - start) / steps


def time_raw(model: mujoco.MjModel, data: mujoco.MjData, frame_skip: int, steps: int) -> float:
    start = time.perf_counter()
    for _ in range(steps):
        data.ctrl[0] = 0.0
        mujoco.mj_step(model, data, nstep=frame_skip)
    return (time.perf_counter() - start) / steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000, help="control steps per loop and round")
    parser.add_argument("--rounds", type=int, default=51)
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks")
    args = parser.parse_args()

    env = gym.make("rlcore/CartPole-v0", task="swingup")  # swing-up never terminates: no resets
    raw = env.unwrapped
    model, data = raw.model, raw.data  # the very calls the env makes, on its own model and data
    env_times, raw_times, ratios = [], [], []
    for _ in range(args.rounds):
        env_time = time_env(env, args.steps)
        raw_time = time_raw(model, data, raw.frame_skip, args.steps)
        env_times.append(env_time)
        raw_times.append(raw_time)
        ratios.append(env_time / raw_time)
    result = {
        **provenance(),
        "env": str(env),
        "frame_skip": raw.frame_skip,
        "timestep_s": model.opt.timestep,
        "steps_per_round": args.steps,
        "rounds": args.rounds,
        "env_steps_per_s": 1 / min(env_times),
        "raw_steps_per_s": 1 / min(raw_times),
        "env_us_per_step": 1e6 * min(env_times),
        "raw_us_per_step": 1e6 * min(raw_times),
        "overhead_ratio": min(env_times) / min(raw_times),
        "overhead_ratio_median_of_rounds": statistics.median(ratios),
    }
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "env_step.json").write_text(json.dumps(result, indent=2) + "\n")
    table = (
        "# Environment step throughput\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}\n\n"
        f"`{result['env']}` against `mj_step(model, data, nstep={raw.frame_skip})` "
        f"(timestep {model.opt.timestep} s), {args.rounds} interleaved rounds of {args.steps} steps.\n\n"
        "| loop | steps/s | us/step |\n|---|---|---|\n"
        f"| gym.make env | {result['env_steps_per_s']:.0f} | {result['env_us_per_step']:.1f} |\n"
        f"| raw mj_step | {result['raw_steps_per_s']:.0f} | {result['raw_us_per_step']:.1f} |\n\n"
        f"Overhead ratio (fastest rounds): **{result['overhead_ratio']:.3f}**; "
        f"median of the per-round ratios: {result['overhead_ratio_median_of_rounds']:.3f}\n"
    )
    (args.out / "env_step.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
