"""RBF features, LSPI's LSTDQ solve, LSPI on the cart-pole, the RBF actor-critic's TD updates."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from rlcore.algos.actor_critic import ActorCritic, ActorCriticConfig
from rlcore.algos.lspi import lstdq
from rlcore.errors import ConfigError
from rlcore.features import RBFFeatures

from .conftest import read_summary, train_in_process


def test_rbf_features_have_one_column_per_centre_and_peak_at_their_centre():
    rbf = RBFFeatures(centres=[2, 3], low=[0.0, -1.0], high=[1.0, 1.0], constant=True)
    assert rbf.size == 7 and rbf(np.zeros((5, 2))).shape == (5, 7)
    unnormalised = RBFFeatures(centres=[2, 3], low=[0.0, -1.0], high=[1.0, 1.0], normalised=False)
    assert unnormalised.widths.tolist() == [1.0, 1.0]
    for j, centre in enumerate(unnormalised.centres):
        phi = unnormalised(centre)
        assert phi[j] == pytest.approx(1.0) and phi.argmax() == j
    assert unnormalised(np.array([1.0, 0.0]))[0] == pytest.approx(np.exp(-1.0))  # 1 width away in x, 1 in y
    phi = rbf(np.array([[0.3, 0.2], [50.0, -50.0]]))
    assert np.allclose(phi[:, :6].sum(axis=1), 1.0) and np.all(phi[:, 6] == 1.0)  # normalised even far away
    linear = RBFFeatures(centres=[2, 3], low=[0.0, -1.0], high=[1.0, 3.0], constant=True, linear=True)
    assert linear.size == 9 and linear(np.array([0.75, -1.0]))[7:].tolist() == [0.5, -1.0]  # [-1, 1] over the range


@pytest.mark.parametrize(
    "kwargs,key",
    [
        ({"centres": [3, 0]}, "centres"),
        ({"centres": []}, "centres"),
        ({"widths": [0.5, 0.0]}, "widths"),
        ({"widths": [-1.0, 1.0]}, "widths"),
    ],
)
def test_rbf_grid_with_no_centres_or_non_positive_widths_is_refused(kwargs, key):
    arguments = {"centres": [3, 3], "low": [0.0, 0.0], "high": [1.0, 1.0], **kwargs}
    if not arguments["centres"]:
        arguments.update(low=[], high=[])
    with pytest.raises(ConfigError) as error:
        RBFFeatures(**arguments)
    assert error.value.key == key


def test_lstdq_weights_are_the_fixed_point_of_the_projected_bellman_backup():
    """Q = Phi w must equal the least-squares projection of r + gamma Phi' w onto the features."""
    rng = np.random.default_rng(0)
    features, next_features = rng.random((200, 12)), rng.random((200, 12))
    next_features[rng.random(200) < 0.1] = 0.0  # terminal transitions
    rewards, gamma = rng.random(200), 0.9
    weights = lstdq(features, rewards, next_features, gamma, ridge=0.0)
    projected, *_ = np.linalg.lstsq(features, rewards + gamma * next_features @ weights, rcond=None)
    assert np.allclose(weights, projected, atol=1e-8)
    regression, *_ = np.linalg.lstsq(features, rewards, rcond=None)  # gamma = 0: plain regression on r
    assert np.allclose(lstdq(features, rewards, next_features, 0.0, ridge=0.0), regression, atol=1e-8)


def test_lspi_balances_the_pole_from_1000_random_episodes(run_dir):
    train_in_process(run_dir, "experiment=lspi_cartpole", "seed=1")
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] == 1000, summary


def test_actor_critic_balances_the_pole_within_100_episodes(run_dir):
    train_in_process(run_dir, "experiment=actor_critic_cartpole", "seed=13", "trainer.max_episodes=100")
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, summary


def test_actor_critic_critic_and_actor_follow_the_traced_td_error():
    """By hand: delta = r + gamma V(s') - V(s); z_w = gamma lambda z_w + phi; z_theta likewise with n / sigma phi."""
    config = ActorCriticConfig(
        centres=[2], low=[-1.0], high=[1.0], initial_value=1.0, sigma=0.5, reward="env", trace_decay=0.5
    )
    box = gym.spaces.Box(-1.0, 1.0, shape=(1,))
    algo = ActorCritic(config, box, box, seed=0)
    obs, next_obs = np.array([0.2]), np.array([0.4])
    phi, next_phi = algo.rbf(obs), algo.rbf(next_obs)
    action = algo.act(obs, explore=True)
    noise = float(algo.noise[0])
    assert action[0] == pytest.approx(np.clip(config.sigma * noise, -1, 1), abs=1e-6)  # theta = 0
    td_error = 0.5 + config.gamma * 1.0 - 1.0
    algo.observe(obs, action, 0.5, next_obs, terminated=False)
    critic = 1.0 + config.critic_learning_rate * td_error * phi
    actor = config.actor_learning_rate * td_error * noise / config.sigma * phi
    assert np.allclose(algo.critic_weights, critic) and np.allclose(algo.actor_weights[:, 0], actor)
    algo.act(next_obs, explore=True)
    second_noise = float(algo.noise[0])
    terminal_td_error = 0.0 - float(next_phi @ critic)  # no bootstrap at a terminal
    algo.observe(next_obs, action, 0.0, obs, terminated=True)
    decay = config.gamma * config.trace_decay
    critic_trace = decay * phi + next_phi
    actor_trace = decay * noise / config.sigma * phi + second_noise / config.sigma * next_phi
    assert np.allclose(algo.critic_weights, critic + config.critic_learning_rate * terminal_td_error * critic_trace)
    assert np.allclose(algo.actor_weights[:, 0], actor + config.actor_learning_rate * terminal_td_error * actor_trace)
    assert algo.update()["td_error"] == pytest.approx((td_error**2 + terminal_td_error**2) / 2)
    algo.observe(np.array([-0.7]), action, 0.0, obs, terminated=False)  # a new episode: the traces restart
    assert np.allclose(algo.critic_trace, algo.rbf(np.array([-0.7])))


def test_actor_critic_failure_reward_is_minus_one_at_the_failing_step_only():
    config = ActorCriticConfig(centres=[1], low=[-1.0], high=[1.0], trace_decay=0.0)
    box = gym.spaces.Box(-1.0, 1.0, shape=(1,))
    algo = ActorCritic(config, box, box, seed=0)
    algo.act(np.array([0.0]), explore=True)
    algo.observe(np.array([0.0]), np.array([0.0]), 0.9, np.array([0.1]), terminated=False)
    assert algo.update()["td_error"] == pytest.approx(0.0)  # the env's 0.9 is ignored; V = 0 everywhere
    algo.observe(np.array([0.1]), np.array([0.0]), 0.9, np.array([0.2]), terminated=True)
    assert algo.update()["td_error"] == pytest.approx(1.0)
