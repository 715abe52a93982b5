"""One markdown table of every learning benchmark in benchmarks/ (as written by bench_learning.py).

python scripts/bench_table.py            # prints the table, for the README
"""

from __future__ import annotations

import json

from rlcore.provenance import ROOT


def main() -> None:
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
        rows.append(
            f"| `{' '.join(result['overrides'])}` | {first}-{first + result['seeds'] - 1} "
            f"| {result['solved']}/{result['seeds']} "
            f"| {median} | {iqr} "
            f"| {result['wall_time_s_median']:.1f} | {result.get('paper', '')} | {result['commit']} "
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
