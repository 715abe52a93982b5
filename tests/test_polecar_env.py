"""The pole-balancing car on a floor (Bocsi & Csato's robot): API, physics sanity, the arena."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import rlcore.envs  # noqa: F401
from rlcore.envs.polecar import ANGLE_LIMIT, ARENA_LIMIT


def make(**kwargs) -> gym.Env:
    return gym.make("rlcore/PoleCar-v0", **kwargs)


@pytest.mark.parametrize("actions", ["continuous", "discrete"])
def test_env_checker_passes(actions):
    check_env(make(actions=actions).unwrapped, skip_render_check=True)


# at the default 10 ms step the contact (its time constant 20 ms, two steps) gives a little more
@pytest.mark.parametrize(("timestep", "height_change"), [(0.01, 3e-3), (0.002, 1e-3)])
def test_the_car_rolls_on_its_wheels_with_the_cart_poles_masses_and_force(timestep, height_change):
    env = make(timestep=timestep).unwrapped
    assert env.model.opt.timestep == timestep and env.frame_skip == round(0.02 / timestep)
    assert env.model.body_subtreemass[env.model.body("car").id] == pytest.approx(1.1)  # car 1.0, pole 0.1
    assert env.dt == pytest.approx(0.02) and make().spec.max_episode_steps == 1000
    assert "slider" not in [env.model.joint(i).name for i in range(env.model.njnt)]  # no rail: a free car
    env.reset(seed=0)
    env.data.qpos[env._hinge_qpos] = 0.0
    env.step(np.ones(1, np.float32))
    traction = env.data.qfrc_actuator[env._wheel_qvel].sum() / env._wheel_radius
    assert traction == pytest.approx(10.0)  # four motors of 0.125 N m on 0.05 m wheels
    heights = [env.data.qpos[2]]
    for _ in range(10):
        env.step(np.ones(1, np.float32))
        heights.append(env.data.qpos[2])
    assert np.ptp(heights) < height_change  # it drives on its wheels, neither sinking nor jumping
    assert env.data.qvel[0] > 0.1  # and full torque moves it forward


def test_uncontrolled_pole_falls():
    env = make()
    env.reset(seed=0)
    steps, terminated = 0, False
    while not terminated and steps < 1000:
        obs, _, terminated, _, info = env.step(np.zeros(1, np.float32))
        steps += 1
    assert terminated and not info["is_success"] and abs(obs[1]) > ANGLE_LIMIT
    assert steps < 150


def state_feedback(obs: np.ndarray) -> np.ndarray:
    """A hand-tuned linear controller: drive under the pole, and back towards the centre."""
    x, theta, x_dot, theta_dot = obs
    return np.array([np.clip(0.1 * x + 4.0 * theta + 0.3 * x_dot + 0.8 * theta_dot, -1, 1)], np.float32)


@pytest.mark.parametrize(("seed", "timestep"), [(0, 0.01), (1, 0.01), (2, 0.01), (0, 0.002)])
def test_state_feedback_balances_for_the_whole_episode(seed, timestep):
    env = make(timestep=timestep)
    obs, _ = env.reset(seed=seed)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(state_feedback(obs))
        steps += 1
        assert 0.0 <= reward <= 1.0
        if terminated or truncated:
            break
    assert truncated and not terminated and steps == 1000 and info["is_success"]
    assert abs(obs[0]) < 0.5 and abs(obs[1]) < 0.05


def test_the_episode_fails_when_the_car_leaves_the_arena():
    env = make()
    obs, _ = env.reset(seed=0)
    for _ in range(1000):  # balance while drifting forward, until past the arena's edge
        target = obs[0] - 4.0
        obs, _, terminated, _, _ = env.step(state_feedback(np.array([target, *obs[1:]], np.float32)))
        if terminated:
            break
    assert terminated and obs[0] > ARENA_LIMIT and abs(obs[1]) < ANGLE_LIMIT


def test_discrete_actions_apply_the_listed_traction():
    env = make(actions="discrete", discrete_forces=(-10.0, 0.0, 5.0))
    assert env.action_space == gym.spaces.Discrete(3)
    env.reset(seed=0)
    car = env.unwrapped
    env.step(2)
    assert car.data.qfrc_actuator[car._wheel_qvel].sum() / car._wheel_radius == pytest.approx(5.0)
    env.step(0)
    assert car.data.qfrc_actuator[car._wheel_qvel].sum() / car._wheel_radius == pytest.approx(-10.0)


def test_same_seed_same_episode():
    def rollout(seed):
        env = make()
        obs, _ = env.reset(seed=seed)
        trace = [obs]
        for _ in range(50):
            obs, *_ = env.step(state_feedback(obs))
            trace.append(obs)
        return np.array(trace)

    np.testing.assert_array_equal(rollout(3), rollout(3))
    assert not np.array_equal(rollout(3), rollout(4))


def test_the_start_is_near_upright_with_the_wheels_rolling_with_the_car():
    env = make().unwrapped
    obs, _ = env.reset(seed=5)
    assert np.all(np.abs(obs) <= 0.05 + 1e-6)
    wheel_speeds = env.data.qvel[env._wheel_qvel]
    np.testing.assert_allclose(wheel_speeds * env._wheel_radius, obs[2], rtol=1e-5)
    assert math.isclose(obs[1], env.data.qpos[env._hinge_qpos], abs_tol=1e-6)  # the car starts level


@pytest.mark.parametrize(
    "bad",
    [
        {"task": "swingup"},
        {"actions": "both"},
        {"actions": "discrete", "discrete_forces": (20.0, 0.0)},
        {"timestep": 0.003},
        {"timestep": 0.0},
    ],
)
def test_bad_options_are_refused(bad):
    with pytest.raises(ValueError, match=list(bad)[-1]):
        make(**bad)
