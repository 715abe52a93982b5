"""Tabular learners against DP on the deterministic 15x15 gridworld, over many seeds.

    python scripts/bench_gridworld.py [--seeds 10] [--episodes 2000] [--algos qlearning sarsa mc]

Value iteration gives V* and the optimal return from the start (-17). Each learner then runs
``train.py`` once per seed (``runs/bench/gridworld-<episodes>/<algo>/seed<k>``, one at a time; a run
finished at the same commit is not run again) for a fixed budget, with ``stop_when_solved=false`` so
that its learning curve covers the whole budget. Per seed: the first evaluation whose greedy episode
reaches the goal with the optimal return (``episodes_to_solve``), whether the final greedy policy
still does, and the value error |max_a Q(s, a) - V*(s)| (mean and max over the non-terminal states,
logged as ``train/value_error_mean`` / ``train/value_error_max``). Results, with the median learning
curve, go to ``benchmarks/gridworld.{json,md}`` with the commit and machine; a PNG of the curves too
when matplotlib is installed (it is not a dependency)."""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import gymnasium as gym
import numpy as np

import rlcore.envs  # noqa: F401
from rlcore.bench import count, run_train_seed
from rlcore.provenance import ROOT, git_commit, median_iqr, provenance

CURVE_TAGS = ("train/value_error_mean", "train/value_error_max")
CURVE_EVERY = 100  # episodes between two points of the tabulated learning curve


def value_error_curve(run_dir: Path, tag: str) -> dict[int, float]:
    """{episodes: value} of one tag in a run's metrics.csv."""
    with open(run_dir / "metrics.csv", newline="") as f:
        return {int(row["episodes"]): float(row["value"]) for row in csv.DictReader(f) if row["tag"] == tag}


def median_curve(curves: list[dict[int, float]], episodes: list[int]) -> list[float]:
    return [float(np.median([curve[e] for curve in curves])) for e in episodes]


def median_and_iqr(result: dict) -> str:
    if not result["solved"]:
        return "-"
    q25, q75 = result["episodes_to_solve_iqr"]
    return f"{result['episodes_to_solve_median']:g} ({q25:g}-{q75:g})"


def plot(curves: dict[str, dict[str, list[float]]], episodes: list[int], path: Path) -> bool:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    figure, axes = plt.subplots(1, 2, figsize=(10, 4))
    for axis, tag in zip(axes, CURVE_TAGS, strict=True):
        for algo, by_tag in curves.items():
            axis.plot(episodes, by_tag[tag], label=algo)
        axis.set(xlabel="training episodes", ylabel=tag.split("/")[1] + " (median over seeds)")
        axis.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    return True


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=count(), default=10)
    parser.add_argument("--episodes", type=count(), default=2000, help="training budget per run")
    parser.add_argument("--algos", nargs="+", default=["qlearning", "sarsa", "mc"])
    args = parser.parse_args()

    grid = gym.make("rlcore/GridWorld-v0").unwrapped
    optimal_return = float(grid.optimal_returns[grid.start])
    overrides = ["env=gridworld", f"trainer.max_episodes={args.episodes}", "trainer.stop_when_solved=false"]
    episodes = list(range(CURVE_EVERY, args.episodes + 1, CURVE_EVERY))
    results, curves, commit = {}, {}, git_commit()
    for algo in args.algos:
        runs = ROOT / "runs" / "bench" / f"gridworld-{args.episodes}" / algo  # one set of runs per budget
        algo_overrides = [f"algo={algo}", *overrides]
        summaries = [run_train_seed(algo_overrides, runs / f"seed{s}", s, commit) for s in range(args.seeds)]
        for summary in summaries:
            summary["final_greedy_optimal"] = abs(summary["final_eval_return"] - optimal_return) < 1e-9
        per_seed = {tag: [value_error_curve(runs / f"seed{s}", tag) for s in range(args.seeds)] for tag in CURVE_TAGS}
        curves[algo] = {tag: median_curve(per_seed[tag], episodes) for tag in CURVE_TAGS}
        solved = [s["episodes_to_solve"] for s in summaries if s["episodes_to_solve"] is not None]
        median, q25, q75 = median_iqr(solved)
        results[algo] = {
            "solved": len(solved),
            "final_greedy_optimal": sum(s["final_greedy_optimal"] for s in summaries),
            "episodes_to_solve_median": median,
            "episodes_to_solve_iqr": [q25, q75],
            "runs": summaries,
        }

    result = {
        **provenance(),
        "env": "rlcore/GridWorld-v0 (15x15, slip 0, start corner)",
        "optimal_return": optimal_return,
        "seeds": args.seeds,
        "episodes": args.episodes,
        "algorithms": results,
        "curve_episodes": episodes,
        "median_curves": curves,
    }
    out = ROOT / "benchmarks"
    out.mkdir(exist_ok=True)
    (out / "gridworld.json").write_text(json.dumps(result, indent=2) + "\n")
    has_png = plot(curves, episodes, out / "gridworld.png")

    summary_rows = "\n".join(
        f"| {algo} | {r['solved']}/{args.seeds} | {median_and_iqr(r)} | {r['final_greedy_optimal']}/{args.seeds} "
        f"| {', '.join(str(s['episodes_to_solve']) for s in r['runs'])} "
        f"| {', '.join(format(s['final_eval_return'], 'g') for s in r['runs'])} |"
        for algo, r in results.items()
    )
    curve_header = " | ".join(f"{algo} mean / max" for algo in args.algos)
    curve_rows = "\n".join(
        f"| {e} | "
        + " | ".join(f"{curves[a][CURVE_TAGS[0]][i]:.2f} / {curves[a][CURVE_TAGS[1]][i]:.1f}" for a in args.algos)
        + " |"
        for i, e in enumerate(episodes)
    )
    table = (
        "# Gridworld benchmark: tabular learners against DP\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}\n\n"
        f"15x15 deterministic grid, start in the corner; optimal return {optimal_return:g} (value iteration). "
        f"{args.seeds} seeds, {args.episodes} training episodes each, greedy evaluation after every "
        "5 episodes; solved = the greedy episode reaches the goal with the optimal return.\n\n"
        "| algo | solved | episodes to solve, median (IQR) | final greedy policy optimal "
        "| episodes to solve per seed | final greedy return per seed |\n"
        f"|---|---|---|---|---|---|\n{summary_rows}\n\n"
        f"Value error |max_a Q(s, a) - V*(s)| over the {int((~grid.terminal).sum())} non-terminal states, "
        "median over seeds "
        "(V* of the learners' discount 0.99; SARSA and MC estimate the epsilon-greedy policy's values, "
        "so theirs do not go to 0):\n\n"
        f"| episodes | {curve_header} |\n|---|{'---|' * len(args.algos)}\n{curve_rows}\n"
        + ("\n![value error](gridworld.png)\n" if has_png else "")
    )
    (out / "gridworld.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
