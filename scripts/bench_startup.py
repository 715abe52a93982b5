"""Whole-process cost of starting a run: the bare imports, ``train.py --cfg job`` and a tiny run.

Each command runs as a fresh process, the commands alternate over ``--rounds`` rounds, and the
median and the fastest of each are reported (on a busy machine the fastest is the steadier figure):

- ``imports``: ``python -c "import torch, mujoco, gymnasium, hydra"``, the floor any run pays;
- ``cfg_job``: ``train.py --cfg job`` (compose and check the config, print it);
- ``tiny_run_1_worker``: ``train.py algo=cmaes trainer.rollout_workers=1 trainer.max_episodes=8``;
- ``tiny_run_default``: the same run with the default ``trainer.rollout_workers``.

The tiny run's time over the bare imports' is the fixed cost of a run. Both trees' modules are
compiled to bytecode first, as ``make setup`` does. With ``--baseline COMMIT``
the same commands are timed on that commit's tree too (a temporary git worktree), in the same
rounds, side by side. Results: ``benchmarks/startup.{json,md}``.

    python scripts/bench_startup.py [--rounds 5] [--baseline c06f702]
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from rlcore.bench import checkout, count
from rlcore.provenance import ROOT, provenance

TINY_RUN = ["algo=cmaes", "trainer.max_episodes=8", "trainer.progress=false"]


def commands(tree: Path, run_dir: Path) -> dict[str, list[str]]:
    train = [sys.executable, str(tree / "train.py")]
    return {
        "imports": [sys.executable, "-c", "import torch, mujoco, gymnasium, hydra"],
        "cfg_job": [*train, "--cfg", "job"],
        "tiny_run_1_worker": [*train, *TINY_RUN, "trainer.rollout_workers=1", f"hydra.run.dir={run_dir}/one"],
        "tiny_run_default": [*train, *TINY_RUN, f"hydra.run.dir={run_dir}/default"],
    }


def timed(command: list[str], tree: Path) -> float:
    """Seconds of one whole process, with ``tree`` first on the import path."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    start = time.perf_counter()
    subprocess.run(command, cwd=tree, env=env, check=True, capture_output=True)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=count(), default=5)
    parser.add_argument("--baseline", help="a commit to time side by side with this tree")
    args = parser.parse_args()

    with contextlib.ExitStack() as stack:
        trees = {"this tree": ROOT}
        if args.baseline:
            trees[f"baseline {args.baseline}"] = stack.enter_context(checkout(args.baseline))
        for tree in trees.values():  # as `make setup` does: no tree pays for compiling its modules
            subprocess.run([sys.executable, "-m", "compileall", "-q", "rlcore", "envs"], cwd=tree, check=True)
        run_dir = Path(stack.enter_context(tempfile.TemporaryDirectory()))
        times = {label: {} for label in trees}
        for round_index in range(args.rounds):
            for label, tree in trees.items():
                for name, command in commands(tree, run_dir / str(round_index) / label.replace(" ", "_")).items():
                    times[label].setdefault(name, []).append(timed(command, tree))
            print(f"round {round_index + 1}/{args.rounds}", flush=True)

    medians = {label: {name: statistics.median(t) for name, t in by_name.items()} for label, by_name in times.items()}
    fastest = {label: {name: min(t) for name, t in by_name.items()} for label, by_name in times.items()}
    result = {**provenance(), "rounds": args.rounds, "median_s": medians, "fastest_s": fastest, "seconds": times}
    out = ROOT / "benchmarks"
    out.mkdir(exist_ok=True)
    (out / "startup.json").write_text(json.dumps(result, indent=2) + "\n")
    labels = list(trees)
    header = "| command | " + " | ".join(f"{label}: median (fastest) (s)" for label in labels) + " |"
    rows = [header, "|---|" + "---|" * len(labels)]
    for name in medians[labels[0]]:
        cells = [f"{medians[label][name]:.2f} ({fastest[label][name]:.2f})" for label in labels]
        rows.append(f"| `{name}` | " + " | ".join(cells) + " |")
    ratios = [
        f"{label}: {medians[label]['tiny_run_1_worker'] / medians[label]['imports']:.2f}x "
        f"({fastest[label]['tiny_run_1_worker'] / fastest[label]['imports']:.2f}x of the fastest rounds)"
        for label in labels
    ]
    table = (
        "# Start-up cost\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}\n\n"
        f"Whole-process seconds, median and fastest of {args.rounds} alternating rounds (`scripts/bench_startup.py`). "
        f"The tiny run is `train.py {' '.join(TINY_RUN)}`.\n\n" + "\n".join(rows) + "\n\n"
        f"A tiny run with one worker over the bare imports: {', '.join(ratios)}.\n"
    )
    (out / "startup.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
