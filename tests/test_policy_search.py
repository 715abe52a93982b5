"""Episodic policy search: the FD regression, batched rollouts, and a learning run per method."""

from __future__ import annotations

import os

import numpy as np
import pytest
import torch

from rlcore.algos.fd import regression_gradient
from rlcore.networks import mlp
from rlcore.rollout import Exploration, PolicyLayout, Rollouts, RolloutTask, gaussian_exploration

from .conftest import read_summary, train_in_process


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


@pytest.mark.parametrize("action_dim", [1, 2])
def test_linear_policy_acts_as_numpys_matrix_product(action_dim):
    """One action sums in python floats (rlcore/rollout.py): the very numbers of numpy's product."""
    rng = np.random.default_rng(3)
    layout = PolicyLayout(obs_dim=4, action_dim=action_dim)
    for _ in range(200):
        theta = rng.normal(size=layout.size) * rng.uniform(0.1, 100)
        ((weight, bias),) = layout.layers(theta)
        obs = rng.normal(size=4).astype(np.float32)
        action = layout.policy(theta)(obs)
        assert action.shape == (action_dim,) and action.dtype == np.float64
        np.testing.assert_array_equal(action, weight @ obs + bias)


@pytest.mark.parametrize("action_dim", [1, 2])
def test_gaussian_exploration_adds_numpys_noise(action_dim):
    """One action draws its noise in python floats (rlcore/rollout.py): the very numbers of
    a + sigma * N(0, I) drawn by numpy from the same generator."""
    layout = PolicyLayout(obs_dim=4, action_dim=action_dim)
    policy = layout.policy(np.random.default_rng(0).normal(size=layout.size))
    sigma = np.linspace(0.2, 0.7, action_dim)
    explore = gaussian_exploration(policy, sigma, np.random.default_rng(7))
    reference = np.random.default_rng(7)
    for obs in np.random.default_rng(1).normal(size=(300, 4)).astype(np.float32):
        action = explore(obs)
        assert action.shape == (action_dim,) and action.dtype == np.float64
        np.testing.assert_array_equal(action, policy(obs) + sigma * reference.standard_normal(action_dim))


@pytest.mark.parametrize("workers", [2, 3])
def test_batched_and_sequential_rollouts_give_identical_episodes(workers):
    """The population is split into interleaved shares: this process rolls out one, workers the rest."""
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
    batched = Rollouts("rlcore/CartPole-v0", {}, layout, workers=workers)
    batched.start_workers(wait=True)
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


def test_workers_start_only_after_enough_rollout_time_and_never_hold_one_up():
    layout = PolicyLayout(obs_dim=4, action_dim=1)
    tasks = [RolloutTask(theta=np.zeros(5), env_seed=k) for k in range(4)]
    patient = Rollouts("rlcore/CartPole-v0", {}, layout, workers=2, start_workers_after_s=60.0)
    eager = Rollouts("rlcore/CartPole-v0", {}, layout, workers=2, start_workers_after_s=0.0)
    try:
        expected = [e.episode_return for e in patient.run(tasks)]
        assert patient.started_workers == 0  # rollouts shorter than 60 s: no worker
        # the first population starts the worker and rolls out here, without waiting for it
        assert [e.episode_return for e in eager.run(tasks)] == expected
        assert eager.started_workers == 1
        eager.start_workers(wait=True)
        assert [e.episode_return for e in eager.run(tasks)] == expected
    finally:
        patient.close()
        eager.close()


def test_a_run_starts_no_more_rollout_processes_than_it_has_cpus():
    rollouts = Rollouts("rlcore/CartPole-v0", {}, PolicyLayout(obs_dim=4, action_dim=1), workers=1024)
    try:
        assert rollouts.workers == len(os.sched_getaffinity(0))
    finally:
        rollouts.close()


@pytest.mark.parametrize(
    "algo,seed,budget",
    [("cmaes", 0, 200), ("pgpe", 1, 300), ("fd", 2, 800), ("reinforce", 0, 800), ("enac", 17, 200), ("npg", 4, 200)],
)
def test_policy_search_balances_the_pole_with_a_linear_policy(run_dir, algo, seed, budget):
    # One rollout process: the same episodes as two (test_batched_and_sequential_rollouts_...), without their start-up
    train_in_process(
        run_dir, f"algo={algo}", f"seed={seed}", f"trainer.max_episodes={budget}", "trainer.rollout_workers=1"
    )
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, f"{algo} not solved within {budget} episodes: {summary}"
    assert summary["final_eval_return"] > 500


def one_dimensional_episode(theta: float, sigma: float, rng: np.random.Generator, steps: int = 5):
    """An episode of the 1-D linear controller a = theta * s + eps of seed 000 p.24-25."""
    from rlcore.episode import Episode

    states = rng.normal(0, 1, (steps, 1))
    actions = theta * states + sigma * rng.standard_normal((steps, 1))
    return Episode(0.0, steps, False, observations=states, actions=actions)


def test_score_vector_matches_the_closed_form_of_the_1d_linear_controller():
    """grad_theta log pi = (a - theta s) s / sigma^2, grad_sigma log pi = ((a - theta s)^2 - sigma^2) / sigma^3."""
    from rlcore.likelihood import score_vectors

    layout = PolicyLayout(obs_dim=1, action_dim=1)  # a = w s + b; the seed's controller has b = 0
    theta, sigma = 0.7, 0.4
    episode = one_dimensional_episode(theta, sigma, np.random.default_rng(0))
    psi = score_vectors(layout, np.array([theta, 0.0]), np.log([sigma]), [episode], "gaussian")[0]
    s, a = episode.observations[:, 0], episode.actions[:, 0]
    expected_theta = ((a - theta * s) * s / sigma**2).sum()
    expected_sigma = (((a - theta * s) ** 2 - sigma**2) / sigma**3).sum()
    assert psi[0] == pytest.approx(expected_theta)
    assert psi[2] / sigma == pytest.approx(expected_sigma)  # psi holds d/d(log sigma) = sigma * d/d(sigma)


def test_closed_form_score_of_a_linear_gaussian_policy_is_autograds():
    from rlcore.episode import Episode
    from rlcore.likelihood import autograd_score_vectors, score_vectors

    rng = np.random.default_rng(2)
    layout = PolicyLayout(obs_dim=4, action_dim=2)
    theta, log_sigma = rng.normal(size=layout.size), np.log([0.3, 1.7])
    episodes = [
        Episode(0.0, steps, False, observations=rng.normal(size=(steps, 4)), actions=rng.normal(size=(steps, 2)))
        for steps in (1, 7, 40)
    ]
    closed_form = score_vectors(layout, theta, log_sigma, episodes, "gaussian")
    np.testing.assert_allclose(closed_form, autograd_score_vectors(layout, theta, log_sigma, episodes, "gaussian"))


@pytest.mark.parametrize("estimator", ["reinforce", "enac", "fisher"])
def test_likelihood_ratio_updates_ascend_j(estimator):
    """J(theta) = -sum_t (a_t - 2 s_t)^2 is largest at theta = 2: from theta = 0 every estimate points up."""
    from rlcore.algos.enac import enac_gradient
    from rlcore.algos.npg import fisher_natural_gradient
    from rlcore.algos.reinforce import reinforce_gradient
    from rlcore.likelihood import score_vectors

    gradient = {"reinforce": reinforce_gradient, "enac": enac_gradient, "fisher": fisher_natural_gradient}[estimator]
    rng = np.random.default_rng(1)
    layout = PolicyLayout(obs_dim=1, action_dim=1)
    theta, sigma = np.array([0.0, 0.0]), 0.5
    episodes = [one_dimensional_episode(theta[0], sigma, rng) for _ in range(200)]
    returns = np.array([-((e.actions[:, 0] - 2 * e.observations[:, 0]) ** 2).sum() for e in episodes])
    direction = gradient(score_vectors(layout, theta, np.log([sigma]), episodes, "gaussian"), returns)
    assert direction[0] > 0 and abs(direction[1]) < direction[0]  # towards theta = 2; the bias b stays put


def test_sde_score_of_a_linear_policy_is_that_of_its_weight_draw():
    """a = (W + Theta_e^T) s + b: the episode's score is grad log N(W + Theta_e^T; W, sigma^2)."""
    from rlcore.likelihood import score_vectors

    layout = PolicyLayout(obs_dim=4, action_dim=1)
    theta, sigma = np.array([0.1, 3.0, 0.2, 0.6, 0.05]), 0.5
    rollouts = Rollouts("rlcore/CartPole-v0", {}, layout, workers=1)
    tasks = [
        RolloutTask(theta=theta, exploration=Exploration("sde", (sigma,), seed=k), record=True, env_seed=k)
        for k in range(2)
    ]
    episodes = rollouts.run(tasks)
    rollouts.close()
    psi = score_vectors(layout, theta, np.log([sigma]), episodes, "sde")
    for episode, row in zip(episodes, psi, strict=True):
        # the weight draw that explains the episode's actions, recovered from its states
        noise = episode.actions[:, 0] - episode.observations @ theta[:4] - theta[4]
        weight_draw, *_ = np.linalg.lstsq(episode.observations, noise, rcond=None)
        np.testing.assert_allclose(row[:4], weight_draw / sigma**2, rtol=1e-6)
        assert row[4] == 0  # the bias is not explored
        assert row[5] == pytest.approx((weight_draw**2 / sigma**2 - 1).sum())


def test_sde_noise_is_fixed_within_an_episode_and_scales_with_the_state():
    layout = PolicyLayout(obs_dim=4, action_dim=1)
    rollouts = Rollouts("rlcore/CartPole-v0", {}, layout, workers=1)
    task = RolloutTask(theta=np.zeros(5), exploration=Exploration("sde", (0.5,), seed=3), record=True, env_seed=0)
    episode = rollouts.run([task])[0]
    rollouts.close()
    # a = Theta_e^T s with one Theta_e for the whole episode: the actions are a linear function of the states
    solution, residual, *_ = np.linalg.lstsq(episode.observations, episode.actions, rcond=None)
    assert np.allclose(episode.observations @ solution, episode.actions, atol=1e-9)
