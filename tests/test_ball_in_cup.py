"""The ball-in-cup arm, dynamic motor primitives, PoWER, and scripts/evaluate.py."""

from __future__ import annotations

import sys

import gymnasium as gym
import numpy as np
import pytest
import torch
from gymnasium.utils.env_checker import check_env

import rlcore.envs  # noqa: F401
from rlcore.algos.episodic import dmp_layout
from rlcore.algos.power import PoWER, PoWERConfig, power_update, returns_to_go, variance_update
from rlcore.dmp import DynamicMotorPrimitives
from rlcore.envs import ball_in_cup
from rlcore.episode import Episode
from rlcore.likelihood import score_vectors
from rlcore.rollout import Rollouts, RolloutTask

from .conftest import evaluate, evaluate_script, read_summary, train_in_process


def make(**kwargs) -> gym.Env:
    return gym.make("rlcore/BallInCup-v0", **kwargs)


def imitation_layout():
    env = make()
    return dmp_layout(PoWERConfig(), env.observation_space, env.action_space)


@pytest.mark.parametrize("task", ball_in_cup.TASKS)
def test_env_checker_passes(task):
    check_env(make(task=task).unwrapped, skip_render_check=True)


def test_noisy_starts_move_the_arm_a_little_and_swing_the_ball_on_its_taut_string():
    env = make(task="catch_noisy")
    starts = []
    for seed in range(20):
        obs, _ = env.reset(seed=seed)
        raw = env.unwrapped
        anchor = raw.data.site("anchor").xpos[[0, 2]]
        assert np.linalg.norm(obs[6:] - anchor) == pytest.approx(ball_in_cup.STRING_LENGTH, abs=1e-4)
        ball_velocity = raw.data.qvel[raw._ball_qvel]
        assert abs(ball_velocity @ (obs[6:] - anchor)) < 1e-6  # along the ball's circle
        assert np.abs(obs[:3]).max() <= ball_in_cup.ARM_ANGLE_NOISE + 1e-6
        assert np.abs(obs[3:6]).max() <= ball_in_cup.ARM_VELOCITY_NOISE + 1e-6
        starts.append(obs)
    spread = np.ptp(np.array(starts), axis=0)
    assert spread[:6].min() > 0.5 * ball_in_cup.ARM_ANGLE_NOISE and spread[6] > 0.02  # they differ
    np.testing.assert_array_equal(make(task="catch").reset(seed=3)[0], make(task="catch").reset(seed=4)[0])


def test_the_ball_hangs_below_the_cup_at_rest():
    env = make()
    obs, _ = env.reset(seed=0)
    raw = env.unwrapped
    for _ in range(100):  # 1 s holding the rest pose
        obs, reward, _, _, info = env.step(np.zeros(3, np.float32))
        assert reward == 0.0 and not info["is_success"]
    anchor = raw.data.site("anchor").xpos
    ball_x, ball_z = obs[6:]
    assert ball_x == pytest.approx(anchor[0], abs=0.005)
    assert anchor[2] - ball_z == pytest.approx(0.3, abs=0.005)  # the string's length, taut
    np.testing.assert_allclose(obs[:6], 0.0, atol=0.01)  # the servos hold the arm still
    lateral, height = raw.ball_in_cup_frame()
    assert height < -ball_in_cup.CUP_DEPTH  # below the cup, not in it


def test_the_servos_track_the_integrated_accelerations():
    env = make()
    env.reset(seed=0)
    acceleration = np.array([5.0, -5.0, 5.0], np.float32)
    for _ in range(30):  # 0.3 s: the reference reaches 0.225 rad
        obs, *_ = env.step(acceleration)
    np.testing.assert_allclose(obs[:3], [0.225, -0.225, 0.225], atol=0.02)


def test_the_demonstration_starts_and_ends_at_rest_in_the_rest_pose():
    trajectory = ball_in_cup.demonstration()
    raw = make().unwrapped
    np.testing.assert_allclose(trajectory[0], raw.initial_arm_angles, atol=0.01)
    np.testing.assert_allclose(trajectory[-1], raw.initial_arm_angles, atol=0.01)
    np.testing.assert_allclose(trajectory[-2], trajectory[-1], atol=1e-3)


def test_dmp_imitation_reproduces_the_demonstration():
    layout = imitation_layout()
    dmp, theta = layout.dmp, np.array(layout.imitation)
    assert dmp.basis_functions == 31 and layout.size == 93
    trajectory = ball_in_cup.demonstration()
    positions = dmp.positions(dmp.accelerations(theta, len(trajectory)))
    assert np.abs(positions - trajectory).max() < 0.005  # rad; the swing spans 2 rad
    # and the arm follows it: the episode's joint angles stay close to the demonstration
    env = make()
    obs, _ = env.reset(seed=0)
    policy, angles = layout.policy(theta), [obs[:3]]
    for _ in range(len(trajectory) - 1):
        obs, *_ = env.step(policy(obs))
        angles.append(obs[:3])
    assert np.abs(np.array(angles) - trajectory).max() < 0.1


def test_dmp_accelerations_are_affine_in_the_weights():
    dmp = DynamicMotorPrimitives(5, 1.0, 0.01, (0.2, -0.1), (0.0, 0.3))
    theta = np.random.default_rng(0).normal(0, 50, 10)
    offset, jacobian = dmp.action_jacobian(120)
    np.testing.assert_allclose(offset + jacobian @ theta, dmp.accelerations(theta, 120), atol=1e-9)
    positions = dmp.positions(dmp.accelerations(np.zeros(10), 400))
    np.testing.assert_allclose(positions[-1], dmp.goal, atol=1e-3)  # the spring settles at the goal
    controller = dmp.controller(theta)
    np.testing.assert_allclose([controller(None) for _ in range(120)], dmp.accelerations(theta, 120))


def test_the_imitation_does_not_catch_the_ball_yet():
    layout = imitation_layout()
    rollouts = Rollouts("rlcore/BallInCup-v0", {}, layout, workers=1)
    episode = rollouts.run([RolloutTask(theta=np.array(layout.imitation), record=True)])[0]
    assert not episode.success
    assert 0 < episode.episode_return < 0.5  # the ball flies over the rim's height, outside the cup
    assert episode.rewards.min() >= 0 and np.count_nonzero(episode.rewards) >= 1  # where it passes the rim


def test_power_update_is_the_returns_weighted_mean_of_the_exploration():
    theta = np.array([1.0, 2.0])
    parameters = np.array([[2.0, 2.0], [1.0, 5.0]])
    to_go = np.array([[3.0, 3.0, 0.0], [1.0, 1.0, 1.0]])  # Q_k(t)
    # W(t): the first parameter's basis function is active at t=0, the second's at t=2
    weights = np.array([[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]])
    # first: (3*1 + 3*.5) * 1 + (1 + .5) * 0 over 4.5 + 1.5; second: (1.5 * 0 + 1.5 * 3) / (1.5 + 1.5)
    np.testing.assert_allclose(power_update(theta, parameters, to_go, weights), [1.0 + 4.5 / 6, 2.0 + 1.5])
    np.testing.assert_array_equal(returns_to_go(np.array([0.0, 0.0, 0.7, 0.0])), [0.7, 0.7, 0.7, 0.0])


def test_dmp_score_vector_is_the_gaussian_score_of_its_accelerations():
    """psi = sum_t J_t^T (a_t - mu_t) / sigma^2 for a ~ N(mu_t = offset_t + J_t theta, sigma^2)."""
    layout = imitation_layout()
    theta = np.array(layout.imitation)
    rng = np.random.default_rng(0)
    offset, jacobian = layout.dmp.action_jacobian(20)
    sigma = np.array([2.0, 3.0, 4.0])
    actions = offset + jacobian @ theta + sigma * rng.standard_normal((20, 3))
    episode = Episode(0.0, 20, False, observations=np.zeros((20, 8)), actions=actions)
    psi = score_vectors(layout, theta, np.log(sigma), [episode], "gaussian")[0]
    residual = (actions - offset - jacobian @ theta) / sigma**2
    np.testing.assert_allclose(psi[: layout.size], np.einsum("tdn,td->n", jacobian, residual), rtol=1e-8)


def test_the_far_demonstration_does_not_bring_the_ball_to_the_rim_from_the_noisy_starts():
    env = make(task="catch_noisy")
    layout = dmp_layout(PoWERConfig(demonstration="ball_in_cup_far"), env.observation_space, env.action_space)
    rollouts = Rollouts("rlcore/BallInCup-v0", {"task": "catch_noisy"}, layout, workers=1)
    episodes = rollouts.run([RolloutTask(theta=np.array(layout.imitation), env_seed=s) for s in range(5)])
    assert [e.episode_return for e in episodes] == [0.0] * 5 and not any(e.success for e in episodes)


def test_power_learns_to_catch_from_4_of_5_noisy_starts(run_dir):
    train_in_process(run_dir, "experiment=power_ball_in_cup_noisy", "seed=4", "trainer.max_episodes=40")
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, f"not caught from 4 of 5 noisy starts in 40 rollouts: {summary}"
    assert summary["final_eval_return"] > 0.78 * 0.8  # the passes of at least 4 of 5 inside the cup's walls


def test_power_catches_the_ball_and_evaluate_replays_it(run_dir):
    train_in_process(run_dir, "experiment=power_ball_in_cup", "seed=0", "trainer.max_episodes=40")
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, f"not caught within 40 rollouts: {summary}"
    assert summary["final_eval_return"] > 0.78  # the ball passed the rim inside the cup's walls
    evaluation = evaluate(f"run_dir={run_dir}", "episodes=1", "video=false")
    assert evaluation["success_rate"] == 1.0 and evaluation["video"] is None
    assert evaluation["mean_return"] == pytest.approx(summary["final_eval_return"])


def test_evaluate_writes_a_video_of_a_cartpole_run(run_dir):
    train_in_process(run_dir, "algo=cmaes", "seed=0", "trainer.max_episodes=8", "trainer.rollout_workers=1")
    evaluation = evaluate("--run-dir", str(run_dir), "--episodes", "5", "--video-episode", "3")
    assert evaluation["episodes"] == 5 and len(evaluation["results"]) == 5
    # the trainer's last evaluation, replayed from the checkpoint: the same start states and returns
    assert evaluation["mean_return"] == pytest.approx(read_summary(run_dir)["final_eval_return"], rel=1e-5)
    if evaluation["video"] is None:
        pytest.skip(f"no video: {evaluation['no_video_reason']}")
    from PIL import Image

    assert evaluation["video_episode"] == 3
    with Image.open(evaluation["video"]) as gif:  # the third episode's frames, one every other step
        assert gif.n_frames == 1 + evaluation["results"][2]["length"] // 2 and gif.size == (320, 240)
    assert list((run_dir / "evaluation").glob("events.out.tfevents.*"))


@pytest.mark.parametrize(
    "argv,message",
    [
        (["run_dir={tmp}"], "error: run_dir={tmp} is not allowed; it has no .hydra/config.yaml\n"),
        (["--run-dir", "{tmp}", "--episodes", "0"], "error: episodes=0 is not allowed; episodes >= 1\n"),
        (
            ["run_dir={tmp}", "episodes=2", "video_episode=3"],
            "error: video_episode=3 is not allowed; 1 <= video_episode <= episodes (2)\n",
        ),
    ],
)
def test_evaluate_refuses_bad_input_in_one_line(tmp_path, capsys, monkeypatch, argv, message):
    monkeypatch.setattr(sys, "argv", ["evaluate.py", *(arg.format(tmp=tmp_path) for arg in argv)])
    with pytest.raises(SystemExit) as exit_info:
        evaluate_script().main()
    assert exit_info.value.code == 2
    assert capsys.readouterr().err == message.format(tmp=tmp_path)


def test_power_variance_update_is_the_returns_weighted_squared_exploration():
    parameters = np.array([[1.0, 0.0], [3.0, 2.0]])
    variance = variance_update(np.zeros(2), parameters, np.array([1.0, 3.0]))
    np.testing.assert_allclose(variance, [(1 * 1 + 9 * 3) / 4, (0 + 4 * 3) / 4])


@pytest.mark.parametrize("adapt_variance,memory", [(False, 0), (True, 4)])
def test_power_resumes_from_its_state_dict(tmp_path, adapt_variance, memory):
    """A checkpointed PoWER continues exactly like one that was never stopped."""
    env = make()
    config = PoWERConfig(n_best=3, adapt_variance=adapt_variance, variance_best=5, memory=memory)
    rollouts = Rollouts("rlcore/BallInCup-v0", {}, imitation_layout(), workers=1)

    def iterate(algo, iterations):
        for _ in range(iterations):
            algo.tell(rollouts.run(algo.ask()))

    uninterrupted = PoWER(config, env.observation_space, env.action_space, seed=1)
    iterate(uninterrupted, 6)
    stopped = PoWER(config, env.observation_space, env.action_space, seed=1)
    iterate(stopped, 3)
    torch.save(stopped.state_dict(), tmp_path / "power.pt")
    resumed = PoWER(config, env.observation_space, env.action_space, seed=1)
    resumed.load_state_dict(torch.load(tmp_path / "power.pt", weights_only=False))
    iterate(resumed, 3)
    np.testing.assert_array_equal(resumed.theta, uninterrupted.theta)
    np.testing.assert_array_equal(resumed.best_returns, uninterrupted.best_returns)
    np.testing.assert_array_equal(resumed.sigma, uninterrupted.sigma)
    assert (resumed.sigma != config.sigma).any() == adapt_variance  # adapted, or kept constant
    np.testing.assert_array_equal(resumed.best_numbers, uninterrupted.best_numbers)
    assert not memory or resumed.best_numbers.min() >= 6 - memory  # the rollouts before the memory are gone
    assert not np.array_equal(resumed.theta, np.array(imitation_layout().imitation))  # it did learn something
