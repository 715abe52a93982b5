"""Rerun a few seeds of stored benchmarks and check that a structural change left them as they were.

    python scripts/bench_recheck.py benchmarks/algo-nfqca.json ... [--seeds 0 1] [--base <commit>]

Each benchmark's overrides (its ``.json``) run again for the given seeds, through this tree's
``train.py``. With ``--base``, the same seeds also run at that commit (a ``git worktree`` beside
this one, sharing the installed dependencies, with that commit's own envs and configs), side by
side; without it, they are compared with the benchmark's stored runs. A seed agrees when
``episodes_to_solve``, ``total_episodes``, ``total_steps`` and ``final_eval_return`` are all equal.
Results go to ``benchmarks/recheck.{json,md}`` with the commit and machine; the exit status is 1 if
any seed differs.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from rlcore.bench import checkout
from rlcore.provenance import ROOT, git_commit, provenance

COMPARED = ("episodes_to_solve", "total_episodes", "total_steps", "final_eval_return")


def run_seed(tree: Path, overrides: list[str], seed: int, run_dir: Path) -> dict:
    """The summary of ``<tree>/train.py <overrides> seed=<seed>``, run afresh in ``run_dir``."""
    command = [sys.executable, str(tree / "train.py"), f"hydra.run.dir={run_dir}", f"seed={seed}"]
    result = subprocess.run([*command, "trainer.progress=false", *overrides], cwd=tree, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{tree.name} seed {seed} failed ({result.returncode}): {result.stderr.strip().splitlines()[-1:]}")
    return json.loads((run_dir / "summary.json").read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("benchmarks", nargs="+", type=Path, help="benchmarks/<name>.json files")
    parser.add_argument("--seeds", type=int, nargs="+", help="seeds to rerun (default: the benchmark's first two)")
    parser.add_argument("--base", help="a commit to run side by side (default: the stored runs)")
    parser.add_argument("--out", default="recheck", help="results name in benchmarks/")
    args = parser.parse_args()

    with contextlib.ExitStack() as stack:
        scratch = Path(stack.enter_context(tempfile.TemporaryDirectory()))
        base_tree = stack.enter_context(checkout(args.base)) if args.base else None
        rows = []
        for path in args.benchmarks:
            stored = json.loads(path.read_text())
            by_seed = {run["seed"]: run for run in stored["runs"]}
            seeds = args.seeds or [stored["first_seed"], stored["first_seed"] + 1]
            for seed in seeds:
                now = run_seed(ROOT, stored["overrides"], seed, scratch / path.stem / f"now{seed}")
                if base_tree is not None:
                    before = run_seed(base_tree, stored["overrides"], seed, scratch / path.stem / f"base{seed}")
                else:
                    before = by_seed[seed]
                same = all(now[key] == before[key] for key in COMPARED)
                rows.append({"benchmark": path.stem, "seed": seed, "same": same, "now": now, "before": before})
                print(f"{path.stem} seed {seed}: {'same' if same else 'DIFFERENT'}", flush=True)

    against = f"commit {args.base} run side by side" if args.base else "the stored runs"
    result = {**provenance(), "against": against, "compared": list(COMPARED), "rows": rows}
    out = ROOT / "benchmarks"
    (out / f"{args.out}.json").write_text(json.dumps(result, indent=2) + "\n")
    lines = [
        f"# Recheck of stored benchmarks at {git_commit()} against {against}",
        "",
        f"{result['machine']}; {result['date']}. Compared per seed: {', '.join(COMPARED)}.",
        "",
        "| benchmark | seed | same | episodes_to_solve (now / before) | final_eval_return (now / before) |",
        "|---|---|---|---|---|",
    ]
    for row in rows:
        now, before = row["now"], row["before"]
        lines.append(
            f"| {row['benchmark']} | {row['seed']} | {'yes' if row['same'] else '**no**'} | "
            f"{now['episodes_to_solve']} / {before['episodes_to_solve']} | "
            f"{now['final_eval_return']:.6f} / {before['final_eval_return']:.6f} |"
        )
    (out / f"{args.out}.md").write_text("\n".join(lines) + "\n")
    print(f"{sum(r['same'] for r in rows)}/{len(rows)} seeds the same; benchmarks/{args.out}.md")
    sys.exit(0 if all(r["same"] for r in rows) else 1)


if __name__ == "__main__":
    main()
