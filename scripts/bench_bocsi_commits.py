"""The Bocsi & Csato preset's runs at this tree and at a base commit, side by side, at the same time.

    python scripts/bench_bocsi_commits.py --base d2b5e80 [--seeds 3]

The machine's speed varies by up to 1.5x from one hour to the next, so two sweeps timed hours
apart do not measure a change of the code. Here, for every method and robot of the preset, one
job of seeds 1000, 1001, ... (``--seeds`` of them) runs through each tree's
``train.py -m experiment=bocsi_csato`` (with ``seeds_per_job``), the two trees' jobs at once, one
core each, so that both share the machine alike. Reported per method and robot: the seconds of
training in each tree (the runs' ``wall_time_s``), their ratio, and whether the runs are the
same: the same ``episodes_to_solve``, ``episodes_to_converge``, ``total_episodes``,
``total_steps`` and ``final_eval_return`` (to the last bit). The base commit runs in a
temporary git worktree (rlcore/bench.py). Results: ``benchmarks/bocsi_commits.{json,md}``, with
the commit and machine.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from rlcore.bench import checkout, count
from rlcore.provenance import ROOT, provenance

METHODS = ("ql", "fd", "vp", "vp_plain", "ng", "ng_gaussian", "ea")
ROBOTS = ("polecar", "cartpole")
FIRST_SEED = 1000
COMPARED = ("episodes_to_solve", "episodes_to_converge", "total_episodes", "total_steps", "final_eval_return")


def start_job(tree: Path, method: str, robot: str, seeds: int, sweep_dir: Path) -> subprocess.Popen:
    command = [sys.executable, str(tree / "train.py"), "-m", "experiment=bocsi_csato", f"bocsi_csato={method}"]
    command += [f"env={robot}", f"seed={FIRST_SEED}", f"seeds_per_job={seeds}", f"hydra.sweep.dir={sweep_dir}"]
    return subprocess.Popen(command, cwd=tree, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def summaries(sweep_dir: Path) -> dict[int, dict]:
    runs = (json.loads(path.read_text()) for path in sweep_dir.glob("*/seed*/summary.json"))
    return {run["seed"]: run for run in runs}


def training_seconds(runs: dict[int, dict]) -> float:
    return sum(run["wall_time_s"] for run in runs.values())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", required=True, help="the commit to run side by side")
    parser.add_argument("--seeds", type=count(), default=3, help="seeds per method and robot, from 1000 (3)")
    args = parser.parse_args()

    rows = []
    with contextlib.ExitStack() as stack:
        scratch = Path(stack.enter_context(tempfile.TemporaryDirectory()))
        trees = {"now": ROOT, "base": stack.enter_context(checkout(args.base))}
        for robot in ROBOTS:
            for method in METHODS:
                dirs = {name: scratch / name / f"{method}_{robot}" for name in trees}
                jobs = {name: start_job(tree, method, robot, args.seeds, dirs[name]) for name, tree in trees.items()}
                for name, job in jobs.items():
                    _, err = job.communicate()
                    if job.returncode != 0:
                        sys.exit(f"{name} {method} {robot} failed ({job.returncode}): {err.strip().splitlines()[-1:]}")
                now, base = summaries(dirs["now"]), summaries(dirs["base"])
                same = now.keys() == base.keys() and all(
                    now[seed][key] == base[seed][key] for seed in now for key in COMPARED
                )
                seconds = {"now": training_seconds(now), "base": training_seconds(base)}
                rows.append({"method": method, "robot": robot, "seeds": sorted(now), "same": same, **seconds})
                line = f"{robot} {method}: {seconds['now']:.1f} s, base {seconds['base']:.1f} s, same runs: {same}"
                print(line, flush=True)

    totals = {name: sum(row[name] for row in rows) for name in ("now", "base")}
    result = {**provenance(), "base": args.base, "compared": list(COMPARED), "rows": rows, "totals": totals}
    out = ROOT / "benchmarks"
    (out / "bocsi_commits.json").write_text(json.dumps(result, indent=2) + "\n")
    lines = [
        f"# The Bocsi & Csato preset at {result['commit']} against {args.base}, side by side",
        "",
        f"{result['machine']}; {result['date']}. Seeds {FIRST_SEED}-{FIRST_SEED + args.seeds - 1} per method "
        "and robot, both trees' jobs at the same time, one core each. `python scripts/bench_bocsi_commits.py "
        f"--base {args.base} --seeds {args.seeds}`.",
        "",
        f"| robot | method | seconds of training, {result['commit']} | {args.base} | ratio | same runs |",
        "|---|---|---|---|---|---|",
    ]
    for row in rows:
        ratio, same = row["now"] / row["base"], "yes" if row["same"] else "**no**"
        cells = [row["robot"], row["method"], f"{row['now']:.1f}", f"{row['base']:.1f}", f"{ratio:.2f}", same]
        lines.append(f"| {' | '.join(cells)} |")
    ratio = totals["now"] / totals["base"]
    lines.append(f"| all | all | {totals['now']:.1f} | {totals['base']:.1f} | {ratio:.2f} | |")
    (out / "bocsi_commits.md").write_text("\n".join(lines) + "\n")
    print(f"all: {ratio:.2f} of the base's training time; benchmarks/bocsi_commits.md")


if __name__ == "__main__":
    main()
