"""One markdown table of every learning benchmark in benchmarks/ (as written by bench_learning.py
and bench_bicycle.py), with the papers' figures beside the presets that reproduce one.

python scripts/bench_table.py            # prints the table, for the README

Sweeps on tuning seeds live in benchmarks/tuning/ and are not listed.
"""

from __future__ import annotations

import argparse
import json

from rlcore.provenance import ROOT

# The published figure each preset is measured against, by the preset (the first override).
PAPERS = {
    "experiment=power_ball_in_cup": "Kober & Peters 2011: about 75 rollouts on the real robot",
    "experiment=power_ball_in_cup_noisy": "Kober & Peters 2011: about 75 rollouts on the real robot",
    "experiment=lspi_bicycle": "Lagoudakis & Parr 2003: about 95% of rides reach the goal, about 70000 balancing steps",
    "experiment=hierarchical_standup": "Morimoto & Doya 2001: about 750 trials in simulation",
    "experiment=hierarchical_standup_search": "Morimoto & Doya 2001: about 750 trials in simulation",
}


def main() -> None:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()  # --help, and no stray arguments
    rows = []
    for path in sorted((ROOT / "benchmarks").glob("*.json")):
        result = json.loads(path.read_text())
        if "episodes_to_solve_median" not in result:
            continue  # another benchmark's results
        q25, q75 = result["episodes_to_solve_iqr"]
        solved = result["solved"] > 0
        median = f"{result['episodes_to_solve_median']:g}" if solved else "-"
        iqr = f"{q25:g}-{q75:g}" if solved else "-"
        first = result.get("first_seed", 0)
        preset = result["overrides"][0] if result["overrides"] else ""
        paper = PAPERS.get(preset, "")
        if "tests_per_seed" in result:  # bench_bicycle.py: the greedy policies' own test rides
            successes = [success for run in result["runs"] for success in run["successes"]]
            steps = [length for run in result["runs"] for length in run["steps"]]
            paper = (
                f"test rides: {sum(successes)}/{len(successes)} succeed, {sum(steps) / len(steps):.0f} "
                f"balancing steps on average. {paper}"
            )
        rows.append(
            f"| `{' '.join(result['overrides'])}` | {first}-{first + result['seeds'] - 1} "
            f"| {result['solved']}/{result['seeds']} "
            f"| {median} | {iqr} "
            f"| {result['wall_time_s_median']:.1f} | {paper} "
            f"| {result['commit']} "
            f"| [details](benchmarks/{path.stem}.md) |"
        )
    print(
        "| overrides | seeds | solved | median episodes to solve | IQR | median wall time (s) | paper | commit "
        "| details |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
