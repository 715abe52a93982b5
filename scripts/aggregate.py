"""Episodes to solve per method over a multirun: a table and a box plot from every run's summary.json.

    python scripts/aggregate.py DIR... [--group-by KEY] [--order a,b,c] [--metric KEY] [--out DIR] [--title TEXT]

Runs are grouped by their overrides less the seed, or by the value of one override
(``--group-by algo``). For each group: runs, unsolved runs (failure rate: no evaluation solved the
task within the budget) with an exact binomial 95% interval, median and IQR of
``episodes_to_solve`` over the solved runs, their mean, the mean with every unsolved run counted at
its budget, and the interquartile mean (IQM) of all runs, unsolved ones at their budget, with a 95%
bootstrap interval (rlcore/statistics.py). For each pair of groups: the difference of their IQMs
with its interval, separable when it excludes 0. Written to ``<out>/results.{md,json}`` and
``<out>/episodes_to_solve.png`` (a box plot of the solved runs, failures under each name, the IQMs
and their intervals as error bars). ``--metric episodes_to_converge`` makes the same from the
episodes until the learner's convergence test fired (``results_episodes_to_converge.{md,json}``,
``episodes_to_converge.png``): a run whose test never fired counts as a failure.
"""

from __future__ import annotations

import argparse
import itertools
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from rlcore.errors import BadInput  # noqa: E402
from rlcore.provenance import median_iqr, provenance  # noqa: E402
from rlcore.results import find_runs, group  # noqa: E402
from rlcore.statistics import failure_interval, iqm, iqm_difference_interval, iqm_interval  # noqa: E402


def method_row(label: str, summaries: list[dict], metric: str = "episodes_to_solve") -> dict:
    solved = [s[metric] for s in summaries if s.get(metric) is not None]
    budget_counted = [s[metric] if s.get(metric) is not None else s["total_episodes"] for s in summaries]
    median, q25, q75 = median_iqr(solved) if solved else (None, None, None)
    failures = len(summaries) - len(solved)
    return {
        "method": label,
        "runs": len(summaries),
        "solved": len(solved),
        "failure_rate": failures / len(summaries),
        "failure_rate_ci": failure_interval(failures, len(summaries)),
        "iqm_failures_at_budget": float(iqm(budget_counted)),
        "iqm_ci": iqm_interval([budget_counted]),
        "median": median,
        "q25": q25,
        "q75": q75,
        "mean_solved": float(np.mean(solved)) if solved else None,
        "mean_with_failures_at_budget": float(np.mean(budget_counted)),
        "min": min(solved) if solved else None,
        "max": max(solved) if solved else None,
        "median_wall_time_s": float(np.median([s["wall_time_s"] for s in summaries])),
        "episodes_to_solve": solved,
        "episodes_failures_at_budget": budget_counted,
    }


def differences(rows: list[dict]) -> list[dict]:
    """IQM(a) - IQM(b) (unsolved runs at their budget) for every pair of groups, with its interval."""
    pairs = []
    for a, b in itertools.combinations(rows, 2):
        interval = iqm_difference_interval(a["episodes_failures_at_budget"], b["episodes_failures_at_budget"])
        difference = a["iqm_failures_at_budget"] - b["iqm_failures_at_budget"]
        separable = interval is not None and (interval[0] > 0 or interval[1] < 0)
        pairs.append({"a": a["method"], "b": b["method"], "iqm_difference": difference, "ci": interval,
                      "separable": separable})  # fmt: skip
    return pairs


def markdown(rows: list[dict], pairs: list[dict], title: str, meta: dict, unfinished: int) -> str:
    def number(value, digits=0):
        return "-" if value is None else f"{value:.{digits}f}"

    def span(low, high):
        return "-" if low is None else f"{number(low)}-{number(high)}"

    def interval(bounds):
        return "-" if bounds is None else f"{number(bounds[0])} to {number(bounds[1])}"

    lines = [
        f"# {title}",
        "",
        f"runs at commit {', '.join(meta['run_commits'])}; aggregated at commit {meta['commit']}, {meta['machine']}, "
        f"{meta['date']}; {sum(r['runs'] for r in rows)} finished runs"
        + (f", {unfinished} unfinished (not counted)" if unfinished else ""),
        "",
        "| method | runs | failure rate [95% CI] | IQM (failures at budget) [95% CI] | median episodes to solve "
        "| IQR | mean (solved) | mean (failures at budget) | min-max | median wall time (s) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        failure_low, failure_high = r["failure_rate_ci"]
        lines.append(
            f"| {r['method']} | {r['runs']} | {100 * r['failure_rate']:.1f}% ({r['runs'] - r['solved']}) "
            f"[{100 * failure_low:.1f}-{100 * failure_high:.1f}%] "
            f"| {number(r['iqm_failures_at_budget'])} [{interval(r['iqm_ci'])}] "
            f"| {number(r['median'])} | {span(r['q25'], r['q75'])} | {number(r['mean_solved'])} "
            f"| {number(r['mean_with_failures_at_budget'])} | {span(r['min'], r['max'])} "
            f"| {r['median_wall_time_s']:.1f} |"
        )
    if pairs:
        lines += [
            "",
            "IQM(a) - IQM(b), unsolved runs at their budget, 95% bootstrap interval: separable when it excludes 0.",
            "",
            "| a | b | IQM(a) - IQM(b) | 95% CI | separable |",
            "|---|---|---|---|---|",
        ]
        lines += [
            f"| {p['a']} | {p['b']} | {number(p['iqm_difference'])} | {interval(p['ci'])} "
            f"| {'yes' if p['separable'] else 'not separable'} |"
            for p in pairs
        ]
    return "\n".join(lines) + "\n"


def box_plot(rows: list[dict], title: str, path: Path, metric: str) -> None:
    """Episodes until a good policy was found, per method (seed 001, Figure 1(b)); failures under the names."""
    figure, axes = plt.subplots(figsize=(1.4 * len(rows) + 2, 4.5))
    data = [r["episodes_to_solve"] or [np.nan] for r in rows]
    axes.boxplot(data, whis=(5, 95), showfliers=True)
    positions = np.arange(1, len(rows) + 1) + 0.3
    centres = np.array([r["iqm_failures_at_budget"] for r in rows])
    intervals = np.array([r["iqm_ci"] or (r["iqm_failures_at_budget"],) * 2 for r in rows]).T
    axes.errorbar(positions, centres, yerr=np.abs(intervals - centres), fmt="o", color="tab:red", capsize=3,
                  markersize=4, label="IQM, failures at budget (95% CI)")  # fmt: skip
    axes.legend(loc="upper left", fontsize="small")
    labels = [f"{r['method']}\n{r['runs'] - r['solved']}/{r['runs']} failed" for r in rows]
    axes.set_xticks(range(1, len(rows) + 1), labels)
    axes.set_yscale("log")
    if not any(r["episodes_to_solve"] for r in rows):
        axes.set_ylim(1, max(r["mean_with_failures_at_budget"] for r in rows))
    axes.set_ylabel(f"{metric.replace('_', ' ')} (log scale)")
    axes.set_title(title)
    axes.grid(axis="y", alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="+", type=Path, help="multirun directories (searched recursively)")
    parser.add_argument("--group-by", help="an override whose value names the group, e.g. algo")
    parser.add_argument("--order", help="comma-separated group labels, in the order of the table and plot")
    parser.add_argument("--metric", default="episodes_to_solve", choices=["episodes_to_solve", "episodes_to_converge"])
    parser.add_argument("--out", type=Path, help="where results.{md,json} and the PNG go (default: the first DIR)")
    parser.add_argument("--title", default="Episodes until the greedy policy solves the task")
    args = parser.parse_args()

    records = find_runs(args.dirs)
    finished = [r for r in records if r.summary is not None]
    if not finished:
        raise SystemExit(f"error: no finished run (summary.json) below {', '.join(map(str, args.dirs))}")
    try:
        groups = group(finished, args.group_by)
    except BadInput as error:
        raise SystemExit(f"error: {error}") from None
    labels = sorted(groups)
    if args.order:
        order = args.order.split(",")
        unknown = [label for label in order if label not in groups]
        if unknown:
            raise SystemExit(f"error: --order names {unknown}, which are not among the groups {labels}")
        labels = order + [label for label in labels if label not in order]
    rows = [method_row(label, [r.summary for r in groups[label]], args.metric) for label in labels]
    pairs = differences(rows)

    out = args.out or args.dirs[0]
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise SystemExit(f"error: --out {out} cannot be made ({error.strerror})") from None
    meta = {**provenance(), "run_commits": sorted({str(r.summary.get("commit")) for r in finished})}
    unfinished = len(records) - len(finished)
    results = {**meta, "metric": args.metric, "unfinished_runs": unfinished, "methods": rows, "differences": pairs}
    stem = "results" if args.metric == "episodes_to_solve" else f"results_{args.metric}"
    table, data, figure = out / f"{stem}.md", out / f"{stem}.json", out / f"{args.metric}.png"
    data.write_text(json.dumps(results, indent=2))
    table.write_text(markdown(rows, pairs, args.title, meta, unfinished))
    box_plot(rows, args.title, figure, args.metric)
    print(table.read_text())
    print(f"written: {table}, {data}, {figure}")


if __name__ == "__main__":
    main()
