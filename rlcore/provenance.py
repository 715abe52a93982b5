"""Where a benchmark number comes from: commit, machine and date, written beside every result."""

from __future__ import annotations

import datetime
import os
import platform
import subprocess
from pathlib import Path

import mujoco
import numpy as np
import torch

ROOT = Path(__file__).resolve().parent.parent


def git_commit() -> str:
    """The source tree's commit (``-dirty`` with uncommitted changes); "unknown" for an installed copy."""
    if not (ROOT / ".git").exists():
        return "unknown"
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True
        ).stdout.strip()
        # Results written by earlier benchmarks and aggregations do not make the code dirty.
        outputs = [":!benchmarks", ":(exclude,glob)experiments/**/results*", ":(exclude,glob)experiments/**/*.png"]
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no", "--", ".", *outputs],
            cwd=ROOT,
            capture_output=True,
        )
        return commit + ("-dirty" if dirty.stdout.strip() else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def cpu_model(cpuinfo: Path = Path("/proc/cpuinfo")) -> str:
    """The CPU's model name, and its widest vector extension where Linux names it: numpy and torch
    pick their kernels by it, and kernels of two widths round differently."""
    try:
        lines = cpuinfo.read_text().splitlines()
    except OSError:
        return platform.processor() or "unknown"
    model = next((line.split(":", 1)[1].strip() for line in lines if line.startswith("model name")), "unknown")
    flags = next((set(line.split(":", 1)[1].split()) for line in lines if line.startswith("flags")), set())
    widest = next((name for flag, name in (("avx512f", "AVX-512"), ("avx2", "AVX2")) if flag in flags), None)
    return f"{model} ({widest})" if widest else model


def provenance() -> dict:
    """Commit, date, machine and the versions whose kernels decide the rounding: on another CPU or
    another MuJoCo the same seed can take another path (a swing-up seed took 20, 30 and 95 episodes
    on three machines)."""
    return {
        "commit": git_commit(),
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "machine": f"{cpu_model()}, {os.cpu_count()} cores, {platform.system()} {platform.machine()}",
        "python": platform.python_version(),
        "torch": torch.__version__,
        "numpy": np.__version__,
        "mujoco": mujoco.__version__,
    }


def median_iqr(values: list[float]) -> tuple[float, float, float]:
    """Median and the 25th / 75th percentiles."""
    if not values:
        return float("nan"), float("nan"), float("nan")
    q25, median, q75 = np.percentile(values, [25, 50, 75])
    return float(median), float(q25), float(q75)
