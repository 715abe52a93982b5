"""Steps per second of rlcore/CartPole-v0 against the raw MuJoCo calls it makes.

The loops run side by side in one process, interleaved over many short rounds:
- the environment returned by ``gym.make`` (with its wrappers);
- a bare ``mj_step(model, data, nstep=frame_skip)`` loop on the env's own model and data;
- the same loop on a fresh ``MjData`` of that model;
- the same loop on a fresh ``MjData`` with collision detection on, as the model had it before
  ``<flag contact="disable"/>`` (nothing in it collides: the same motion, bit for bit);
- the balance task's env (one RK4 step of 20 ms per action), with zero force and a reset at each
  fall, beside the same env with the physics it had before: 10 RK4 steps of 2 ms per action,
  collision detection on (the same episode lengths: ``benchmarks/integration.md``).

The overhead ratio is env time / raw time per control step, from the fastest round of each loop
(the estimate least disturbed by other load, as ``timeit`` does); the median of the per-round
ratios is reported beside it. Each loop is also given in simulated seconds per second of wall
time. Results go to ``benchmarks/env_step.{json,md}``.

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

from rlcore.bench import count
from rlcore.envs.cartpole import MODEL_PATH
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
    parser.add_argument("--steps", type=count(), default=2000, help="control steps per loop and round")
    parser.add_argument("--rounds", type=count(), default=51)
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks")
    args = parser.parse_args()

    env = gym.make("rlcore/CartPole-v0", task="swingup")  # swing-up never terminates: no resets
    raw = env.unwrapped
    model = raw.model
    with_collisions = mujoco.MjModel.from_xml_path(str(MODEL_PATH))
    with_collisions.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    balance = gym.make("rlcore/CartPole-v0", task="balance")
    balance_before = gym.make("rlcore/CartPole-v0", task="balance")
    before = balance_before.unwrapped
    before.model.opt.timestep, before.frame_skip = 0.002, 10
    before.model.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    loops = {
        "gym.make env": lambda: time_env(env, args.steps),
        "raw mj_step, the env's data": lambda: time_raw(model, raw.data, raw.frame_skip, args.steps),
        "raw mj_step, a fresh MjData": lambda: time_raw(model, fresh, raw.frame_skip, args.steps),
        "raw mj_step, a fresh MjData, collision detection on": lambda: time_raw(
            with_collisions, fresh_with_collisions, raw.frame_skip, args.steps
        ),
        "gym.make env, balance task": lambda: time_env(balance, args.steps),
        "gym.make env, balance task, the physics before (2 ms x 10, collisions on)": lambda: time_env(
            balance_before, args.steps
        ),
    }
    times = {name: [] for name in loops}
    for _ in range(args.rounds):
        fresh, fresh_with_collisions = mujoco.MjData(model), mujoco.MjData(with_collisions)
        for name, loop in loops.items():
            times[name].append(loop())
    names = list(loops)
    fastest = {name: min(t) for name, t in times.items()}
    simulated_s_per_step = raw.frame_skip * model.opt.timestep

    def ratio(a: str, b: str) -> dict:
        return {
            "fastest_rounds": fastest[a] / fastest[b],
            "median_of_rounds": statistics.median(x / y for x, y in zip(times[a], times[b], strict=True)),
        }

    result = {
        **provenance(),
        "env": str(env),
        "frame_skip": raw.frame_skip,
        "timestep_s": model.opt.timestep,
        "steps_per_round": args.steps,
        "rounds": args.rounds,
        "us_per_step": {name: 1e6 * fastest[name] for name in names},
        "steps_per_s": {name: 1 / fastest[name] for name in names},
        "simulated_s_per_s": {name: simulated_s_per_step / fastest[name] for name in names},
        "overhead_ratio": ratio(names[0], names[1]),
        "overhead_ratio_fresh_data": ratio(names[0], names[2]),
        "collision_detection_off_speed_up": ratio(names[3], names[2]),
        "balance_task_speed_up": ratio(names[5], names[4]),
    }
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "env_step.json").write_text(json.dumps(result, indent=2) + "\n")
    rows = "".join(
        f"| {name} | {result['steps_per_s'][name]:.0f} | {result['us_per_step'][name]:.1f} | "
        f"{result['simulated_s_per_s'][name]:.0f} |\n"
        for name in names
    )

    def said(key: str) -> str:
        fastest_rounds, median = result[key]["fastest_rounds"], result[key]["median_of_rounds"]
        return f"**{fastest_rounds:.3f}** (median of the per-round ratios {median:.3f})"

    table = (
        "# Environment step throughput\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}\n\n"
        f"`{result['env']}` against `mj_step(model, data, nstep={raw.frame_skip})` "
        f"(timestep {model.opt.timestep} s), {args.rounds} interleaved rounds of {args.steps} steps "
        "(`scripts/bench_env.py`; fastest rounds).\n\n"
        "| loop | control steps/s | us per control step | simulated s per s |\n|---|---|---|---|\n"
        f"{rows}\n"
        f"- The env over the raw calls on its own data: {said('overhead_ratio')}; "
        f"on a fresh MjData: {said('overhead_ratio_fresh_data')}.\n"
        f'- Collision detection off (the model\'s `<flag contact="disable"/>`): the raw calls '
        f"{said('collision_detection_off_speed_up')} times as fast.\n"
        f"- The balance task's env against its physics before: {said('balance_task_speed_up')} times the "
        "control steps per second.\n"
    )
    (args.out / "env_step.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
