"""Episode throughput of batched rollouts (this process and worker processes) against one episode after another.

Rolls out the same population of linear policies on ``rlcore/CartPole-v0`` with ``workers=1``
(the sequential loop, in this process) and ``workers=N``, alternating over several rounds after
a warm-up (worker start-up is not timed), checks that both give identical returns, and writes
episodes per second and the speed-up to ``benchmarks/rollouts.{json,md}``.

    python scripts/bench_rollouts.py [--population 20] [--rounds 5] [--workers 2] [--task swingup]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import numpy as np

from rlcore.provenance import ROOT, provenance
from rlcore.rollout import PolicyLayout, Rollouts, RolloutTask


def timed_run(rollouts: Rollouts, tasks: list[RolloutTask]) -> tuple[float, list[float], int]:
    start = time.perf_counter()
    episodes = rollouts.run(tasks)
    return time.perf_counter() - start, [e.episode_return for e in episodes], sum(e.length for e in episodes)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=20)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--task", default="swingup", help="swingup: every episode lasts 1000 steps")
    args = parser.parse_args()

    layout = PolicyLayout(obs_dim=4, action_dim=1)
    rng = np.random.default_rng(0)
    tasks = [RolloutTask(theta=rng.normal(0, 0.5, layout.size), env_seed=k) for k in range(args.population)]
    env_kwargs = {"task": args.task}
    sequential = Rollouts("rlcore/CartPole-v0", env_kwargs, layout, workers=1)
    batched = Rollouts("rlcore/CartPole-v0", env_kwargs, layout, workers=args.workers)
    batched.start_workers(wait=True)  # worker start-up is not timed here (scripts/bench_startup.py times it)
    times = {"sequential": [], "batched": []}
    for _ in range(args.rounds):
        seconds, sequential_returns, steps = timed_run(sequential, tasks)
        times["sequential"].append(seconds)
        seconds, batched_returns, _ = timed_run(batched, tasks)
        times["batched"].append(seconds)
        if sequential_returns != batched_returns:
            raise SystemExit("error: batched and sequential rollouts returned different returns")
    sequential.close()
    batched.close()

    median = {name: statistics.median(values) for name, values in times.items()}
    result = {
        **provenance(),
        "task": args.task,
        "population": args.population,
        "workers": args.workers,
        "rounds": args.rounds,
        "steps_per_population": steps,
        "episodes_per_s": {name: args.population / seconds for name, seconds in median.items()},
        "speedup": median["sequential"] / median["batched"],
        "identical_returns": True,
    }
    out = ROOT / "benchmarks"
    out.mkdir(exist_ok=True)
    (out / "rollouts.json").write_text(json.dumps(result, indent=2) + "\n")
    table = (
        "# Batched rollouts\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}\n\n"
        f"{args.population} linear policies on `rlcore/CartPole-v0` task={args.task} ({steps} steps per population), "
        f"median of {args.rounds} alternating rounds.\n\n"
        "| rollouts | episodes/s |\n|---|---|\n"
        f"| one after another (workers=1) | {result['episodes_per_s']['sequential']:.1f} |\n"
        f"| batched (workers={args.workers}) | {result['episodes_per_s']['batched']:.1f} |\n\n"
        f"Speed-up: **{result['speedup']:.2f}x**, identical returns.\n"
    )
    (out / "rollouts.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
