"""Episodic policy search: the FD regression, batched rollouts, and a learning run per method."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from rlcore.algos.fd import regression_gradient
from rlcore.networks import mlp
from rlcore.rollout import Exploration, PolicyLayout, Rollouts, RolloutTask

from .conftest import read_summary, train


def test_fd_regression_recovers_the_gradient_despite_an_offset():
    """J = J_ref + dtheta^T g exactly: the intercept column absorbs J_ref (seed 000 p.18)."""
    rng = np.random.default_rng(0)
    gradient, reference = np.array([1.0, -2.0, 0.5]), 40.0
    perturbations = 0.1 * rng.standard_normal((20, 3))
    returns = reference + perturbations @ gradient
    estimate, reference_estimate = regression_gradient(perturbations, returns)
    np.testing.assert_allclose(estimate, gradient, atol=1e-9)
    assert reference_estimate == pytest.approx(reference)
    # Without the intercept the same data give a badly biased gradient.
    biased, *_ = np.linalg.lstsq(perturbations, returns, rcond=None)
    assert np.abs(biased - gradient).max() > 1.0


@pytest.mark.parametrize("hidden", [(), (8, 5)])
def test_numpy_policy_matches_the_torch_module_with_the_same_flat_parameters(hidden):
    layout = PolicyLayout(obs_dim=4, action_dim=2, hidden=hidden)
    module = mlp(4, list(hidden), 2, "tanh")
    theta = torch.nn.utils.parameters_to_vector(module.parameters()).detach().double().numpy()
    assert layout.size == len(theta)
    obs = np.array([0.1, -0.2, 0.3, 0.05])
    expected = module(torch.as_tensor(obs, dtype=torch.float32)).detach().numpy()
    np.testing.assert_allclose(layout.forward(layout.layers(theta), obs), expected, rtol=1e-5, atol=1e-6)


def test_batched_and_sequential_rollouts_give_identical_episodes():
    layout = PolicyLayout(obs_dim=4, action_dim=1)
    rng = np.random.default_rng(1)
    tasks = [RolloutTask(theta=rng.normal(0, 1, layout.size), env_seed=k) for k in range(4)]
    tasks.append(RolloutTask(theta=np.array([0.1, 3.0, 0.2, 0.6, 0.0]), env_seed=9))  # balances: 1000 steps
    tasks += [
        RolloutTask(theta=np.zeros(5), exploration=Exploration(kind, (0.3,), seed=5), env_seed=2)
        for kind in ("gaussian", "sde")
    ]
    tasks = [RolloutTask(theta=t.theta, exploration=t.exploration, record=True, env_seed=t.env_seed) for t in tasks]
    sequential = Rollouts("rlcore/CartPole-v0", {}, layout, workers=1)
    batched = Rollouts("rlcore/CartPole-v0", {}, layout, workers=2)
    try:
        first, second = sequential.run(tasks), batched.run(tasks)
    finally:
        sequential.close()
        batched.close()
    assert [e.episode_return for e in first] == [e.episode_return for e in second]
    assert first[4].length == 1000 and first[4].success
    for a, b in zip(first, second, strict=True):
        np.testing.assert_array_equal(a.actions, b.actions)
    # exploration noise changes the actions
    assert not np.allclose(first[5].actions, 0) and not np.allclose(first[6].actions, 0)


@pytest.mark.parametrize(
    "algo,seed,budget",
    [("cmaes", 1, 200), ("pgpe", 1, 300), ("fd", 2, 800)],
)
def test_policy_search_balances_the_pole_with_a_linear_policy(run_dir, algo, seed, budget):
    train(run_dir, f"algo={algo}", f"seed={seed}", f"trainer.max_episodes={budget}")
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, f"{algo} not solved within {budget} episodes: {summary}"
    assert summary["final_eval_return"] > 500
