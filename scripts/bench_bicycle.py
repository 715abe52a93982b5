"""The bicycle as Lagoudakis & Parr (2003) measured it: train per seed, then test the greedy policy.

    python scripts/bench_bicycle.py [--seeds 10] [--first-seed 1000] [--tests 20] [--jobs 1] [train.py overrides ...]

Each seed trains with ``train.py experiment=lspi_bicycle <overrides> seed=<k>`` (``rlcore/bench.py``:
one process per seed, reused at the same commit) and its greedy policy then rides ``--tests``
episodes of at most ``env.max_episode_steps`` steps (72000, 720 s) from the upright start, each
with its own noise; ``--jobs`` seeds at once, each in its own process. Per seed: the fraction of
test episodes that reach the goal (task ``goal``) or do not fall (task ``balance``), and the mean
balancing steps -- the paper's "probability of success" (about 95%) and "expected number of
balancing steps" (about 70000). Results go to
``benchmarks/bicycle_<name>.{json,md}`` with the commit and the machine, with the keys of
``bench_learning.py``'s results too (the runs' own ``episodes_to_solve``), so that
``bench_table.py`` lists it beside the others.
"""

from __future__ import annotations

import argparse
import json
from concurrent.futures import ProcessPoolExecutor
from functools import partial

import gymnasium as gym
import numpy as np

import rlcore
from rlcore.algos.base import GreedyPolicy
from rlcore.api import load_run
from rlcore.bench import count, run_train_seed, solve_statistics
from rlcore.episode import run_episode
from rlcore.provenance import ROOT, git_commit, median_iqr, provenance

TEST_SEED_OFFSET = 2_000_000  # test episodes' noise, apart from training's and evaluation's


def ride_greedy_policy(run_dir, seed: int, tests: int) -> dict:
    """Ride the greedy policy of the run in ``run_dir`` ``tests`` times; steps, falls, goals."""
    experiment, learner = load_run(run_dir)
    env = gym.make(experiment.env.id, **experiment.env.make_kwargs())
    policy = GreedyPolicy(learner)
    steps, successes = [], []
    for k in range(tests):
        policy.reset()
        episode = run_episode(env, policy, seed + TEST_SEED_OFFSET + k)
        steps.append(episode.length)
        successes.append(episode.success)
    env.close()
    return {"task": experiment.env.task, "steps": steps, "successes": successes}


def benchmark_seed(overrides: list[str], runs, commit: str, tests: int, seed: int) -> tuple[dict, dict]:
    """Train one seed (or reuse its run) and ride its greedy policy: (summary, test rides)."""
    summary = run_train_seed(overrides, runs / f"seed{seed}", seed, commit)
    tested = ride_greedy_policy(runs / f"seed{seed}", seed, tests)
    tested.update(seed=seed, success_rate=float(np.mean(tested["successes"])), wall_time_s=summary["wall_time_s"])
    tested["mean_steps"] = float(np.mean(tested["steps"]))
    rides = f"success {tested['success_rate']:.0%}, mean balancing steps {tested['mean_steps']:.0f}"
    print(f"  seed {seed}: {rides}", flush=True)
    return summary, tested


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=count(), default=10, help="how many seeds")
    parser.add_argument("--first-seed", type=count(0), default=1000, help="seeds run from here on")
    parser.add_argument("--tests", type=count(), default=20, help="test episodes per seed")
    parser.add_argument("--jobs", type=count(), default=1, help="seeds at once (more than 1 distorts wall times)")
    parser.add_argument("--name", help="results name; default: from the overrides")
    parser.add_argument("overrides", nargs="*", help="train.py overrides after experiment=lspi_bicycle")
    args = parser.parse_args()
    overrides = ["experiment=lspi_bicycle", *args.overrides]
    name = "bicycle_" + (args.name or "_".join(o.replace("=", "-") for o in args.overrides) or "default")
    runs, commit = ROOT / "runs" / "bench" / name, git_commit()
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    if args.first_seed:
        name += f"_seeds-{seeds.start}-{seeds.stop - 1}"

    with ProcessPoolExecutor(args.jobs) as pool:
        per_seed = list(pool.map(partial(benchmark_seed, overrides, runs, commit, args.tests), seeds))
    summaries, results = [summary for summary, _ in per_seed], [tested for _, tested in per_seed]

    rate_median, rate_q25, rate_q75 = median_iqr([r["success_rate"] for r in results])
    steps_median, steps_q25, steps_q75 = median_iqr([r["mean_steps"] for r in results])
    task = results[0]["task"]
    result = {
        **provenance(),
        "commit": commit,
        "rlcore_version": rlcore.__version__,
        "name": name,
        "overrides": overrides,
        "seeds": args.seeds,
        "tests_per_seed": args.tests,
        "jobs": args.jobs,
        "task": task,
        "success_rate_median": rate_median,
        "success_rate_iqr": [rate_q25, rate_q75],
        "mean_steps_median": steps_median,
        "mean_steps_iqr": [steps_q25, steps_q75],
        "seeds_with_success_rate_at_least_0.9": sum(r["success_rate"] >= 0.9 for r in results),
        "first_seed": args.first_seed,
        **solve_statistics(summaries),
        "runs": results,
        "summaries": summaries,
    }
    out = ROOT / "benchmarks"
    out.mkdir(exist_ok=True)
    (out / f"{name}.json").write_text(json.dumps(result, indent=2) + "\n")
    success = "reach the goal" if task == "goal" else "do not fall"
    rows = "\n".join(
        f"| {r['seed']} | {r['success_rate']:.0%} | {r['mean_steps']:.0f} | {min(r['steps'])}-{max(r['steps'])} "
        f"| {r['wall_time_s']:.1f} |"
        for r in results
    )
    table = (
        f"# Bicycle benchmark: {' '.join(overrides)}\n\n"
        f"commit {commit}, {result['date']}, {result['machine']}; seeds {seeds.start}-{seeds.stop - 1}, "
        f"{args.tests} test episodes of at most 72000 steps per seed\n\n"
        f"- test episodes that {success}: median over seeds **{rate_median:.0%}** (IQR {rate_q25:.0%}-{rate_q75:.0%}); "
        f"Lagoudakis & Parr: about 95%\n"
        f"- balancing steps per test episode: median over seeds **{steps_median:.0f}** "
        f"(IQR {steps_q25:.0f}-{steps_q75:.0f}); Lagoudakis & Parr: about 70000\n"
        f"- seeds with at least 90% successful test episodes: "
        f"**{result['seeds_with_success_rate_at_least_0.9']}/{len(results)}**\n\n"
        f"| seed | test episodes that {success} | mean balancing steps | min-max steps | train wall time (s) |\n"
        f"|---|---|---|---|---|\n{rows}\n"
    )
    (out / f"{name}.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
