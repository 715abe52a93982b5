"""Finished and running runs on disk, for the scripts that compare them (aggregate, plot).

A run directory is one holding ``.hydra/overrides.yaml`` (or, for a job that averages several
seeds, its ``seed<k>`` subfolders). Runs are grouped by a label: by default the overrides that
made the run, less ``seed``; with ``group_by`` the value of one override (e.g. ``algo``).
"""

from __future__ import annotations

import csv
import json
import logging
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from rlcore.errors import BadInput

LOG = logging.getLogger(__name__)
SUMMARY_FILE = "summary.json"
METRICS_FILE = "metrics.csv"
NOT_LABELS = ("seed", "hydra.", "trainer.progress", "trainer.rollout_workers", "experiment", "hparams_search")


@dataclass
class RunRecord:
    path: Path
    overrides: dict[str, str]
    summary: dict | None = None
    curves: dict[str, list[tuple[int, int, float]]] = field(default_factory=dict)  # tag -> (step, episodes, value)

    def label(self, group_by: str | None = None) -> str:
        if group_by:
            return self.overrides.get(group_by, self.summary.get(group_by, "?") if self.summary else "?")
        kept = [f"{k}={v}" for k, v in self.overrides.items() if not k.lstrip("+~").startswith(NOT_LABELS)]
        return ",".join(kept) or (self.summary or {}).get("algo", self.path.name)


def _overrides(run_dir: Path) -> dict[str, str]:
    for folder in (run_dir, run_dir.parent):  # seed<k> folders of a seeds_per_job run share the job's
        path = folder / ".hydra" / "overrides.yaml"
        if path.exists():
            try:
                return dict(item.split("=", 1) for item in yaml.safe_load(path.read_text()) or [])
            except (OSError, UnicodeDecodeError, yaml.YAMLError, AttributeError, TypeError, ValueError) as error:
                LOG.warning("%s cannot be read (%s): the run is taken without overrides", path, type(error).__name__)
                return {}
    return {}


def _summary(path: Path) -> dict | None:
    """A run's summary, or None where it has none or it cannot be read (the run counts as unfinished)."""
    if not path.exists():
        return None
    try:
        summary = json.loads(path.read_text())
        if isinstance(summary, dict):
            return summary
        reason = f"a JSON {type(summary).__name__}, not an object"
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        reason = type(error).__name__
    LOG.warning("%s cannot be read (%s): the run counts as unfinished", path, reason)
    return None


def _curves(path: Path) -> dict[str, list[tuple[int, int, float]]]:
    curves: dict[str, list[tuple[int, int, float]]] = defaultdict(list)
    with path.open(errors="replace") as rows:
        for row in csv.DictReader(rows):
            try:
                point = (int(row["step"]), int(row["episodes"]), float(row["value"]))
            except (TypeError, ValueError, KeyError):  # a garbage or cut-off row
                continue
            curves[row["tag"]].append(point)
    return dict(curves)


def find_runs(roots: list[Path], with_curves: bool = False) -> list[RunRecord]:
    """Every run below ``roots`` that has logged metrics, with its summary where it finished."""
    records = []
    for root in roots:
        for metrics in sorted(Path(root).rglob(METRICS_FILE)):
            run_dir = metrics.parent
            record = RunRecord(run_dir, _overrides(run_dir), _summary(run_dir / SUMMARY_FILE))
            if with_curves:
                record.curves = _curves(metrics)
            records.append(record)
    return records


def group(records: list[RunRecord], group_by: str | None = None) -> dict[str, list[RunRecord]]:
    """The records by label; raises :class:`BadInput` if no record has the ``group_by`` key."""
    if group_by and not any(group_by in r.overrides or group_by in (r.summary or {}) for r in records):
        keys = sorted({key for r in records for key in r.overrides})
        raise BadInput(f"--group-by {group_by}: no run has that override; theirs: {', '.join(keys) or 'none'}")
    groups: dict[str, list[RunRecord]] = defaultdict(list)
    for record in records:
        groups[record.label(group_by)].append(record)
    return dict(groups)
