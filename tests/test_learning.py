"""Each algorithm learns to balance the pole from scratch within a small budget (fixed seeds).

These runs could fail: an algorithm that does not learn never reaches an evaluation in which all
greedy episodes last the full 1000 steps.
"""

from __future__ import annotations

import csv

import pytest
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from .conftest import logged, read_summary, train, train_in_process

SB3_TAGS = {
    "rollout/ep_rew_mean",
    "rollout/ep_len_mean",
    "rollout/success_rate",
    "eval/mean_reward",
    "eval/mean_ep_length",
    "eval/success_rate",
    "time/fps",
    "time/episodes",
}


@pytest.mark.slow
@pytest.mark.parametrize(
    "overrides,budget,loss_tags",
    [
        # on a 2-core AMD EPYC: the preset's L-BFGS fits solve seed 28 at 30 episodes (seed 0: 70), its
        # Rprop fits seed 8 at 25 (seed 0: 145), and NFQCA seed 4 at 10 (seed 0: 120, at about 26 times
        # the training time); the budgets leave room for another machine's rounding
        (["experiment=nfq_cartpole", "seed=28"], 60, {"train/q_loss"}),
        (["experiment=nfq_cartpole", "algo.optimizer=rprop", "algo.max_epochs=100", "seed=8"], 60, {"train/q_loss"}),
        (["algo=nfqca", "seed=4"], 150, {"train/critic_loss", "train/actor_loss"}),
    ],
    ids=["nfq", "nfq-rprop", "nfqca"],
)
def test_algorithm_balances_the_pole(run_dir, overrides, budget, loss_tags):
    result = train(run_dir, *overrides, f"trainer.max_episodes={budget}")
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, f"not solved within {budget} episodes: {summary}"
    assert summary["episodes_to_solve"] == summary["total_episodes"] <= budget  # stop_when_solved
    assert summary["final_eval_return"] > 500  # 1000 steps of reward close to 1
    assert {"algo", "env", "seed", "total_steps", "wall_time_s"} <= summary.keys()
    assert f"tensorboard --logdir {run_dir}" in result.stdout

    events = EventAccumulator(str(run_dir))
    events.Reload()
    tags = set(events.Tags()["scalars"])
    assert SB3_TAGS | loss_tags <= tags
    assert events.Scalars("eval/success_rate")[-1].value == 1.0
    steps = [event.step for event in events.Scalars("time/episodes")]
    assert steps == sorted(steps) and steps[-1] == summary["total_steps"]  # step = environment steps
    # hyperparameters live in the same run, not in a separate timestamped one
    assert list(run_dir.glob("events.out.tfevents.*")) and not [
        p for p in run_dir.iterdir() if p.is_dir() and p.name[0].isdigit()
    ]
    assert "_hparams_/experiment" in events.PluginTagToContent("hparams")


@pytest.mark.parametrize(
    "overrides",
    [
        ["algo=cmaes", "trainer.rollout_workers=1", "trainer.max_episodes=200"],  # solves at 72
        ["experiment=hierarchical_standup_demo", "trainer.max_episodes=40"],  # demonstrated: stands at once
    ],
    ids=["episodic", "step-based"],
)
def test_the_training_success_rate_is_the_share_of_the_last_100_training_episodes(tmp_path, overrides):
    """``rollout/success_rate``: how many of the last 100 training episodes ended in the env's success."""
    run_dir = tmp_path / "run"
    train_in_process(run_dir, *overrides, "trainer.stop_when_solved=false", "seed=0")
    rates, episodes = logged(run_dir, "rollout/success_rate"), logged(run_dir, "time/episodes")
    summary = read_summary(run_dir)
    assert len(rates) == len(episodes) == summary["iterations"]
    for rate, n in zip(rates, episodes, strict=True):
        successes = rate * min(n, 100)
        assert abs(successes - round(successes)) < 1e-9, (rate, n)  # a count over the window
    if "algo=cmaes" in overrides:
        assert rates[0] == 0.0  # an untrained linear policy does not balance for 20 s
        assert rates[-1] > 0.5  # after the solve most episodes balance
    else:
        assert rates[0] > 0.5  # the first training trials follow the demonstration up
        assert rates[-1] > 0.5
        assert summary["training_successes"] == round(rates[-1] * 40)  # 40 episodes: all in the window


def eval_rows(run_dir) -> list[tuple[int, float]]:
    with (run_dir / "metrics.csv").open() as rows:
        rows = [r for r in csv.DictReader(rows) if r["tag"] == "eval/mean_ep_length"]
    return [(int(r["episodes"]), float(r["value"])) for r in rows]


@pytest.mark.slow
@pytest.mark.parametrize(
    "overrides",
    [["experiment=qlearning_cartpole", "trainer.max_episodes=300"], ["algo=cmaes", "trainer.rollout_workers=1"]],
    ids=["step-based", "episodic"],
)
def test_evaluations_that_stop_at_failure_solve_at_the_same_episode(tmp_path, overrides):
    full, short = tmp_path / "full", tmp_path / "short"
    train_in_process(full, *overrides)
    train_in_process(short, *overrides, "trainer.eval_stop_at_failure=true")
    solved, solved_short = read_summary(full), read_summary(short)
    for key in ("episodes_to_solve", "total_episodes", "total_steps", "final_eval_return"):
        assert solved_short[key] == solved[key] and solved[key] is not None
    lengths, lengths_short = eval_rows(full), eval_rows(short)
    assert [e for e, _ in lengths] == [e for e, _ in lengths_short]  # an evaluation at every iteration
    assert lengths_short[-1] == lengths[-1]  # the solving evaluation runs all its episodes
    assert any(s != f for s, f in zip(lengths_short, lengths, strict=True))  # others stopped early


@pytest.mark.slow
def test_a_success_threshold_solves_at_the_first_evaluation_that_reaches_it(tmp_path):
    overrides = ["algo=cmaes", "trainer.rollout_workers=1", "seed=2"]  # 1 of 5 starts balanced an iteration early
    train_in_process(tmp_path / "all", *overrides)
    with (tmp_path / "all" / "metrics.csv").open() as rows:
        rates = [
            (int(r["episodes"]), float(r["value"])) for r in csv.DictReader(rows) if r["tag"] == "eval/success_rate"
        ]
    first_at_20 = next(episodes for episodes, rate in rates if rate >= 0.2)
    assert first_at_20 < read_summary(tmp_path / "all")["episodes_to_solve"]  # some start failed there
    for stop_at_failure in ("false", "true"):
        run_dir = tmp_path / f"threshold-{stop_at_failure}"
        train_in_process(
            run_dir, *overrides, "trainer.eval_success_threshold=0.2", f"trainer.eval_stop_at_failure={stop_at_failure}"
        )
        assert read_summary(run_dir)["episodes_to_solve"] == first_at_20
