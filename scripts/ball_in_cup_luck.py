"""How often luck alone catches: single random perturbations of a demonstration's imitation.

    python scripts/ball_in_cup_luck.py [--samples 1000] [--sigmas 30 60 100] [--demonstration ball_in_cup_far]

For each sigma, ``--samples`` perturbations theta = imitation + N(0, sigma^2 I) of the DMP weights
(the first rollout of PoWER, or CMA-ES's first generation) are rolled out once each on
``env.task`` (``catch_noisy``: each from its own noisy start). Reported: the fraction that catch,
the mean return, and the imitation's own returns from the 5 evaluation starts. Writes
``benchmarks/ball_in_cup_luck.{json,md}`` with the commit and the machine.
"""

from __future__ import annotations

import argparse
import json

import gymnasium as gym
import numpy as np

import rlcore.envs  # noqa: F401 (registers the envs)
from rlcore.algos.episodic import dmp_layout
from rlcore.algos.power import PoWERConfig
from rlcore.bench import count
from rlcore.provenance import ROOT, git_commit, provenance
from rlcore.rollout import Rollouts, RolloutTask
from rlcore.trainer import EVAL_SEED_OFFSET


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=count(), default=1000)
    parser.add_argument("--sigmas", type=float, nargs="+", default=[30.0, 60.0, 100.0])
    parser.add_argument("--demonstration", default="ball_in_cup_far")
    parser.add_argument("--task", default="catch_noisy")
    args = parser.parse_args()

    env = gym.make("rlcore/BallInCup-v0", task=args.task)
    layout = dmp_layout(PoWERConfig(demonstration=args.demonstration), env.observation_space, env.action_space)
    rollouts = Rollouts("rlcore/BallInCup-v0", {"task": args.task}, layout, workers=1)
    imitation = np.array(layout.imitation)
    evaluation = rollouts.run([RolloutTask(theta=imitation, env_seed=EVAL_SEED_OFFSET + k) for k in range(5)])
    rows = []
    for sigma in args.sigmas:
        rng = np.random.default_rng(0)
        tasks = [
            RolloutTask(theta=imitation + sigma * rng.standard_normal(imitation.size), env_seed=k)
            for k in range(args.samples)
        ]
        episodes = rollouts.run(tasks)
        caught = sum(e.success for e in episodes)
        rows.append(
            {
                "sigma": sigma,
                "caught": caught,
                "fraction": caught / args.samples,
                "mean_return": float(np.mean([e.episode_return for e in episodes])),
            }
        )
        print(f"sigma {sigma:g}: {caught}/{args.samples} catch", flush=True)
    result = {
        **provenance(),
        "commit": git_commit(),
        "task": args.task,
        "demonstration": args.demonstration,
        "samples": args.samples,
        "imitation_returns_from_the_evaluation_starts": [e.episode_return for e in evaluation],
        "rows": rows,
    }
    (ROOT / "benchmarks" / "ball_in_cup_luck.json").write_text(json.dumps(result, indent=2) + "\n")
    table = "\n".join(
        f"| {r['sigma']:g} | {r['caught']}/{args.samples} ({100 * r['fraction']:.1f}%) | {r['mean_return']:.3f} |"
        for r in rows
    )
    text = (
        f"# Catches by luck: single perturbations of the imitation\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}; env.task={args.task}, "
        f"algo.demonstration={args.demonstration}\n\n"
        f"The imitation's returns from the 5 evaluation starts: "
        f"{', '.join(f'{r:.2f}' for r in result['imitation_returns_from_the_evaluation_starts'])}\n\n"
        f"| sigma | perturbations that catch | mean return |\n|---|---|---|\n{table}\n"
    )
    (ROOT / "benchmarks" / "ball_in_cup_luck.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
