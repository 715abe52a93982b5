"""Learning curves of one or more multiruns: mean and 95% interval across seeds, to PNG.

    python scripts/plot.py DIR... [--tag eval/mean_reward] [--group-by algo | --by-dir] [--no-band] [--out curves.png]

Reads the ``metrics.csv`` of every run below the DIRs (the same scalars as TensorBoard), groups
the runs (by their overrides less the seed, by one override's value with ``--group-by``, or, with
``--by-dir``, by the DIR they lie under, named by its folder name) and
draws one line per group against training episodes (left) and environment steps (right). Each
run's curve is read as a step function on a common grid; a run that stopped early (solved, with
``trainer.stop_when_solved``) keeps its last value to the end of its group's longest run, so a group's
mean is not an average of the slow seeds only. The band is the t-based 95% confidence interval of
the mean over the group's runs.
"""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

from rlcore.errors import BadInput  # noqa: E402
from rlcore.results import RunRecord, find_runs, group  # noqa: E402

GRID_POINTS = 200
AXES = (("episodes", 1, "training episodes"), ("steps", 0, "environment steps"))


def step_function(points: list[tuple[int, int, float]], column: int, grid: np.ndarray) -> np.ndarray:
    """The last logged value at or before each grid point (NaN before the first)."""
    x = np.array([p[column] for p in points], dtype=float)
    y = np.array([p[2] for p in points])
    order = np.argsort(x, kind="stable")
    x, y = x[order], y[order]
    index = np.searchsorted(x, grid, side="right") - 1
    return np.where(index >= 0, y[np.clip(index, 0, None)], np.nan)


def mean_interval(curves: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean and t-based 95% interval over the rows (runs), ignoring runs with no value yet."""
    count = np.sum(~np.isnan(curves), axis=0)
    with warnings.catch_warnings():  # grid points where no run has a value yet are NaN
        warnings.simplefilter("ignore", RuntimeWarning)
        mean = np.nanmean(curves, axis=0)
        sem = np.nanstd(curves, axis=0, ddof=1) / np.sqrt(count)
    half = np.where(count > 1, stats.t.ppf(0.975, np.maximum(count - 1, 1)) * sem, 0.0)
    return mean, mean - half, mean + half


def plot(groups: dict[str, list[RunRecord]], tag: str, out: Path, title: str, band: bool = True) -> None:
    figure, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for axis, (name, column, xlabel) in zip(axes, AXES, strict=True):
        for label, records in groups.items():
            points = [r.curves[tag] for r in records]
            end = max(p[column] for run in points for p in run)
            grid = np.linspace(0, end, GRID_POINTS)
            mean, low, high = mean_interval(np.array([step_function(run, column, grid) for run in points]))
            (line,) = axis.plot(grid, mean, label=f"{label} ({len(points)} runs)")
            if band:
                axis.fill_between(grid, low, high, color=line.get_color(), alpha=0.2, linewidth=0)
        axis.set_xlabel(xlabel)
        axis.set_ylabel(tag)
        axis.grid(alpha=0.3)
        axis.set_title(f"{title}, against {name}")
    axes[0].legend(fontsize=8)
    figure.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(out, dpi=120)
    plt.close(figure)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="+", type=Path, help="run or multirun directories (searched recursively)")
    parser.add_argument("--tag", default="eval/mean_reward", help="a metrics.csv / TensorBoard tag")
    parser.add_argument("--group-by", help="an override whose value names the group, e.g. algo")
    parser.add_argument("--by-dir", action="store_true", help="one group per DIR, named by its folder name")
    parser.add_argument("--out", type=Path, default=Path("curves.png"))
    parser.add_argument("--title", default="mean and 95% interval over seeds")
    parser.add_argument("--no-band", action="store_true", help="mean lines only (e.g. for groups of 1-2 runs)")
    args = parser.parse_args()

    records = find_runs(args.dirs, with_curves=True)
    tags = sorted({tag for r in records for tag in r.curves})
    if args.by_dir:
        grouped = {d.name: find_runs([d], with_curves=True) for d in args.dirs}
    else:
        try:
            grouped = group(records, args.group_by)
        except BadInput as error:
            raise SystemExit(f"error: {error}") from None
    groups = {label: runs for label, runs in grouped.items() if any(args.tag in r.curves for r in runs)}
    if not groups:
        found = f"; tags logged: {', '.join(tags)}" if tags else ""
        raise SystemExit(f"error: no run below {', '.join(map(str, args.dirs))} logged --tag {args.tag}{found}")
    try:
        plot(groups, args.tag, args.out, args.title, band=not args.no_band)
    except OSError as error:
        raise SystemExit(f"error: --out {args.out} cannot be written ({error.strerror})") from None
    print(f"written: {args.out} ({sum(len(r) for r in groups.values())} runs in {len(groups)} groups)")


if __name__ == "__main__":
    main()
