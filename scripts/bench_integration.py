"""How coarse may the physics be? Trajectory error and cost of coarser integration, per robot.

For each MuJoCo robot, every candidate setting (integrator, physics time step; the control period
stays, so ``frame_skip`` = control period / time step) is run from fixed starts (the env's own
resets, seeds 0-4) under fixed open-loop action sequences (none, uniform random per control step,
a sine sweep of the full range), and its joint positions and velocities after 1 s and 5 s are
compared with a reference: today's integrator at a quarter of today's time step, the closest to
the exact trajectory here (on the pole-balancing car, whose 10 ms step is coarse: at 0.5 ms). A
case's error is the largest absolute difference over the joints (metres or radians; per second
for velocities). Today's setting (the model's own, the first row)
has an error too, and where the motion hits contacts or joint limits it is large: there the
trajectory is not settled at any of these time steps.

The open-loop sequences drive the cart-pole into its end stops and let the pole fall for seconds,
which the balance task never does: it ends when the pole passes 12 degrees or the cart leaves the
rail. A second measure follows the balance task's own trajectories (``measure_balance_task``), on
the cart-pole and on the pole-balancing car: 20 starts, each under a state feedback that balances
for the whole 20 s (with and without noise on its force, each setting closing the loop itself)
and under random and zero forces until the reference's episode ends; the errors are the largest
over every control step.

A setting is within tolerance when, in every case (start x sequence) and at both horizons, its
error is at most 1e-3 for positions (1 mm, 1 mrad) and 1e-2 for velocities where the reference
moved freely until then (no contact, no joint limit), and at most ``max(that, 2 x today's error in
that case)`` where it did not: no further from the reference than twice today's setting is, where
a contact makes today's setting itself uncertain. Its cost is the median time of a
control step of the env (``env.unwrapped.step``), all settings interleaved in one process.
Results go to ``benchmarks/integration.{json,md}``.

    python scripts/bench_integration.py [--rounds 3]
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
from rlcore.bench import count
from rlcore.provenance import ROOT, provenance

POSITION_TOLERANCE, VELOCITY_TOLERANCE = 1e-3, 1e-2
TODAY_FACTOR = 2.0  # ... or at most this many times today's own error
REFERENCE_REFINEMENT = 4  # the reference: today's integrator at today's time step / 4
HORIZONS_S = (1.0, 5.0)
STARTS = range(5)
INTEGRATORS = {"Euler": mujoco.mjtIntegrator.mjINT_EULER, "RK4": mujoco.mjtIntegrator.mjINT_RK4,
               "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST}  # fmt: skip

# robot: (env id, env kwargs, candidate settings (integrator, time step s)); today's setting first;
# a robot in REFERENCES is compared with that time step instead of today's / REFERENCE_REFINEMENT
REFERENCES = {"polecar": 0.0005}
ROBOTS = {
    "cartpole (balance starts, open loop: into the end stops)": ("rlcore/CartPole-v0", {"task": "balance"}, [
        ("RK4", 0.002), ("RK4", 0.004), ("RK4", 0.005), ("RK4", 0.01), ("RK4", 0.02),
        ("implicitfast", 0.002), ("implicitfast", 0.005), ("Euler", 0.002)]),
    "cartpole (swing-up starts)": ("rlcore/CartPole-v0", {"task": "swingup"}, [
        ("RK4", 0.002), ("RK4", 0.004), ("RK4", 0.005), ("RK4", 0.01), ("RK4", 0.02)]),
    "polecar": ("rlcore/PoleCar-v0", {}, [
        ("implicitfast", 0.01), ("implicitfast", 0.002), ("implicitfast", 0.004), ("implicitfast", 0.005)]),
    "standup": ("rlcore/StandUp-v0", {}, [
        ("Euler", 0.004), ("Euler", 0.005), ("Euler", 0.01), ("implicitfast", 0.004), ("implicitfast", 0.01)]),
    "ball_in_cup (noisy starts)": ("rlcore/BallInCup-v0", {"task": "catch_noisy"}, [
        ("implicitfast", 0.002), ("implicitfast", 0.0025), ("implicitfast", 0.005), ("implicitfast", 0.01)]),
}  # fmt: skip


def action_sequences(space: gym.spaces.Box, steps: int, dt: float) -> dict[str, np.ndarray]:
    """The fixed open-loop action sequences every setting is driven by."""
    low, high = space.low.astype(np.float64), space.high.astype(np.float64)
    middle, half = (low + high) / 2, (high - low) / 2
    t = np.arange(steps)[:, None] * dt
    phases = np.arange(len(low))[None, :]
    return {
        "none": np.zeros((steps, len(low))),
        "random": np.random.default_rng(0).uniform(low, high, (steps, len(low))),
        "sine": middle + half * np.sin(2 * np.pi * (0.3 + 0.2 * t) * t + phases),  # 0.3 Hz rising
    }


def simulate(env: gym.Env, start: int, actions: np.ndarray, record_at: list[int]) -> tuple[list, list, float]:
    """(qpos, qvel) after each control step in ``record_at``; whether any constraint (a contact, a
    joint limit) was active by then; and the seconds per control step."""
    raw = env.unwrapped
    env.reset(seed=start)
    states, constrained, touched = [], [], False
    begin = time.perf_counter()
    for step, action in enumerate(actions, start=1):
        raw.step(action.astype(np.float32))
        touched = touched or raw.data.nefc > 0
        if step in record_at:
            states.append((raw.data.qpos.copy(), raw.data.qvel.copy()))
            constrained.append(touched)
    return states, constrained, (time.perf_counter() - begin) / len(actions)


def configure(env: gym.Env, integrator: str, timestep: float, control_period: float) -> None:
    raw = env.unwrapped
    frame_skip = round(control_period / timestep)
    assert abs(frame_skip * timestep - control_period) < 1e-12, (timestep, control_period)
    raw.model.opt.integrator = INTEGRATORS[integrator]
    raw.model.opt.timestep = timestep
    raw.frame_skip = frame_skip


def measure(env_id: str, kwargs: dict, settings: list[tuple[str, float]], rounds: int, reference_dt=None) -> list[dict]:
    env = gym.make(env_id, **kwargs)
    control_period = env.unwrapped.dt
    steps = round(max(HORIZONS_S) / control_period)
    record_at = [round(h / control_period) for h in HORIZONS_S]
    sequences = action_sequences(env.action_space, steps, control_period)
    cases = [(start, name) for start in STARTS for name in sequences]
    today = settings[0]
    reference = (today[0], reference_dt or today[1] / REFERENCE_REFINEMENT)
    trajectories, constrained, seconds = {}, {}, {setting: [] for setting in settings}
    for round_ in range(rounds):  # settings interleaved, so that other load spreads over all of them
        for setting in ([reference] if round_ == 0 else []) + settings:
            configure(env, *setting, control_period)
            for start, name in cases:
                states, touched, per_step = simulate(env, start, sequences[name], record_at)
                trajectories[setting, start, name] = states
                if setting == reference:
                    constrained[start, name] = touched
                if setting in seconds:
                    seconds[setting].append(per_step)

    def errors(setting) -> np.ndarray:
        """(case, horizon, position|velocity): the largest difference from the reference."""
        table = []
        for case in cases:
            pairs = zip(trajectories[(setting, *case)], trajectories[(reference, *case)], strict=True)
            table.append([[np.max(np.abs(mine - exact)) for mine, exact in zip(*pair, strict=True)] for pair in pairs])
        return np.array(table)

    # a case and horizon is free when the reference met no contact or joint limit up to then
    free = ~np.array([constrained[case] for case in cases])[:, :, None]
    absolute = np.array([POSITION_TOLERANCE, VELOCITY_TOLERANCE])
    tolerance = np.where(free, absolute, np.maximum(absolute, TODAY_FACTOR * errors(today)))
    rows = []
    for setting in settings:
        setting_errors = errors(setting)
        row = {"integrator": setting[0], "timestep_s": setting[1], "frame_skip": round(control_period / setting[1])}
        for k, horizon in enumerate(HORIZONS_S):
            row[f"position_error_{horizon:g}s"] = float(setting_errors[:, k, 0].max())
            row[f"velocity_error_{horizon:g}s"] = float(setting_errors[:, k, 1].max())
        row["free_position_error"] = float(np.where(free[:, :, 0], setting_errors[:, :, 0], 0.0).max())
        row["free_cases"] = int(free.sum())
        row["cases_beyond_tolerance"] = int((setting_errors > tolerance).any(axis=(1, 2)).sum())
        row["within_tolerance"] = row["cases_beyond_tolerance"] == 0
        row["us_per_control_step"] = 1e6 * statistics.median(seconds[setting])
        row["speed_up"] = statistics.median(seconds[today]) / statistics.median(seconds[setting])
        rows.append(row)
    env.close()
    return rows


BALANCE_REFERENCE = 0.0005  # s: the reference's time step, with the robot's integrator
EARLY_STEPS = 25  # 0.5 s: before a closed loop's divergence, the error of the step itself
# robot: (env id, env kwargs, integrator, candidate time steps (s)); the env's own setting is among them
BALANCE_TASKS = {
    "cartpole": ("rlcore/CartPole-v0", {"task": "balance"}, "RK4", [0.002, 0.005, 0.01, 0.02]),
    "polecar": ("rlcore/PoleCar-v0", {}, "implicitfast", [0.002, 0.004, 0.005, 0.01, 0.02]),
}


def balance_feedback(state: np.ndarray) -> float:
    """A hand-tuned state feedback (the env tests' lqr_like_controller) that balances the pole,
    on the cart-pole and on the car alike."""
    x, theta, x_dot, theta_dot = state
    return (1.0 * x + 30.0 * theta + 2.0 * x_dot + 6.0 * theta_dot) / 10.0


def balance_episode(env: gym.Env, integrator: str, timestep: float, start: int, forces) -> np.ndarray:
    """Observations [x, theta, x_dot, theta_dot] after each control step of one balance episode;
    ``forces(step, state)`` gives the normalised force (clipped to [-1, 1])."""
    configure(env, integrator, timestep, env.unwrapped.dt)
    state, _ = env.reset(seed=start)
    states = []
    for step in range(1000):
        state, _, terminated, truncated, _ = env.unwrapped.step(np.array([np.clip(forces(step, state), -1, 1)]))
        states.append(np.asarray(state, dtype=np.float64))
        if terminated:
            break
    return np.array(states)


def measure_balance_task(robot: str, rounds: int) -> list[dict]:
    """Errors along the balance task's own trajectories against ``BALANCE_REFERENCE``."""
    env_id, kwargs, integrator, settings = BALANCE_TASKS[robot]
    env = gym.make(env_id, **kwargs)
    own_timestep = float(env.unwrapped.model.opt.timestep)  # the env's own setting, before configure()
    rng = np.random.default_rng(0)
    noise, random_forces = 0.5 * rng.standard_normal((20, 1000)), rng.uniform(-1, 1, (20, 1000))
    cases = {  # name: forces(start) -> forces(step, state)
        "feedback": lambda k: lambda step, state: balance_feedback(state),
        "noisy feedback": lambda k: lambda step, state: balance_feedback(state) + noise[k, step],
        "random": lambda k: lambda step, state: random_forces[k, step],
        "zero": lambda k: lambda step, state: 0.0,
    }
    errors = {dt: {"position": 0.0, "velocity": 0.0, "lengths_differ": 0} for dt in settings}
    early = {dt: [] for dt in settings}  # per episode, |x| and |theta| errors after EARLY_STEPS
    steps = 0
    for start in range(20):
        for forces in cases.values():
            reference = balance_episode(env, integrator, BALANCE_REFERENCE, start, forces(start))
            steps += len(reference)
            for dt in settings:
                states = balance_episode(env, integrator, dt, start, forces(start))
                n = min(len(states), len(reference))
                difference = np.abs(states[:n] - reference[:n])
                errors[dt]["position"] = max(errors[dt]["position"], float(difference[:, :2].max()))
                errors[dt]["velocity"] = max(errors[dt]["velocity"], float(difference[:, 2:].max()))
                errors[dt]["lengths_differ"] += len(states) != len(reference)
                if n >= EARLY_STEPS:
                    early[dt].append(difference[EARLY_STEPS - 1, :2])
    seconds = {dt: [] for dt in settings}
    for _ in range(rounds):
        for dt in settings:
            configure(env, integrator, dt, env.unwrapped.dt)
            env.reset(seed=0)
            begin = time.perf_counter()
            for _ in range(2000):
                if env.unwrapped.step(np.zeros(1))[2]:
                    env.reset()
            seconds[dt].append((time.perf_counter() - begin) / 2000)
    control_period = env.unwrapped.dt
    env.close()
    slowest = statistics.median(seconds[settings[0]])
    return [
        {"integrator": integrator, "timestep_s": dt, "frame_skip": round(control_period / dt), "cases": 20 * len(cases),
         "control_steps": steps, "position_error": errors[dt]["position"], "velocity_error": errors[dt]["velocity"],
         "episode_lengths_differ": errors[dt]["lengths_differ"],
         "median_x_error_early": float(np.median([e[0] for e in early[dt]])),
         "median_theta_error_early": float(np.median([e[1] for e in early[dt]])), "early_episodes": len(early[dt]),
         "within_tolerance": bool(errors[dt]["position"] <= POSITION_TOLERANCE
                                  and errors[dt]["velocity"] <= VELOCITY_TOLERANCE),
         "us_per_control_step": 1e6 * statistics.median(seconds[dt]),
         "speed_up": slowest / statistics.median(seconds[dt]), "env_setting": abs(dt - own_timestep) < 1e-12}
        for dt in settings
    ]  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=count(), default=3, help="timing rounds, settings interleaved")
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks")
    args = parser.parse_args()

    results = {
        name: measure(env_id, kwargs, settings, args.rounds, REFERENCES.get(name))
        for name, (env_id, kwargs, settings) in ROBOTS.items()
    }
    balance = {robot: measure_balance_task(robot, args.rounds) for robot in BALANCE_TASKS}
    result = {
        **provenance(), "position_tolerance": POSITION_TOLERANCE, "velocity_tolerance": VELOCITY_TOLERANCE,
        "today_factor": TODAY_FACTOR, "reference_refinement": REFERENCE_REFINEMENT, "references_s": REFERENCES,
        "robots": results,
        "balance_tasks": balance,
    }  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "integration.json").write_text(json.dumps(result, indent=2) + "\n")
    lines = [
        "# Coarser physics: trajectory error and cost",
        "",
        f"commit {result['commit']}, {result['date']}, {result['machine']}",
        "",
        "Largest absolute difference from the reference (today's integrator at a quarter of today's time step;",
        "on the pole-balancing car, at 0.5 ms)",
        "over 5 starts x 3 open-loop action sequences (none, random, sine), in joint positions (m or rad) and",
        "velocities (per s), after 1 s and 5 s; the first row of each robot is today's setting. Free: the largest",
        "position error of the cases and horizons in which the reference met no contact or joint limit (how many",
        f"of the 30 in brackets). Beyond tolerance: a case whose error exceeds {POSITION_TOLERANCE:g} (positions)",
        f"or {VELOCITY_TOLERANCE:g} (velocities) where free, max(those, {TODAY_FACTOR:g} x today's error) where not",
        f"(`scripts/bench_integration.py`, {args.rounds} interleaved timing rounds).",
    ]
    for name, rows in results.items():
        lines += ["", f"## {name}", "",
                  "| integrator | time step (ms) | frame_skip | position error 1 s | 5 s | free "
                  "| velocity error 1 s | 5 s | us per control step | speed-up | cases beyond tolerance |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for r in rows:
            lines.append(
                f"| {r['integrator']} | {1000 * r['timestep_s']:g} | {r['frame_skip']} | {r['position_error_1s']:.1e} "
                f"| {r['position_error_5s']:.1e} | {r['free_position_error']:.1e} ({r['free_cases']}) "
                f"| {r['velocity_error_1s']:.1e} | {r['velocity_error_5s']:.1e} | {r['us_per_control_step']:.1f} "
                f"| {r['speed_up']:.2f}x | {r['cases_beyond_tolerance']} of {len(STARTS) * 3} |"
            )
    for robot, rows in balance.items():
        integrator = BALANCE_TASKS[robot][2]
        (own,) = [r for r in rows if r["env_setting"]]
        lines += ["", f"## {robot}, within the balance task", "",
                  f"{rows[0]['cases']} episodes from 20 starts (state feedback with and without noise, 20 s;",
                  "random and zero forces until the reference's episode ends;",
                  f"{rows[0]['control_steps']} control steps), against {integrator} at "
                  f"{1000 * BALANCE_REFERENCE:g} ms;",
                  "the largest error in the observation [x, theta | x_dot, theta_dot] over every control step;",
                  f"after {EARLY_STEPS} control steps (0.5 s), the median error in x and theta over the episodes",
                  "that lasted as long (the error of the step itself, before a closed loop carries it on).",
                  f"The env's setting: {integrator} at {1000 * own['timestep_s']:g} ms, "
                  f"{own['frame_skip']} step(s) per action.", "",
                  "| integrator | time step (ms) | frame_skip | position error | velocity error "
                  "| x error at 0.5 s | theta error at 0.5 s "
                  "| episode lengths that differ | within tolerance | us per control step | speed-up |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for r in rows:
            lines.append(
                f"| {r['integrator']} | {1000 * r['timestep_s']:g} | {r['frame_skip']} | {r['position_error']:.1e} "
                f"| {r['velocity_error']:.1e} | {r['median_x_error_early']:.1e} | {r['median_theta_error_early']:.1e} "
                f"| {r['episode_lengths_differ']} of {r['cases']} "
                f"| {r['within_tolerance']} | {r['us_per_control_step']:.1f} | {r['speed_up']:.2f}x |"
            )
    table = "\n".join(lines) + "\n"
    (args.out / "integration.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
