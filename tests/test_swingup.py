"""The swing-up presets learn to swing the pole up (NFQ: and balance it), and the fit's cost stays bounded.

The learning runs could fail: the trainer's success test asks for 5 of 5 greedy episodes that end
with the pole upright (within 12 degrees) for their last 2 s, from a hanging start.
"""

from __future__ import annotations

import csv

import numpy as np
import torch

from rlcore.buffer import TransitionBuffer
from rlcore.networks import Standardizer

from .conftest import read_summary, train


def test_nfq_preset_swings_the_pole_up_and_balances_it(run_dir):
    train(run_dir, "experiment=nfq_swingup", "seed=0", "trainer.max_episodes=60")
    summary = read_summary(run_dir)
    assert summary["task"] == "swingup"
    assert summary["episodes_to_solve"] is not None, f"the pole did not come up within 60 episodes: {summary}"
    assert summary["final_eval_return"] > 500  # a hanging or spinning pole earns at most about 300


def test_nfqca_preset_learns_to_bring_the_pole_up(run_dir):
    """Within 60 episodes a greedy evaluation earns more than a hanging or spinning pole can (about
    300: the pole comes up and stays up for a while); untrained, it earns about 0-140.

    Whether seed 0 also solves the task within 60 episodes depends on the CPU (torch's kernels
    round differently, and the learning amplifies it): on a Xeon it does, on an EPYC the greedy
    return reaches 388 by episode 50. The benchmark (10/10 seeds solved) measures the solve.
    """
    train(run_dir, "experiment=nfqca_swingup", "seed=0", "trainer.max_episodes=60")
    with (run_dir / "metrics.csv").open() as rows:
        evaluations = [float(row["value"]) for row in csv.DictReader(rows) if row["tag"] == "eval/mean_reward"]
    assert read_summary(run_dir)["task"] == "swingup"
    assert max(evaluations) > 300, f"greedy returns: {evaluations}"


def test_a_capped_fit_samples_that_many_transitions_reproducibly():
    buffer = TransitionBuffer(2, ())
    for i in range(5000):
        buffer.add([i, -i], i % 3, float(i), [i + 1, -i - 1], False)
    everything = buffer.tensors()
    assert len(everything["rewards"]) == 5000
    first = buffer.tensors(1000, np.random.default_rng(7))
    again = buffer.tensors(1000, np.random.default_rng(7))
    assert len(first["rewards"]) == 1000 and len(torch.unique(first["rewards"])) == 1000  # without replacement
    torch.testing.assert_close(first["obs"], again["obs"])
    torch.testing.assert_close(first["obs"][:, 0], first["rewards"])  # rows stay whole transitions
    assert len(buffer.tensors(10_000, np.random.default_rng(7))["rewards"]) == 5000  # fewer stored: all


def test_fixed_input_scale_ignores_the_data():
    fixed = Standardizer(3, [2.0, 1.0, 10.0])
    fixed.fit(torch.randn(100, 3) * 50 + 7)
    torch.testing.assert_close(fixed(torch.tensor([[2.0, 1.0, 10.0]])), torch.ones(1, 3))
    fitted = Standardizer(3)
    data = torch.randn(100, 3) * 50 + 7
    fitted.fit(data)
    torch.testing.assert_close(fitted(data).mean(dim=0), torch.zeros(3), atol=1e-4, rtol=0)
