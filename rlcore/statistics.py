"""Interval estimates for comparing methods over seeds (Agarwal et al. 2021, "Deep RL at the edge
of the statistical precipice", and their library rliable).

* The interquartile mean (IQM): the mean of the middle 50% of the runs (25% trimmed from each end),
  robust to a few outliers yet using half the runs, unlike the median.
* A 95% stratified percentile bootstrap interval of the IQM: the runs of each stratum (task) are
  resampled with replacement on their own, the IQM is taken over the pooled resample, and the 2.5th
  and 97.5th percentiles of 2000 resamples bound it. With one stratum it is the plain percentile
  bootstrap over runs.
* The difference of two methods' IQMs, with the same bootstrap over both: separable when its
  interval excludes 0.
* A failure rate with its exact (Clopper-Pearson) binomial 95% interval.

Every bootstrap draws from a generator seeded with ``seed`` (0), so the same runs give the same
intervals.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy import stats

CONFIDENCE = 0.95
RESAMPLES = 2000
TRIM = 0.25  # the IQM trims this fraction from each end


def iqm(values: Sequence[float], axis: int = -1) -> float | np.ndarray:
    """The interquartile mean: ``scipy.stats.trim_mean`` with 25% cut from each end."""
    return stats.trim_mean(np.asarray(values, dtype=float), TRIM, axis=axis)


def iqm_interval(strata: Sequence[Sequence[float]], seed: int = 0) -> tuple[float, float] | None:
    """The stratified percentile bootstrap interval of the IQM of the pooled ``strata``; None where
    a stratum has fewer than 2 runs."""

    def pooled_iqm(*resampled, axis=-1):
        return iqm(np.concatenate(resampled, axis=axis), axis=axis)

    return _bootstrap_interval(strata, pooled_iqm, seed)


def iqm_difference_interval(a: Sequence[float], b: Sequence[float], seed: int = 0) -> tuple[float, float] | None:
    """The percentile bootstrap interval of IQM(a) - IQM(b), each method's runs resampled on their
    own; None where either has fewer than 2 runs."""

    def difference(x, y, axis=-1):
        return iqm(x, axis=axis) - iqm(y, axis=axis)

    return _bootstrap_interval([a, b], difference, seed)


def _bootstrap_interval(samples: Sequence[Sequence[float]], statistic, seed: int) -> tuple[float, float] | None:
    """The percentile bootstrap interval of ``statistic(*samples, axis=-1)``, each sample
    resampled on its own; None where one has fewer than 2 runs."""
    samples = [np.asarray(sample, dtype=float) for sample in samples]
    if min(len(sample) for sample in samples) < 2:
        return None
    if all(np.ptp(sample) == 0 for sample in samples):
        value = float(statistic(*samples))  # every resample is the same
        return value, value
    result = stats.bootstrap(
        samples, statistic, n_resamples=RESAMPLES, confidence_level=CONFIDENCE, method="percentile",
        vectorized=True, rng=np.random.default_rng(seed),
    )  # fmt: skip
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def failure_interval(failures: int, runs: int) -> tuple[float, float]:
    """The exact (Clopper-Pearson) 95% interval of a failure rate of ``failures`` in ``runs``."""
    interval = stats.binomtest(failures, runs).proportion_ci(confidence_level=CONFIDENCE, method="exact")
    return float(interval.low), float(interval.high)
