"""Episode throughput of batched rollouts (this process and worker processes) against one episode after another.

Rolls out the same population of linear policies on ``rlcore/CartPole-v0`` with ``workers=1``
(the sequential loop, in this process) and ``workers=N``, alternating over several rounds after
a warm-up (worker start-up is not timed), checks that both give identical returns, and writes
episodes per second and the speed-up to ``benchmarks/rollouts.{json,md}``.

Then it times whole ``train.py`` runs, start-up and all, with ``trainer.rollout_workers=1`` and with
the default 2, alternating over ``--run-rounds`` rounds: a short run (CMA-ES balancing the pole,
until solved) and a long one (CMA-ES with an MLP policy on the swing-up, ``--long-episodes``
episodes of 1000 steps), and checks that both worker counts give the same summary.

    python scripts/bench_rollouts.py [--population 20] [--rounds 5] [--workers 2] [--task swingup]
                                     [--run-rounds 3] [--long-episodes 200]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from rlcore.bench import count
from rlcore.provenance import ROOT, provenance
from rlcore.rollout import PolicyLayout, Rollouts, RolloutTask


def timed_run(rollouts: Rollouts, tasks: list[RolloutTask]) -> tuple[float, list[float], int]:
    start = time.perf_counter()
    episodes = rollouts.run(tasks)
    return time.perf_counter() - start, [e.episode_return for e in episodes], sum(e.length for e in episodes)


WHOLE_RUNS = {
    "short: algo=cmaes (balance, until solved)": ["algo=cmaes"],
    "long: algo=cmaes, MLP, swing-up": [
        "algo=cmaes",
        "algo.policy=mlp",
        "env.task=swingup",
        "env.observation=sincos",
        "trainer.stop_when_solved=false",
    ],
}
SUMMARY_KEYS = ("episodes_to_solve", "total_episodes", "total_steps", "final_eval_return")


def timed_train(overrides: list[str], run_dir: Path) -> tuple[float, dict]:
    """Seconds of a whole ``train.py`` process, and the run's summary without its wall time."""
    command = [sys.executable, str(ROOT / "train.py"), f"hydra.run.dir={run_dir}", "trainer.progress=false"]
    start = time.perf_counter()
    subprocess.run([*command, *overrides], cwd=ROOT, check=True, capture_output=True)
    seconds = time.perf_counter() - start
    summary = json.loads((run_dir / "summary.json").read_text())
    return seconds, {key: summary[key] for key in SUMMARY_KEYS}


def whole_runs(rounds: int, long_episodes: int) -> dict:
    """Median seconds of each whole run with 1 and with 2 rollout workers, alternating."""
    results = {}
    with tempfile.TemporaryDirectory() as parent:
        for name, overrides in WHOLE_RUNS.items():
            if name.startswith("long"):
                overrides = [*overrides, f"trainer.max_episodes={long_episodes}"]
            times = {1: [], 2: []}
            summaries = {}
            for round_index in range(rounds):
                for workers in (1, 2):
                    run_dir = Path(parent) / f"{len(results)}-{workers}-{round_index}"
                    with_workers = [*overrides, f"trainer.rollout_workers={workers}"]
                    seconds, summaries[workers] = timed_train(with_workers, run_dir)
                    times[workers].append(seconds)
            if summaries[1] != summaries[2]:
                raise SystemExit(f"error: {name}: 1 and 2 workers gave different runs: {summaries}")
            median = {workers: statistics.median(values) for workers, values in times.items()}
            results[name] = {
                "overrides": overrides,
                "median_s": median,
                "speedup": median[1] / median[2],
                "summary": summaries[1],
            }
            print(f"{name}: {median[1]:.2f} s (1 worker), {median[2]:.2f} s (2 workers)", flush=True)
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=count(), default=20)
    parser.add_argument("--rounds", type=count(), default=5)
    parser.add_argument("--workers", type=count(), default=2)
    parser.add_argument("--task", default="swingup", help="swingup: every episode lasts 1000 steps")
    parser.add_argument("--run-rounds", type=count(0), default=3, help="rounds of whole runs (0: none)")
    parser.add_argument("--long-episodes", type=count(), default=200)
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
        "whole_runs": whole_runs(args.run_rounds, args.long_episodes) if args.run_rounds else {},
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
    if result["whole_runs"]:
        table += (
            f"\nWhole `train.py` runs, start-up included, median of {args.run_rounds} alternating rounds; "
            "each gives the same summary with 1 and 2 workers.\n\n"
            "| run | 1 worker (s) | 2 workers, the default (s) | speed-up |\n|---|---|---|---|\n"
        )
        for name, run in result["whole_runs"].items():
            median = run["median_s"]
            table += f"| {name} | {median[1]:.2f} | {median[2]:.2f} | {run['speedup']:.2f}x |\n"
    (out / "rollouts.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
