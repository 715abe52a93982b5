"""Metrics to TensorBoard and ``metrics.csv`` in the run directory, with resume support.

Tags follow Stable-Baselines3: ``rollout/ep_rew_mean``, ``eval/mean_reward``, ``train/<loss>``,
``time/fps``. The step is the number of environment steps. On resume, the writer is opened with
``purge_step`` one past the checkpoint's step, so TensorBoard drops whatever the interrupted run
logged after its last checkpoint, and ``metrics.csv`` is cut back to the same step (rows that are
not rows -- garbage, a line cut off by a kill -- are dropped then).
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

from torch.utils.tensorboard import SummaryWriter
from torch.utils.tensorboard.summary import hparams

from rlcore.interrupts import interrupts_held

METRICS_FILE = "metrics.csv"
CSV_COLUMNS = ("step", "episodes", "tag", "value")


def _step(row: dict) -> int | None:
    """The step of a ``metrics.csv`` row, or None for a row that is not one (garbage, cut off)."""
    try:
        float(row["value"])
        return int(row["step"])
    except (TypeError, ValueError, KeyError):
        return None


class RunLogger:
    def __init__(self, run_dir: Path, resume_step: int | None):
        self.run_dir = Path(run_dir)
        purge_step = None if resume_step is None else resume_step + 1
        self.writer = SummaryWriter(log_dir=str(self.run_dir), purge_step=purge_step)
        self.csv_path = self.run_dir / METRICS_FILE
        if resume_step is None or not self.csv_path.exists():
            rows = []
        else:
            with open(self.csv_path, newline="", errors="replace") as f:
                rows = [row for row in csv.DictReader(f) if (step := _step(row)) is not None and step <= resume_step]
        tmp = self.csv_path.with_suffix(".csv.tmp")
        with open(tmp, "w", newline="") as f:
            writer = csv.DictWriter(f, CSV_COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
        os.replace(tmp, self.csv_path)
        self.csv_file = open(self.csv_path, "a", newline="")  # noqa: SIM115 (open for the whole run; see close)
        self.csv = csv.writer(self.csv_file)

    def log_hparams(self, hparam_dict: dict, metric_names: list[str]) -> None:
        """Hyperparameters into this same run (not a separate one), for TensorBoard's HPARAMS tab."""
        experiment, start, end = hparams(hparam_dict, {name: 0.0 for name in metric_names})
        with interrupts_held():
            for summary in (experiment, start, end):
                self.writer.file_writer.add_summary(summary)

    def log(self, step: int, episodes: int, metrics: dict[str, float]) -> None:
        with interrupts_held():
            for tag, value in metrics.items():
                self.writer.add_scalar(tag, value, step)
                self.csv.writerow((step, episodes, tag, repr(float(value))))

    def flush(self) -> None:
        """Make everything logged so far survive a kill; called before each checkpoint."""
        with interrupts_held():
            self.writer.flush()
            self.csv_file.flush()

    def close(self) -> None:
        with interrupts_held():
            self.writer.close()
            self.csv_file.close()
