"""Two results of ``scripts/aggregate.py`` side by side, method by method, with the IQM difference.

    python scripts/compare_results.py A.json B.json [--labels A B] [--out FILE.md]

For each method in both files: its failures with their exact binomial 95% interval and its IQM
(unsolved runs at their budget) with its 95% bootstrap interval, in each; and IQM(B) - IQM(A) with
the 95% bootstrap interval of the difference (rlcore/statistics.py), "separable" when it excludes
0. Use it for two settings of one experiment, e.g. the pole-balancing car at two time steps: a file
of an earlier commit comes out of git with ``git show <commit>:<path> > old.json``. The table goes
to stdout, and to ``--out`` with both files' commits.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from rlcore.statistics import iqm_difference_interval


def read(path: Path) -> dict:
    try:
        results = json.loads(path.read_text())
        return {"commit": results.get("run_commits"), "methods": {m["method"]: m for m in results["methods"]}}
    except (OSError, ValueError, KeyError, TypeError) as error:
        reason = type(error).__name__
        raise SystemExit(f"error: {path} is not a results file of scripts/aggregate.py ({reason})") from None


def cell(method: dict) -> str:
    failures = method["runs"] - method["solved"]
    low, high = method["failure_rate_ci"]
    iqm_ci = method["iqm_ci"]
    interval = f" [{iqm_ci[0]:.0f}-{iqm_ci[1]:.0f}]" if iqm_ci else ""
    rate = f"{failures}/{method['runs']} [{100 * low:.0f}-{100 * high:.0f}%]"
    return f"{rate} | {method['iqm_failures_at_budget']:.0f}{interval}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path, help="the first results.json")
    parser.add_argument("b", type=Path, help="the second results.json")
    parser.add_argument("--labels", nargs=2, default=["A", "B"], help="the two columns' names")
    parser.add_argument("--out", type=Path, help="also write the table here (markdown)")
    args = parser.parse_args()

    a, b = read(args.a), read(args.b)
    common = [name for name in a["methods"] if name in b["methods"]]
    if not common:
        raise SystemExit(f"error: {args.a} and {args.b} have no method in common")
    label_a, label_b = args.labels
    lines = [
        f"{label_a}: runs at {', '.join(a['commit'] or ['?'])}; {label_b}: runs at {', '.join(b['commit'] or ['?'])}.",
        "Failures with an exact binomial 95% interval; IQM of all runs (unsolved at their budget) with its 95%",
        f"bootstrap interval; IQM({label_b}) - IQM({label_a}) with the 95% bootstrap interval of the difference.",
        "",
        f"| method | {label_a}: failed | IQM | {label_b}: failed | IQM | difference [95% CI] | separable |",
        "|---|---|---|---|---|---|---|",
    ]
    for name in common:
        first, second = a["methods"][name], b["methods"][name]
        difference = second["iqm_failures_at_budget"] - first["iqm_failures_at_budget"]
        interval = iqm_difference_interval(second["episodes_failures_at_budget"], first["episodes_failures_at_budget"])
        separable = interval is not None and (interval[0] > 0 or interval[1] < 0)
        shown = f"{difference:.0f} [{interval[0]:.0f} to {interval[1]:.0f}]" if interval else f"{difference:.0f}"
        lines.append(f"| {name} | {cell(first)} | {cell(second)} | {shown} | {'yes' if separable else 'no'} |")
    table = "\n".join(lines) + "\n"
    print(table, end="")
    if args.out:
        args.out.write_text(table)


if __name__ == "__main__":
    main()
