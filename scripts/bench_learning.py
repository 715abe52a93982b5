"""Episodes to solve over many seeds: runs train.py once per seed and tabulates summary.json.

    python scripts/bench_learning.py algo=nfqca [--seeds 10] [--first-seed 0] [--jobs 1] [more overrides ...]

Each seed runs as its own ``train.py`` process (one at a time by default, so wall times are not
distorted by a neighbour) in ``runs/bench/<name>/seed<k>``, reused at the same commit
(``rlcore/bench.py``). The table -- median and IQR of
``episodes_to_solve`` over the solved seeds, the success rate, median wall time -- goes to
``benchmarks/<name>.{json,md}`` with the commit and machine.
"""

from __future__ import annotations

import argparse
import json
from concurrent.futures import ThreadPoolExecutor

from rlcore.bench import count, run_train_seed, solve_statistics
from rlcore.provenance import ROOT, git_commit, provenance


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=count(), default=10, help="how many seeds")
    parser.add_argument(
        "--first-seed", type=count(0), default=0, help="seeds run from here on (e.g. 1000: apart from the tuning seeds)"
    )
    parser.add_argument("--jobs", type=count(), default=1, help="runs at once (more than 1 distorts wall times)")
    parser.add_argument("--name", help="results name; default: from the overrides")
    parser.add_argument("overrides", nargs="*", help="train.py overrides, e.g. algo=nfq env.actions=discrete")
    args = parser.parse_args()
    name = args.name or "_".join(o.replace("=", "-").replace("/", "-") for o in args.overrides) or "default"
    runs, commit = ROOT / "runs" / "bench" / name, git_commit()
    if args.first_seed:
        name += f"_seeds-{args.first_seed}-{args.first_seed + args.seeds - 1}"
    seeds = range(args.first_seed, args.first_seed + args.seeds)

    with ThreadPoolExecutor(args.jobs) as pool:
        summaries = list(pool.map(lambda s: run_train_seed(args.overrides, runs / f"seed{s}", s, commit), seeds))

    statistics = solve_statistics(summaries)
    median, (q25, q75) = statistics["episodes_to_solve_median"], statistics["episodes_to_solve_iqr"]
    wall_median, (wall_q25, wall_q75) = statistics["wall_time_s_median"], statistics["wall_time_s_iqr"]
    result = {
        **provenance(),
        "commit": commit,  # the code the runs ran, whatever was edited while they did
        "name": name,
        "overrides": args.overrides,
        "seeds": args.seeds,
        "first_seed": args.first_seed,
        "jobs": args.jobs,
        **statistics,
        "runs": summaries,
    }
    out = ROOT / "benchmarks"
    out.mkdir(exist_ok=True)
    (out / f"{name}.json").write_text(json.dumps(result, indent=2) + "\n")
    rows = "\n".join(
        f"| {s['seed']} | {s['episodes_to_solve']} | {s['total_episodes']} | {s['total_steps']} "
        f"| {s.get('training_successes', '-')} | {s['final_eval_return']:.1f} | {s['wall_time_s']:.1f} |"
        for s in summaries
    )
    table = (
        f"# Learning benchmark: {' '.join(args.overrides) or 'defaults'}\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}, "
        f"torch {result['torch']}, mujoco {result['mujoco']}, {args.jobs} run(s) at a time\n\n"
        f"- solved: **{statistics['solved']}/{args.seeds}** seeds\n"
        f"- episodes to solve (solved seeds): median **{median:g}**, IQR {q25:g}-{q75:g}\n"
        f"- wall time per run: median **{wall_median:.1f} s**, IQR {wall_q25:.1f}-{wall_q75:.1f} s\n\n"
        "| seed | episodes_to_solve | total_episodes | total_steps | training_successes | final_eval_return "
        f"| wall_time_s |\n|---|---|---|---|---|---|---|\n{rows}\n"
    )
    (out / f"{name}.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
