"""The tabular learners and the state discretizer: each learner finds the optimal path on a small grid."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from rlcore.algos.mc import MonteCarlo, MonteCarloConfig
from rlcore.discretizer import StateDiscretizer
from rlcore.errors import ConfigError
from rlcore.run import run

from .conftest import compose_train, logged, read_summary


def test_discretizer_numbers_the_boxes_row_major_and_clips_outside_the_range():
    discretizer = StateDiscretizer(bins=[2, 3], low=[0.0, -1.0], high=[1.0, 2.0])
    assert discretizer.n_states == 6
    centres = [((i + 0.5) / 2, -1 + j + 0.5) for i in range(2) for j in range(3)]
    assert [discretizer(np.array(c)) for c in centres] == list(range(6))
    assert discretizer(np.array([-5.0, 9.0])) == 2 and discretizer(np.array([5.0, -9.0])) == 3


def test_a_dimension_with_one_bin_is_ignored():
    discretizer = StateDiscretizer(bins=[1, 4], low=[0.0, 0.0], high=[1.0, 1.0])
    assert discretizer(np.array([-100.0, 0.3])) == discretizer(np.array([100.0, 0.3])) == 1


def train_in_process(run_dir, overrides: list[str]) -> dict:
    run(compose_train("trainer.progress=false", *overrides), run_dir)
    return read_summary(run_dir)


@pytest.mark.parametrize("algo,budget", [("qlearning", 300), ("sarsa", 300), ("mc", 500)])
def test_learner_finds_the_optimal_path_on_a_5x5_grid(tmp_path, algo, budget):
    """Success means the greedy episode reaches the goal with DP's optimal return (-7 + 10 = 3)."""
    summary = train_in_process(
        tmp_path, [f"algo={algo}", "env=gridworld", "env.size=5", f"trainer.max_episodes={budget}"]
    )
    assert summary["episodes_to_solve"] is not None, f"{algo} not optimal within {budget} episodes: {summary}"
    assert summary["final_eval_return"] == pytest.approx(3.0)
    assert len(logged(tmp_path, "train/value_error_mean")) == summary["iterations"]  # the learning curve vs V*


@pytest.mark.parametrize("algo", ["value_iteration", "policy_iteration"])
def test_dp_solves_the_15x15_grid_at_its_first_update(tmp_path, algo):
    summary = train_in_process(tmp_path, [f"algo={algo}", "env=gridworld"])
    assert summary["episodes_to_solve"] == 5 and summary["final_eval_return"] == pytest.approx(-17.0)


def test_qlearning_on_the_discretized_cartpole_balances_the_pole(tmp_path):
    summary = train_in_process(tmp_path, ["experiment=qlearning_cartpole", "seed=0", "trainer.max_episodes=300"])
    assert summary["episodes_to_solve"] is not None, f"not solved within 300 episodes: {summary}"
    assert logged(tmp_path, "train/q_loss") and not logged(tmp_path, "train/value_error_mean")  # no model


def one_step_mc(step_size: str) -> MonteCarlo:
    """MC on a 3-state, 2-action table, undiscounted, learning_rate 0.1."""
    config = MonteCarloConfig(gamma=1.0, learning_rate=0.1, step_size=step_size)
    return MonteCarlo(config, gym.spaces.Discrete(3), gym.spaces.Discrete(2), seed=0)


def one_step_episode(mc: MonteCarlo, action: int, reward: float) -> None:
    """One step from state 0 into the terminal state 2, then the update."""
    mc.observe(0, action, reward, 2, True)
    mc.update()


def test_mc_forgetting_fades_an_estimate_by_the_episodes_since_its_last_update():
    """step_size=forgetting: alpha = 1 - (1 - learning_rate)^(episodes since the last update)."""
    mc = one_step_mc("forgetting")
    one_step_episode(mc, 0, -4.0)
    assert mc.q[0, 0] == -4.0  # the first return replaces the initial value
    one_step_episode(mc, 0, -2.0)
    assert mc.q[0, 0] == pytest.approx(-4.0 + 0.1 * 2.0)  # updated again in the next episode: alpha 0.1
    for _ in range(9):
        one_step_episode(mc, 1, -1.0)  # nine episodes that leave (0, 0) alone
    one_step_episode(mc, 0, -10.0)
    assert mc.q[0, 0] == pytest.approx(-3.8 + (1 - 0.9**10) * (-10.0 + 3.8))


def test_mc_constant_alpha_starts_from_the_initial_value():
    mc = one_step_mc("constant")
    one_step_episode(mc, 0, -4.0)
    assert mc.q[0, 0] == pytest.approx(-0.4)


def test_mc_refuses_a_checkpoint_from_before_its_step_sizes():
    mc = one_step_mc("forgetting")
    one_step_episode(mc, 0, -4.0)
    state = mc.state_dict()
    del state["last_update"]
    with pytest.raises(ConfigError, match="algo.step_size='forgetting' is not allowed; the checkpoint was written"):
        one_step_mc("forgetting").load_state_dict(state)
