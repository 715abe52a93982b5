"""The pole-balancing car: API conformance, physical parameters and physics sanity."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import rlcore.envs  # noqa: F401
from rlcore.envs.cartpole import ANGLE_LIMIT


def make(**kwargs) -> gym.Env:
    return gym.make("rlcore/CartPole-v0", **kwargs)


@pytest.mark.parametrize("task", ["balance", "swingup"])
@pytest.mark.parametrize("actions", ["continuous", "discrete"])
@pytest.mark.parametrize("observation", ["angle", "sincos"])
def test_env_checker_passes(task, actions, observation):
    check_env(make(task=task, actions=actions, observation=observation).unwrapped, skip_render_check=True)


def test_sincos_observation_is_the_angle_on_the_unit_circle_and_continuous_at_the_bottom():
    angle_env, sincos_env = make(task="swingup"), make(task="swingup", observation="sincos")
    angle_obs, _ = angle_env.reset(seed=5)
    sincos_obs, _ = sincos_env.reset(seed=5)
    assert sincos_env.observation_space.shape == (5,)
    jumps = {"angle": 0.0, "sincos": 0.0}
    for step in range(150):  # pumping swings that pass the bottom (theta = +-pi) again and again
        action = np.ones(1, np.float32) * (-1) ** (step // 20)
        next_angle_obs, *_ = angle_env.step(action)
        next_sincos_obs, *_ = sincos_env.step(action)
        x, theta, x_dot, theta_dot = next_angle_obs
        np.testing.assert_allclose(next_sincos_obs, [x, math.cos(theta), math.sin(theta), x_dot, theta_dot], atol=1e-5)
        jumps["angle"] = max(jumps["angle"], abs(next_angle_obs[1] - angle_obs[1]))
        jumps["sincos"] = max(jumps["sincos"], np.abs(next_sincos_obs[1:3] - sincos_obs[1:3]).max())
        angle_obs, sincos_obs = next_angle_obs, next_sincos_obs
    assert jumps["angle"] > 6  # the wrapped angle jumps by about 2 pi where the pole passes the bottom
    assert jumps["sincos"] < 0.5  # its cos and sin move by at most one control step's rotation


def test_physical_parameters_are_the_classic_ones():
    wrapped = make()
    env = wrapped.unwrapped
    model = env.model
    cart, pole = model.body("cart").id, model.body("pole").id
    assert model.body_mass[cart] == pytest.approx(1.0)
    assert model.body_mass[pole] == pytest.approx(0.1)
    pole_geom = model.geom("pole")
    assert 2 * pole_geom.size[1] == pytest.approx(1.0)  # capsule half-length 0.5 m
    assert env.max_force == pytest.approx(10.0)
    assert env.dt == pytest.approx(0.02)  # 50 Hz control
    assert wrapped.spec.max_episode_steps == 1000


def test_uncontrolled_pole_falls():
    env = make()
    env.reset(seed=0)
    env.unwrapped.data.qpos[1] = 0.05
    steps, terminated = 0, False
    while not terminated and steps < 1000:
        _, _, terminated, _, info = env.step(np.zeros(1, np.float32))
        steps += 1
    assert terminated and not info["is_success"]
    assert steps < 150  # a 1 m pole tilted 0.05 rad falls past 12 degrees within 3 s


def lqr_like_controller(obs: np.ndarray) -> np.ndarray:
    """A hand-tuned state feedback u = -K s that keeps the pole up and the cart centred."""
    x, theta, x_dot, theta_dot = obs
    force = 1.0 * x + 30.0 * theta + 2.0 * x_dot + 6.0 * theta_dot
    return np.array([np.clip(force / 10.0, -1, 1)], np.float32)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_state_feedback_balances_for_the_whole_episode(seed):
    env = make()
    obs, _ = env.reset(seed=seed)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(lqr_like_controller(obs))
        steps += 1
        assert 0.0 <= reward <= 1.0
        if terminated or truncated:
            break
    assert truncated and not terminated and steps == 1000 and info["is_success"]


def test_balance_fails_when_the_cart_leaves_the_rail():
    env = make()
    env.reset(seed=0)
    for _ in range(1000):
        _, _, terminated, _, _ = env.step(np.ones(1, np.float32))
        x, theta = env.unwrapped.data.qpos
        if terminated:
            break
    assert terminated and (abs(x) > 2.4 or abs(theta) > ANGLE_LIMIT)


def test_swingup_starts_hanging_and_never_terminates():
    env = make(task="swingup", max_episode_steps=200)
    obs, _ = env.reset(seed=0)
    assert abs(abs(obs[1]) - math.pi) < 0.1
    for step in range(200):
        _, reward, terminated, truncated, info = env.step(np.ones(1, np.float32) * (-1) ** (step // 25))
        assert not terminated
    assert truncated and info["is_success"] is False


def test_discrete_actions_apply_the_listed_forces():
    env = make(actions="discrete", discrete_forces=(-10.0, 0.0, 10.0))
    assert env.action_space == gym.spaces.Discrete(3)
    env.reset(seed=0)
    env.step(2)
    assert env.unwrapped.data.qfrc_actuator[0] == pytest.approx(10.0)  # newtons on the slider
    env.step(0)
    assert env.unwrapped.data.qfrc_actuator[0] == pytest.approx(-10.0)


def test_same_seed_same_episode():
    def rollout(seed):
        env = make()
        obs, _ = env.reset(seed=seed)
        trace = [obs]
        for _ in range(50):
            obs, *_ = env.step(lqr_like_controller(obs))
            trace.append(obs)
        return np.array(trace)

    np.testing.assert_array_equal(rollout(3), rollout(3))
    assert not np.array_equal(rollout(3), rollout(4))


@pytest.mark.parametrize(
    "bad",
    [
        {"task": "fly"},
        {"actions": "both"},
        {"actions": "discrete", "discrete_forces": (20.0, 0.0)},
        {"observation": "pixels"},
    ],
)
def test_bad_options_are_refused(bad):
    with pytest.raises(ValueError, match=list(bad)[-1]):
        make(**bad)
