"""How many start states scripted servo swings stand the leg up from (envs/standup_swing.py).

    python scripts/standup_swings.py [--starts 25] [--search 250]

The hierarchical learner's evaluation asks its greedy policy to stand up from all 5 of its start
states at once. This measures what simple policies of its sub-goals (the 20 (hip, knee) targets
of experiment=hierarchical_standup_demo, 8 steps each, the servo's reference ramped in 4, its
damping the preset's) achieve, from
``--starts`` seeded starts (seeds 1000, 1001, ...):

* the demonstration of ``experiment=hierarchical_standup_demo`` (the swing of the env tests,
  ``SWING``);
* the best grid sequence of 6 targets found by a local search (``--search`` candidates, each 1-2
  targets of the best so far replaced at random, seed 0), starting from the demonstration;
* a fold held until theta_m >= 0, the centre of mass over the foot (a closed loop on one of the
  upper level's box dimensions): the kick, the fold repeated in 8-step blocks (at most 6), then
  the rise.

Every sequence ends holding (0, 0), upright. Writes ``benchmarks/standup_swings.{json,md}`` with the
commit and machine, and the chance that one evaluation of 5 starts passes, p^5.
"""

from __future__ import annotations

import argparse
import itertools
import json
from collections.abc import Sequence

import gymnasium as gym
import numpy as np
from omegaconf import OmegaConf

import rlcore.envs  # noqa: F401
from rlcore.bench import count
from rlcore.envs.standup_swing import THETA_M, ramped_servo_sequence
from rlcore.provenance import ROOT, provenance

# the demonstration of experiment=hierarchical_standup_demo without its final target, upright, and its sub-goals
PRESET = OmegaConf.load(ROOT / "configs" / "experiment" / "hierarchical_standup_demo.yaml").algo
SWING = [tuple(float(angle) for angle in posture) for posture in PRESET.demonstration[:-1]]
GRID, DAMPING = list(itertools.product(*PRESET.subgoal_grid)), PRESET.servo_damping
KICK, FOLD, RISE = (3.0, 0.0), (3.0, -2.6), [(3.0, -1.6), (2.6, -1.0), (1.6, -0.5)]
UPRIGHT = [(0.0, 0.0)] * 40


ENV = gym.make("rlcore/StandUp-v0")  # one env for every episode: reset(seed=...) restarts it


def started_env(start_seed: int) -> gym.Env:
    ENV.reset(seed=start_seed)
    return ENV


def ends_standing(env: gym.Env, targets: Sequence) -> bool:
    """The targets, then upright: does the episode end in the env's success?"""
    return bool(ramped_servo_sequence(env, list(targets) + UPRIGHT, damping=DAMPING)[2].get("is_success"))


def starts_stood_up(seeds: list[int], targets: Sequence) -> int:
    return sum(ends_standing(started_env(seed), targets) for seed in seeds)


def closed_loop_fold(start_seed: int) -> bool:
    env = started_env(start_seed)
    _, terminated, _ = ramped_servo_sequence(env, [KICK], damping=DAMPING)
    for _ in range(6):
        if terminated or env.unwrapped._observation()[THETA_M] >= 0:
            break
        _, terminated, _ = ramped_servo_sequence(env, [FOLD], damping=DAMPING)
    return not terminated and ends_standing(env, RISE)


def local_search(seeds: list[int], candidates: int, start: list, start_score: int) -> tuple[list, int]:
    rng = np.random.default_rng(0)
    best, best_score = list(start), start_score
    for _ in range(candidates):
        candidate = list(best)
        for _ in range(rng.integers(1, 3)):
            candidate[rng.integers(len(candidate))] = GRID[rng.integers(len(GRID))]
        score = starts_stood_up(seeds, candidate)
        if score >= best_score:
            best, best_score = candidate, score
    return best, best_score


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--starts", type=count(), default=25)
    parser.add_argument("--search", type=count(0), default=250, help="candidates of the local search")
    args = parser.parse_args()
    seeds = list(range(1000, 1000 + args.starts))
    swing_score = starts_stood_up(seeds, SWING)
    best, best_score = local_search(seeds, args.search, SWING, swing_score)
    rows = [
        ("the demonstration", SWING, swing_score),
        (f"best grid sequence of {args.search} searched", best, best_score),
        ("fold until theta_m >= 0, then rise", [KICK, FOLD, "...", *RISE], sum(map(closed_loop_fold, seeds))),
    ]
    result = {
        **provenance(),
        "starts": args.starts,
        "rows": [{"swing": name, "targets": str(t), "stands_up": n} for name, t, n in rows],
    }
    out = ROOT / "benchmarks"
    (out / "standup_swings.json").write_text(json.dumps(result, indent=2) + "\n")
    lines = [
        "# Scripted swings of the stand-up leg",
        "",
        f"commit {result['commit']}, {result['date']}, {result['machine']}",
        "",
        f"{args.starts} start states (seeds 1000-{999 + args.starts}); targets (hip, knee), 8 steps each, then (0, 0);"
        f" servo damping {DAMPING}.",
        "",
        "| swing | targets | stands up from | p^5 (one evaluation of 5 starts) |",
        "|---|---|---|---|",
    ]
    for name, targets, n in rows:
        lines.append(f"| {name} | {targets} | {n}/{args.starts} | {(n / args.starts) ** 5:.2f} |")
    (out / "standup_swings.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
