"""One benchmark run of ``train.py`` per seed, reused while the code is the same.

The learning benchmarks (``scripts/bench_learning.py``, ``scripts/bench_peers.py``) run each seed as
its own ``train.py`` process in ``runs/bench/<name>/seed<k>``. A seed whose run already has a
``summary.json`` written at the same (clean) commit is not run again, and an interrupted one resumes
from its checkpoint; a run of other code starts afresh.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from rlcore.provenance import ROOT, median_iqr


def count(minimum: int = 1):
    """An argparse type for the scripts' counts (seeds, rounds, steps): an integer of at least
    ``minimum``, so that ``--seeds 0`` is refused before anything runs or is written."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{value} is not allowed; at least {minimum}")
        return value

    return parse


def run_train_seed(overrides: list[str], run_dir: Path, seed: int, commit: str) -> dict:
    """The ``summary.json`` of ``train.py <overrides> seed=<seed>`` run in ``run_dir``."""
    summary_path, commit_path = run_dir / "summary.json", run_dir / "bench_commit"
    same_code = commit_path.exists() and commit_path.read_text() == commit and not commit.endswith("-dirty")
    if not (summary_path.exists() and same_code):
        if not same_code:  # a run (or checkpoint) of other code is started afresh; one of this code resumes
            shutil.rmtree(run_dir, ignore_errors=True)
            run_dir.mkdir(parents=True)
            commit_path.write_text(commit)
        command = [sys.executable, str(ROOT / "train.py"), f"hydra.run.dir={run_dir}", f"seed={seed}"]
        command += ["trainer.progress=false", *overrides]
        result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit(f"seed {seed} failed ({result.returncode}): {result.stderr.strip().splitlines()[-1:]}")
    summary = json.loads(summary_path.read_text())
    print(
        f"seed {seed:3d}: episodes_to_solve={summary['episodes_to_solve']} wall_time_s={summary['wall_time_s']:.1f}",
        flush=True,
    )
    return summary


def solve_statistics(summaries: list[dict]) -> dict:
    """The learning benchmarks' common keys, from the runs' ``summary.json``: how many solved, the
    median and IQR of ``episodes_to_solve`` over those, and of the wall time over all."""
    solved = [s["episodes_to_solve"] for s in summaries if s["episodes_to_solve"] is not None]
    median, q25, q75 = median_iqr(solved)
    wall_median, wall_q25, wall_q75 = median_iqr([s["wall_time_s"] for s in summaries])
    return {
        "solved": len(solved),
        "episodes_to_solve_median": median,
        "episodes_to_solve_iqr": [q25, q75],
        "wall_time_s_median": wall_median,
        "wall_time_s_iqr": [wall_q25, wall_q75],
    }


@contextlib.contextmanager
def checkout(commit: str):
    """A temporary ``git worktree`` of ``commit``, for a benchmark to run that commit's ``train.py``
    beside this tree's. ``rlcore.envs`` and ``rlcore.configs`` resolve inside it (links to its own
    ``envs/`` and ``configs/``), not to the installed tree's."""
    with tempfile.TemporaryDirectory() as parent:
        path = Path(parent) / "tree"
        subprocess.run(["git", "worktree", "add", "-q", "--detach", str(path), commit], cwd=ROOT, check=True)
        try:
            (path / "rlcore" / "envs").symlink_to("../envs")
            (path / "rlcore" / "configs").symlink_to("../configs")
            yield path
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(path)], cwd=ROOT, check=True)
