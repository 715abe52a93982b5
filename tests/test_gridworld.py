"""The gridworld: API conformance, its model, its success criterion, and exact DP on it."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import rlcore.envs  # noqa: F401
from rlcore.algos.policy_iteration import PolicyIteration, PolicyIterationConfig
from rlcore.algos.value_iteration import ValueIteration, ValueIterationConfig
from rlcore.envs.gridworld import GOAL_REWARD, PIT_REWARD, STEP_REWARD
from rlcore.mdp import model_of, solve_values

UP, RIGHT, DOWN, LEFT = range(4)


def make(**kwargs) -> gym.Env:
    return gym.make("rlcore/GridWorld-v0", **kwargs)


def solve(algo_class, config, env: gym.Env):
    algo = algo_class(config, env.observation_space, env.action_space, seed=0, env_model=env.unwrapped)
    algo.update()
    return algo


@pytest.mark.parametrize("slip", [0.0, 0.2])
@pytest.mark.parametrize("task", ["corner", "anywhere"])
def test_env_checker_passes(slip, task):
    check_env(make(slip=slip, task=task).unwrapped, skip_render_check=True)


def test_layout_of_the_default_grid():
    env = make().unwrapped
    assert env.observation_space.n == 225 and env.action_space.n == 4
    assert env.pit.sum() == 25 and env.pit.reshape(15, 15)[5:10, 5:10].all()
    assert (env.start, env.goal) == (210, 14)
    assert env.optimal_returns[env.start] == pytest.approx(28 * STEP_REWARD - STEP_REWARD + GOAL_REWARD)
    assert make().spec.max_episode_steps == 200


def test_steps_follow_the_transition_table():
    env = make(size=3)
    env.reset(seed=0)
    assert env.step(LEFT)[0] == 6  # the border: the agent stays
    obs, reward, terminated, _, _ = env.step(UP)
    assert (obs, reward, terminated) == (3, STEP_REWARD, False)
    obs, reward, terminated, _, _ = env.step(RIGHT)
    assert (obs, reward, terminated) == (4, PIT_REWARD, True)
    model = model_of(env.unwrapped)
    assert np.allclose(model.transitions.sum(axis=2), 1.0)
    assert np.all(model.transitions[model.terminal][:, :, model.terminal].sum(axis=2) == 1)


def test_slip_moves_sideways_with_its_probability():
    env = make(size=5, slip=0.3)
    env.reset(seed=0)
    from_left_edge = env.unwrapped.transitions[15, UP]  # (3, 0): up to 10, right to 16, left stays at 15
    assert from_left_edge[[10, 16, 15]] == pytest.approx([0.7, 0.15, 0.15])
    outcomes = []
    for _ in range(2000):
        env.unwrapped._state = 15
        outcomes.append(env.step(UP)[0])
    assert np.mean(np.array(outcomes) == 10) == pytest.approx(0.7, abs=0.04)


def test_success_needs_the_goal_with_the_optimal_return():
    env = make(size=3)
    env.reset(seed=0)
    *_, info = env.step(UP)
    assert not info["is_success"]
    env.step(UP)
    env.step(RIGHT)
    *_, terminated, _, info = env.step(RIGHT)
    assert terminated and info["is_success"]  # a shortest path: -1 -1 -1 +10
    env.reset()
    for action in (LEFT, UP, UP, RIGHT, RIGHT):
        *_, terminated, _, info = env.step(action)
    assert terminated and not info["is_success"]  # at the goal, one move too many


# The 3x3 grid solved by hand (gamma = 0.9): G at 2, pit at 4, start at 6; one step from the goal
# is worth +10, two steps -1 + 0.9 * 10 = 8, three -1 + 0.9 * 8 = 6.2, four -1 + 0.9 * 6.2 = 4.58.
HAND_SOLVED_3X3 = np.array([8.0, 10.0, 0.0, 6.2, 0.0, 10.0, 4.58, 6.2, 8.0])
HAND_POLICY_3X3 = {0: {RIGHT}, 1: {RIGHT}, 3: {UP}, 5: {UP}, 6: {UP, RIGHT}, 7: {RIGHT}, 8: {UP}}


@pytest.mark.parametrize(
    "algo_class,config",
    [
        (ValueIteration, ValueIterationConfig(gamma=0.9)),
        (PolicyIteration, PolicyIterationConfig(gamma=0.9)),
    ],
    ids=["value_iteration", "policy_iteration"],
)
def test_dp_matches_the_hand_solved_3x3_grid(algo_class, config):
    algo = solve(algo_class, config, make(size=3))
    assert np.allclose(algo.values, HAND_SOLVED_3X3, atol=1e-9)
    for state, best_actions in HAND_POLICY_3X3.items():
        assert algo.act(state, explore=False) in best_actions


@pytest.mark.parametrize("slip", [0.0, 0.2])
def test_value_and_policy_iteration_agree_on_the_15x15_grid(slip):
    env = make(slip=slip)
    by_values = solve(ValueIteration, ValueIterationConfig(), env)
    by_policies = solve(PolicyIteration, PolicyIterationConfig(), env)
    assert np.max(np.abs(by_values.values - by_policies.values)) < 1e-6
    model = model_of(env.unwrapped)
    q = model.rewards + 0.99 * model.transitions @ by_values.values
    states = np.arange(225)
    assert np.allclose(q[states, by_policies.policy], q.max(axis=1), atol=1e-6)  # both policies are optimal


def test_undiscounted_optimal_returns_are_the_value_iteration_fixed_point():
    env = make(slip=0.2).unwrapped
    values, _, residual = solve_values(model_of(env), gamma=1.0, tolerance=1e-12, max_sweeps=100_000)
    assert residual < 1e-12 and np.allclose(values, env.optimal_returns)
    assert env.optimal_returns[env.start] < make().unwrapped.optimal_returns[env.start]  # slipping costs
