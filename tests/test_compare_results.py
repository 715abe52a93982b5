"""scripts/compare_results.py: two aggregate results side by side, with the IQM difference."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def results(commit: str, methods: dict[str, list[int]], budget: int = 100) -> dict:
    """A results.json of scripts/aggregate.py's shape: episodes per run, ``budget`` for a failure."""
    rows = []
    for name, episodes in methods.items():
        solved = [e for e in episodes if e < budget]
        rows.append({
            "method": name, "runs": len(episodes), "solved": len(solved), "failure_rate_ci": [0.0, 0.5],
            "iqm_failures_at_budget": float(sorted(episodes)[len(episodes) // 4 : -(len(episodes) // 4)][0]),
            "iqm_ci": [1.0, 2.0], "episodes_failures_at_budget": episodes,
        })  # fmt: skip
    return {"run_commits": [commit], "methods": rows}


def compare(tmp_path, a: dict, b: dict, *options: str) -> subprocess.CompletedProcess:
    (tmp_path / "a.json").write_text(json.dumps(a))
    (tmp_path / "b.json").write_text(json.dumps(b))
    command = [sys.executable, str(ROOT / "scripts" / "compare_results.py"), str(tmp_path / "a.json")]
    return subprocess.run([*command, str(tmp_path / "b.json"), *options], capture_output=True, text=True)


def test_methods_in_both_files_are_compared_and_a_clear_difference_is_separable(tmp_path):
    fast, slow = [10, 11, 12, 13] * 5, [50, 51, 52, 53] * 5
    a = results("aaa1111", {"fd": fast, "ea": [20] * 20, "only_a": fast})
    b = results("bbb2222", {"fd": slow, "ea": [20] * 20, "only_b": slow + [100]})
    out = tmp_path / "table.md"
    done = compare(tmp_path, a, b, "--labels", "2 ms", "10 ms", "--out", str(out))
    assert done.returncode == 0, done.stderr
    table = out.read_text()
    assert table == done.stdout and table.startswith("2 ms: runs at aaa1111; 10 ms: runs at bbb2222.")
    rows = {line.split(" | ")[0].strip("| "): line for line in table.splitlines() if line.startswith("| ")}
    assert set(rows) == {"method", "fd", "ea"}  # only the methods of both
    assert rows["fd"].endswith("| yes |") and " | 40 [" in rows["fd"]  # IQM 50 against 10
    assert rows["ea"].endswith("| 0 [0 to 0] | no |")


def test_a_file_that_is_not_a_result_is_refused_in_one_line(tmp_path):
    done = compare(tmp_path, {"methods": [{"no": "fields"}]}, results("b", {"fd": [1, 2, 3, 4]}))
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr.strip().endswith("a.json is not a results file of scripts/aggregate.py (KeyError)")
    assert done.stderr.count("\n") == 1
