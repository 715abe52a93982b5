"""The bicycle (Randløv & Alstrøm's model) and LSPI with Lagoudakis & Parr's bicycle features."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import rlcore.envs  # noqa: F401 (registers the envs)
from rlcore.algos.lspi import LSPI, LSPIConfig, lstdq, state_action_features
from rlcore.envs.bicycle import ACTIONS, FALL_ANGLE, BicycleEnv, L, steer_into_the_lean
from rlcore.errors import ConfigError
from rlcore.features import BicycleFeatures

from .conftest import read_summary, train_in_process


def ride(env: gym.Env, policy, seed: int, max_steps: int) -> tuple[int, bool, bool]:
    """(steps, fell, succeeded) of one episode of at most ``max_steps`` steps."""
    obs, info = env.reset(seed=seed)
    for step in range(1, max_steps + 1):
        obs, _, terminated, _, info = env.step(policy(obs))
        if terminated:
            return step, True, info["is_success"]
    return max_steps, False, info["is_success"]


def observe_random_episodes(learner: LSPI, env: BicycleEnv, episodes: int) -> None:
    """Let ``learner`` (before its update: acting at random) observe ``episodes`` of at most 20 steps."""
    for episode in range(episodes):
        obs, _ = env.reset(seed=episode)
        for _ in range(20):
            action = learner.act(obs, explore=True)
            next_obs, reward, terminated, _, _ = env.step(action)
            learner.observe(obs, action, reward, next_obs, terminated)
            if terminated:
                break
            obs = next_obs


@pytest.mark.parametrize("task", ["balance", "goal"])
def test_the_bicycle_passes_gymnasiums_env_checker(task):
    check_env(BicycleEnv(task=task, start_spread=(0.1, 0.1, 0.1, 0.1, 1.0)), skip_render_check=True)


def test_it_starts_upright_at_rest_with_the_goal_a_right_angle_to_the_right():
    env = gym.make("rlcore/Bicycle-v0", task="goal")
    obs, _ = env.reset(seed=0)
    np.testing.assert_allclose(obs[:5], 0.0)
    assert obs[5] == pytest.approx(math.pi / 2, abs=0.01)
    assert env.unwrapped.distance == pytest.approx(1000.0, abs=0.01)
    assert env.spec.max_episode_steps == 72000


@pytest.mark.parametrize("action", range(len(ACTIONS)))
def test_an_uncontrolled_bicycle_falls_within_3_seconds(action):
    steps, fell, succeeded = ride(BicycleEnv(), lambda obs: action, seed=action, max_steps=300)
    assert fell and not succeeded, f"action {ACTIONS[action]} kept it up for {steps} steps"


@pytest.mark.parametrize("seed", range(3))
def test_steering_into_the_lean_keeps_it_up_for_a_minute(seed):
    steps, fell, succeeded = ride(BicycleEnv(), steer_into_the_lean, seed, max_steps=6000)
    assert not fell and succeeded, f"fell after {steps} steps"


def test_steering_into_the_lean_and_towards_the_goal_reaches_it_1_km_away():
    env = BicycleEnv(task="goal")
    steps, fell, succeeded = ride(env, lambda obs: steer_into_the_lean(obs, -0.02), seed=0, max_steps=40000)
    assert succeeded and not fell, f"after {steps} steps the goal is {env.distance:.0f} m away"
    assert steps > 36000  # 1 km at 10 km/h: 360 s at the least


def test_the_goal_task_pays_for_progress_and_punishes_the_fall():
    env = BicycleEnv(task="goal")
    rewards = {}
    for heading in (-math.pi / 2, math.pi / 2):  # towards the goal (+x), away from it
        env.reset(seed=0)
        env.x_f, env.y_f, env.heading = -L * math.sin(heading), 0.0, heading
        env.distance = env._distance_to_goal()
        _, rewards[heading], terminated, _, _ = env.step(1)
        assert not terminated
    metres_per_step = 10 / 3.6 * 0.01
    assert rewards[-math.pi / 2] == pytest.approx(0.01 * metres_per_step, rel=0.01)
    assert rewards[math.pi / 2] == pytest.approx(-0.01 * metres_per_step, rel=0.01)
    env.omega = FALL_ANGLE
    _, reward, terminated, _, info = env.step(1)
    assert terminated and reward == -1.0 and not info["is_success"]


@pytest.mark.parametrize("task", ["balance", "goal"])
def test_the_lean_reward_pays_for_a_lean_closer_to_upright(task):
    """Lagoudakis & Parr's bicycle.c: (omega / (pi/15))^2 - (omega' / (pi/15))^2 per step."""
    rewards = {}
    for lean_rate in (-1.0, 1.0):  # righting itself, falling further
        env = BicycleEnv(task=task)
        env.reset(seed=0)
        env.x_f, env.y_f, env.heading = L, 0.0, -math.pi / 2  # straight at the goal
        env.distance, env.omega, env.omega_dot = env._distance_to_goal(), 0.1, lean_rate
        lean_before = env.omega
        _, rewards[lean_rate], terminated, _, _ = env.step(1)
        assert not terminated
        lean_reward = (lean_before / FALL_ANGLE) ** 2 - (env.omega / FALL_ANGLE) ** 2
        progress = env.progress_reward * 10 / 3.6 * 0.01 if task == "goal" else 0.0
        assert rewards[lean_rate] == pytest.approx(lean_reward + progress, rel=1e-4)
    assert rewards[-1.0] > 0.01 > -0.01 > rewards[1.0]
    env = BicycleEnv(task="balance", lean_reward=0.0)
    env.reset(seed=0)
    env.omega, env.omega_dot = 0.1, -1.0
    assert env.step(1)[1] == 0.0


def test_training_starts_are_spread_and_evaluation_starts_are_not():
    spread = (0.2, 1.0, 1.0, 3.0, math.pi)
    env = BicycleEnv(start_spread=spread)
    starts = np.array([env.reset(seed=seed)[0] for seed in range(200)])
    theta, theta_dot, omega, omega_dot = starts[:, 0], starts[:, 1], starts[:, 2], starts[:, 3]
    for values, half_width in ((omega, 0.2), (omega_dot, 1.0), (theta, 1.0), (theta_dot, 3.0)):
        assert np.abs(values).max() <= half_width and np.abs(values).max() > 0.8 * half_width
    assert np.ptp(starts[:, 5]) > 5  # headings all round, so angles to the goal all round
    with pytest.raises(ValueError, match="5 half-widths"):
        BicycleEnv(start_spread=(0.1, 0.1))


def test_the_bicycle_features_are_lagoudakis_and_parrs_20():
    theta, theta_dot, omega, omega_dot, omega_ddot, psi = 0.3, -0.2, 0.1, 0.5, 7.0, -2.0
    phi = BicycleFeatures()(np.array([theta, theta_dot, omega, omega_dot, omega_ddot, psi]))
    q = -math.pi - psi
    expected = [1, omega, omega_dot, omega**2, omega_dot**2, omega * omega_dot, theta, theta_dot, theta**2,
                theta_dot**2, theta * theta_dot, omega * theta, omega * theta**2, omega**2 * theta,
                psi, psi**2, psi * theta, q, q**2, q * theta]  # fmt: skip
    np.testing.assert_allclose(phi, expected)


def test_lspi_with_the_bicycle_features_reaches_the_lstdq_fixed_point_of_its_greedy_policy():
    env = BicycleEnv(task="goal", start_spread=(0.2, 1.0, 1.0, 3.0, math.pi))
    config = LSPIConfig(basis="bicycle", gamma=0.8, n_random_episodes=50, tolerance=1e-9, max_iterations=50)
    learner = LSPI(config, env.observation_space, env.action_space, seed=0)
    observe_random_episodes(learner, env, 50)
    transitions = list(learner.transitions)
    losses = learner.update()
    assert losses["samples"] == len(transitions) and losses["policy_iterations"] < 50
    obs, actions, rewards, next_obs, terminated = (np.array(c) for c in zip(*transitions, strict=True))
    features, next_features = learner.features(obs), learner.features(next_obs)
    next_features[terminated] = 0.0
    greedy = (next_features @ learner.weights).argmax(axis=1)
    refit = lstdq(
        state_action_features(features, actions, 5),
        rewards,
        state_action_features(next_features, greedy, 5),
        config.gamma,
        config.ridge,
    )
    np.testing.assert_allclose(refit.reshape(5, -1).T, learner.weights, atol=1e-6)


def test_lspi_balances_the_bicycle_for_a_minute_from_random_episodes():
    """Lagoudakis & Parr's set-up: 5000 random episodes of 20 steps from near upright, discount 0.8.

    Without the lean reward (``lean_reward=0``) the same batch's greedy policy falls within 2 s."""
    env = BicycleEnv(task="balance", start_spread=(0.02, 0.05, 0.02, 0.05, math.pi))
    learner = LSPI(LSPIConfig(basis="bicycle", gamma=0.8, n_random_episodes=5000), env.observation_space,
                   env.action_space, seed=0)  # fmt: skip
    observe_random_episodes(learner, env, 5000)
    learner.update()
    steps, fell, _ = ride(BicycleEnv(), lambda obs: learner.act(obs, explore=False), seed=1000, max_steps=6000)
    assert not fell, f"the greedy policy fell after {steps} steps"


def test_lspis_first_iteration_evaluates_the_uniformly_random_policy():
    """At w = 0 every action ties: phi(s', pi(s')) is the mean over the 5 actions (ties broken at random)."""
    env = BicycleEnv(task="goal", start_spread=(0.02, 0.05, 0.02, 0.05, math.pi))
    config = LSPIConfig(basis="bicycle", gamma=0.9, n_random_episodes=30, max_iterations=1)
    learner = LSPI(config, env.observation_space, env.action_space, seed=0)
    observe_random_episodes(learner, env, 30)
    obs, actions, rewards, next_obs, terminated = (np.array(c) for c in zip(*learner.transitions, strict=True))
    learner.update()
    features, next_features = learner.features(obs), learner.features(next_obs)
    next_features[terminated] = 0.0
    uniform = np.tile(next_features, 5) / 5
    expected = lstdq(state_action_features(features, actions, 5), rewards, uniform, config.gamma, config.ridge)
    np.testing.assert_allclose(learner.weights, expected.reshape(5, -1).T)


def test_the_bicycle_features_need_the_bicycles_observations():
    with pytest.raises(ConfigError, match="the bicycle's features need its 6 observations"):
        LSPI(LSPIConfig(basis="bicycle"), gym.spaces.Box(-1, 1, (4,)), gym.spaces.Discrete(3), seed=0)


def test_nfq_acts_on_the_bicycles_float64_observations(run_dir):
    train_in_process(
        run_dir,
        "algo=nfq",
        "env=bicycle",
        "trainer.max_episodes=2",
        "trainer.episodes_per_iteration=2",
        "trainer.eval_episodes=1",
        "env.max_episode_steps=100",
    )
    assert read_summary(run_dir)["total_episodes"] == 2
