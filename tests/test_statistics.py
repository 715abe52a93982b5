"""rlcore/statistics.py against cases worked out by hand."""

from __future__ import annotations

import pytest

from rlcore.statistics import failure_interval, iqm, iqm_difference_interval, iqm_interval


def test_the_iqm_is_the_mean_of_the_middle_half_and_ignores_the_outer_quarters():
    assert iqm([1, 2, 3, 4, 5, 6, 7, 8]) == pytest.approx(4.5)  # mean of 3, 4, 5, 6
    assert iqm([1, 2, 3, 4, 5, 6, 7, 8000]) == pytest.approx(4.5)


def test_the_bootstrap_interval_of_two_runs_spans_their_resamples():
    # Resamples of [0, 4]: (0, 0), (0, 4), (4, 0), (4, 4), IQMs 0, 2, 2, 4 (n = 2 trims nothing):
    # P(0) = P(4) = 1/4, so the 2.5th and 97.5th percentiles are 0 and 4.
    assert iqm_interval([[0, 4]]) == (0.0, 4.0)


def test_the_bootstrap_interval_holds_the_iqm_and_resamples_each_stratum_on_its_own():
    low, high = iqm_interval([[10, 12, 14, 16, 18, 20, 22, 24]])
    assert low < iqm([10, 12, 14, 16, 18, 20, 22, 24]) < high
    # Two strata of constant values: every stratified resample keeps 4 of each, so the pooled IQM
    # is always that of [1, 1, 1, 1, 9, 9, 9, 9] = 5; a pooled resample would vary.
    assert iqm_interval([[1, 1, 1, 1], [9, 9, 9, 9]]) == (5.0, 5.0)
    assert iqm_interval([[3]]) is None  # one run: no interval
    assert iqm_interval([[2, 4, 6, 8]]) == iqm_interval([[2, 4, 6, 8]])  # seeded: the same every time


def test_a_difference_is_separable_only_when_its_interval_excludes_zero():
    low, high = iqm_difference_interval([1, 2, 3, 4, 5, 6], [101, 102, 103, 104, 105, 106])
    assert high < 0 and low >= -105 and high <= -95
    low, high = iqm_difference_interval([1, 5, 9, 2, 7, 4], [3, 8, 1, 6, 5, 2])
    assert low < 0 < high


def test_the_failure_interval_is_clopper_pearson():
    # 0 of 80: the upper bound solves (1 - p)^80 = 0.025, p = 1 - 0.025^(1/80)
    assert failure_interval(0, 80) == pytest.approx((0.0, 1 - 0.025 ** (1 / 80)))
    # 80 of 80, symmetric
    assert failure_interval(80, 80) == pytest.approx((0.025 ** (1 / 80), 1.0))
    low, high = failure_interval(8, 80)
    assert low < 0.1 < high
