"""The hierarchical learner on the stand-up leg: its sub-goals, its rewards, and a small learning run."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from omegaconf import OmegaConf

import rlcore.envs  # noqa: F401
from rlcore.algos.hierarchical import Hierarchical, HierarchicalConfig
from rlcore.envs.standup_swing import SWING
from rlcore.episode import run_episode
from rlcore.provenance import ROOT

from .conftest import evaluate, logged, read_summary, train_in_process


def make_learner(**overrides) -> Hierarchical:
    env = gym.make("rlcore/StandUp-v0")
    return Hierarchical(HierarchicalConfig(**overrides), env.observation_space, env.action_space, seed=0)


def test_subgoals_are_the_grid_of_joint_postures():
    learner = make_learner(subgoal_grid=[[0.0, 3.0], [0.0, -1.0, -2.0]])
    assert learner.subgoals.shape == (6, 2)
    assert learner.q.shape == (learner.boxes.n_states, 6)
    assert tuple(learner.subgoals[learner.goal]) == (0.0, 0.0)


def test_upper_reward_goal_subgoal_and_elsewhere():
    learner = make_learner()
    learner.subgoal = learner.subgoal_index((1.6, -0.5))
    upright = np.zeros(7)
    assert learner.upper_reward(upright, height=0.95) == 1.0  # the final goal: upright, balanced
    crouch = np.zeros(7)
    crouch[1], crouch[2], crouch[6] = 1.7, -0.4, -0.3  # near (1.6, -0.5), the centre of mass over the foot
    assert learner.upper_reward(crouch, height=0.5) == 0.4 * 0.5
    crouch[6] = -1.0  # the same joints, the centre of mass far behind the foot (sitting): not reached
    assert learner.upper_reward(crouch, height=0.5) == 0.0
    far = np.zeros(7)
    far[1] = 2.6  # hip 1 rad away from the sub-goal
    assert learner.upper_reward(far, height=0.5) == 0.0


def test_at_the_goal_posture_the_upper_level_holds_it():
    learner = make_learner()
    learner.q[:, learner.goal] = -1.0  # however low Q rates it
    learner.choose_subgoal(np.zeros(7), explore=True)
    assert learner.subgoal == learner.goal
    sitting = np.zeros(7)
    sitting[1], sitting[2], sitting[6] = 2.9, -2.0, -1.2
    learner.choose_subgoal(sitting, explore=True)
    assert learner.subgoal != learner.goal


def test_the_hold_servo_drives_only_the_held_goal_posture():
    """hold_servo = [gain, damping] while the reached goal posture is held; the servo's own gains
    on the way there, and everywhere without hold_servo."""
    near_goal = np.zeros(7)
    near_goal[1], near_goal[2], near_goal[4], near_goal[5] = 0.1, -0.2, 1.0, -2.0  # within 0.3 rad, moving
    sitting = np.zeros(7)
    sitting[1], sitting[2], sitting[6] = 2.9, -2.0, -1.2
    reference = np.zeros(2)
    soft = make_learner(hold_servo=[2.0, 0.2])
    soft.choose_subgoal(near_goal, explore=False)
    assert soft.subgoal == soft.goal and soft.holding_goal
    np.testing.assert_allclose(soft.servo(near_goal, reference), [2.0 * -0.1 - 0.2, 2.0 * 0.2 + 0.4])
    stiff = make_learner()
    stiff.choose_subgoal(near_goal, explore=False)
    np.testing.assert_allclose(stiff.servo(near_goal, reference), [10.0 * -0.1 - 0.3, 10.0 * 0.2 + 0.6])
    soft.q[:, soft.goal] = 2.0  # the goal chosen from the sitting posture: reaching it, not holding
    soft.choose_subgoal(sitting, explore=False)
    assert soft.subgoal == soft.goal and not soft.holding_goal
    np.testing.assert_allclose(soft.servo(sitting, reference), [10.0 * -2.9, 10.0 * 2.0])


def test_the_servo_reference_ramps_to_the_subgoal():
    learner = make_learner(servo_ramp_steps=4)
    start = np.zeros(7)
    start[1], start[2] = 2.9, -2.0
    learner.choose_subgoal(start, explore=False)
    learner.subgoal = learner.subgoal_index((3.0, 0.0))
    learner.steps_in_subgoal = 1
    np.testing.assert_allclose(learner.servo_reference(), [2.925, -1.5])
    learner.steps_in_subgoal = 6
    np.testing.assert_allclose(learner.servo_reference(), [3.0, 0.0])


def test_backward_replay_carries_a_late_reward_to_the_first_subgoal():
    """Three sub-goals, a reward at the last: one backward replay updates the first with it."""
    for sweeps, carried in ((0, False), (1, True)):
        learner = make_learner(replay_sweeps=sweeps, initial_q=0.0, upper_learning_rate=1.0)
        learner.transitions = [(0, 1, 0.0, 5, False), (5, 2, 0.0, 9, False), (9, 3, 0.5, 12, False)]
        learner.start_episode(explore=True)
        assert (learner.q[0, 1] > 0) == carried
        assert learner.transitions == []


def test_a_fall_ends_the_subgoal_with_target_zero():
    learner = make_learner(upper_learning_rate=1.0)
    env = gym.make("rlcore/StandUp-v0")
    obs, _ = env.reset(seed=0)
    action = learner.act(obs, explore=False)
    box, subgoal = learner.subgoal_box, learner.subgoal
    learner.observe(obs, action, 0.1, obs, terminated=True)
    assert learner.q[box, subgoal] == 0.0


def test_greedy_servo_moves_the_joints_towards_the_subgoal():
    learner = make_learner()
    obs = np.zeros(7)
    obs[1], obs[2] = 1.0, -2.0  # hip below, knee below the sub-goal (3, 0): both torques positive
    learner.choose_subgoal(obs, explore=False)
    learner.subgoal, learner.steps_in_subgoal = learner.subgoal_index((3.0, 0.0)), 1
    assert (learner.mean_action(obs, learner.rbf(obs)) > 0).all()


def test_a_demonstration_leads_the_first_training_trials_only():
    """The first 2 training trials take the demonstrated sub-goals; greedy ones and later ones do not."""
    demonstration = [[3.0, 0.0], [3.0, -2.6]]
    learner = make_learner(demonstration=demonstration, demonstration_trials=2)
    demonstrated = [learner.subgoal_index(posture) for posture in demonstration]
    learner.q[:, demonstrated] = -1.0  # however low Q rates them
    env = gym.make("rlcore/StandUp-v0")

    def first_two_subgoals(explore: bool) -> list[int]:
        obs, _ = env.reset(seed=0)
        learner.start_episode(explore)
        chosen = []
        for _ in range(learner.config.subgoal_steps + 1):
            obs, *_ = env.step(learner.act(obs, explore))
            chosen.append(learner.subgoal)
        return [chosen[0], chosen[-1]]

    assert first_two_subgoals(explore=True) == demonstrated
    assert first_two_subgoals(explore=False)[0] not in demonstrated  # a greedy episode in between
    assert first_two_subgoals(explore=True) == demonstrated
    assert learner.state_dict()["demonstrated_trials"] == 2
    assert first_two_subgoals(explore=True)[0] not in demonstrated  # the third training trial


def test_a_return_takes_the_subgoals_that_reached_a_cell_first():
    """Go-Explore: every cell a training trial reaches at a sub-goal's start keeps the sub-goals
    that led there; a returning trial takes one cell's first. Greedy episodes add nothing."""
    learner = make_learner(return_probability=1.0)
    env = gym.make("rlcore/StandUp-v0")

    def episode(explore: bool, seed: int) -> list[int]:
        """The sub-goals the episode chose, in order (the trainer's episode loop)."""
        chosen = []

        def policy(obs: np.ndarray) -> np.ndarray:
            action = learner.act(obs, explore)
            if learner.steps_in_subgoal == 1:
                chosen.append(learner.subgoal)
            return action

        run_episode(env, policy, seed, learner.observe if explore else None)
        return chosen

    learner.start_episode(explore=True)
    assert learner.plan == []  # nothing to return to yet: the learner's own choices
    first = episode(True, seed=0)
    entries = list(learner.archive.values())
    assert entries and all(entry["subgoals"] == first[: len(entry["subgoals"])] for entry in entries)
    assert {len(entry["subgoals"]) for entry in entries} <= set(range(1, len(first) + 1))
    learner.start_episode(explore=False)
    episode(False, seed=1)
    assert list(learner.archive.values()) == entries  # the greedy episode neither added nor replaced

    learner.start_episode(explore=True)
    plan = learner.plan
    assert [entry["picked"] for entry in entries if entry["subgoals"] is plan] == [1]
    assert episode(True, seed=2)[: len(plan)] == plan


def test_returns_prefer_the_higher_cells_with_a_height_power():
    """Two cells of the archive, the head at 0.2-0.3 L and at 0.9-1.0 L: the count weight alone
    picks either about as often; with (1 + height bin)^6 the higher one (weights 3^6 against 10^6)."""

    def picks_of_the_higher_cell(power: float) -> int:
        learner = make_learner(return_probability=1.0, return_height_power=power)
        learner.archive = {(0, 2): {"subgoals": [1], "picked": 0}, (0, 9): {"subgoals": [2], "picked": 0}}
        picks = 0
        for _ in range(200):
            picks += learner.return_to_a_cell() == [2]
            for entry in learner.archive.values():
                entry["picked"] = 0
        return picks

    assert 70 <= picks_of_the_higher_cell(0.0) <= 130
    assert picks_of_the_higher_cell(6.0) >= 195


def test_the_goal_bias_draws_the_goal_posture_after_a_return_only():
    """After a return, goal_bias is the chance that a random sub-goal is the goal posture (1 of 12
    drawn uniformly, at 0); the learner's own choices and a return's planned sub-goals keep theirs."""
    env = gym.make("rlcore/StandUp-v0")
    obs, _ = env.reset(seed=0)

    def goal_choices(goal_bias: float, explore_at_random: bool, plan: list[int]) -> int:
        learner = make_learner(goal_bias=goal_bias)
        goals = 0
        for _ in range(300):
            learner.start_episode(explore=True)
            learner.plan, learner.explore_at_random = list(plan), explore_at_random
            for _ in range(len(plan) + 1):
                learner.choose_subgoal(obs, explore=True)
            goals += learner.subgoal == learner.goal
            assert learner.trial_subgoals[: len(plan)] == plan
        return goals

    assert goal_choices(0.0, True, [3]) <= 60  # uniform over the 12 sub-goals: about 25 of 300
    assert 110 <= goal_choices(0.5, True, [3]) <= 190  # 0.5 + 0.5 / 12: about 162
    assert goal_choices(1.0, True, [3, 4]) == 300
    own = goal_choices(0.0, False, [])  # the learner's own choices: greedy, ties among the untried broken at random
    assert own <= 60 and goal_choices(1.0, False, []) == own  # the same choices, the same draws


def test_without_returns_the_archive_stays_empty():
    learner = make_learner()
    learner.start_episode(explore=True)
    run_episode(gym.make("rlcore/StandUp-v0"), lambda obs: learner.act(obs, explore=True), 0, learner.observe)
    assert learner.archive == {} and learner.plan == []


def test_the_demonstration_is_the_swing_of_the_env_tests_then_upright():
    preset = OmegaConf.load(ROOT / "configs" / "experiment" / "hierarchical_standup_demo.yaml")
    demonstration = preset.algo.demonstration
    assert [tuple(posture) for posture in demonstration] == [*SWING, (0.0, 0.0)]
    grid = HierarchicalConfig(subgoal_grid=OmegaConf.to_object(preset.algo.subgoal_grid))
    assert all(grid.on_grid(list(posture)) for posture in SWING)  # every target one of the sub-goals


def test_a_demonstration_bootstraps_the_swing(tmp_path):
    """20 trials: from scratch the greedy policy stands up from none of the 5 evaluation starts;
    bootstrapped by 10 demonstrated trials, it stands up from all 5 at some evaluation (solved)."""
    best_success_rate = {}
    for experiment, overrides in (
        ("hierarchical_standup", []),
        ("hierarchical_standup_demo", ["algo.demonstration_trials=10"]),
    ):
        run_dir = tmp_path / experiment
        train_in_process(
            run_dir, f"experiment={experiment}", *overrides, "trainer.max_episodes=20", "seed=0",
            "trainer.eval_success_threshold=1.0",  # all 5 starts, not the preset's 4
        )  # fmt: skip
        best_success_rate[experiment] = max(logged(run_dir, "eval/success_rate"))
    assert best_success_rate["hierarchical_standup"] == 0.0
    assert best_success_rate["hierarchical_standup_demo"] == 1.0


def test_evaluate_replays_the_final_evaluation_of_the_demonstrated_learner(run_dir):
    """scripts/evaluate.py starts every greedy episode as the trainer does (a fresh first sub-goal):
    from the checkpoint of a solved run, the same 5 successes and returns."""
    train_in_process(
        run_dir, "experiment=hierarchical_standup_demo", "trainer.max_episodes=10", "seed=0",
        "trainer.eval_success_threshold=1.0",
    )  # fmt: skip
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] == 10, summary
    evaluation = evaluate(f"run_dir={run_dir}", "episodes=5", "video=false")
    assert evaluation["success_rate"] == 1.0
    assert evaluation["mean_return"] == pytest.approx(summary["final_eval_return"], rel=1e-6)


def test_from_scratch_stands_up_from_one_of_the_five_starts_within_100_trials(run_dir):
    """No demonstration: within 100 trials a greedy policy stands for 3 s from at least 1 of the 5
    noisy evaluation starts. From scratch this happens on 4 of seeds 0-9 within 300 trials (after
    45, 245, 260 and 300); seed 3 is the one that gets there within this budget. The benchmark
    measures the stand-up's target, 4 of the 5 starts."""
    train_in_process(
        run_dir, "experiment=hierarchical_standup", "trainer.max_episodes=100", "trainer.eval_success_threshold=0.2",
        "trainer.rollout_workers=1", "seed=3",
    )  # fmt: skip
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, f"no greedy stand-up within 100 trials: {summary}"


def test_returns_to_the_archive_stand_up_from_the_nominal_start_within_150_trials(run_dir):
    """Go-Explore's returns (algo.return_probability=0.5), the paper's count from the one nominal
    start: the greedy policy stands for 3 s within 150 trials. Seed 5 does after 145; without the
    returns it does not within 750 (the benchmark, docs/standup.md)."""
    train_in_process(
        run_dir, "experiment=hierarchical_standup", "algo.return_probability=0.5", "env.start_noise=0.0",
        "trainer.eval_episodes=1", "trainer.eval_success_threshold=1.0", "trainer.max_episodes=150",
        "trainer.rollout_workers=1", "seed=5",
    )  # fmt: skip
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, f"no greedy stand-up within 150 trials: {summary}"


def test_the_search_stands_up_from_four_of_the_five_starts_within_250_trials(run_dir):
    """From scratch on the regular grid, with the search around the swings found and the option
    (experiment=hierarchical_standup_search): seed 34 stands in its 116th training trial
    and solves the benchmark's test, 4 of the 5 noisy starts standing 3 s, after 130."""
    train_in_process(
        run_dir, "experiment=hierarchical_standup_search", "trainer.max_episodes=250", "trainer.rollout_workers=1",
        "seed=34",
    )  # fmt: skip
    summary = read_summary(run_dir)
    assert summary["episodes_to_solve"] is not None, f"no stand-up from 4 of 5 starts within 250 trials: {summary}"
    assert max(logged(run_dir, "train/candidates")) >= 1


def test_learns_to_rise_onto_its_foot_within_250_trials(run_dir):
    """The untrained learner falls within a second; within 250 trials its greedy policy gets up.

    Sitting still for the 5 s would return about 102 (Y / L = 0.41 at each of 250 steps); a mean
    greedy return above 120 needs the robot risen for much of the episode. It does not yet stand
    for the required 3 s on all 5 evaluation starts within this budget (see the benchmark)."""
    train_in_process(run_dir, "experiment=hierarchical_standup", "trainer.max_episodes=250", "seed=0")
    evals = logged(run_dir, "eval/mean_reward")
    assert evals[0] < 20  # falls within about 50 steps
    assert max(evals) > 120


DEMO_GRID = [[0.0, 1.6, 2.6, 3.0], [0.0, -0.5, -1.0, -1.6, -2.6]]  # the default grid and the swing's postures


def training_trial(learner: Hierarchical, env: gym.Env, seed: int) -> list[int]:
    """One training episode as the trainer runs it; the sub-goals chosen, in order."""
    learner.start_episode(explore=True)
    chosen = []

    def policy(obs: np.ndarray) -> np.ndarray:
        action = learner.act(obs, explore=True)
        if learner.subgoal is not None and learner.steps_in_subgoal == 1:
            chosen.append(learner.subgoal)
        return action

    run_episode(env, policy, seed, learner.observe)
    return chosen


def test_settling_holds_the_sitting_posture_and_learns_nothing():
    """For its first settle_steps steps the servo alone holds settle_posture: no sub-goal, no update,
    and the noisy starts end closer together than they began."""
    learner = make_learner(settle_steps=40, settle_posture=[2.944, -2.0])
    env = gym.make("rlcore/StandUp-v0")
    q, critic = learner.q.copy(), learner.critic_weights.copy()
    starts, settled = [], []
    for seed in range(5):
        obs, _ = env.reset(seed=seed)
        starts.append(obs[1:3])
        learner.start_episode(explore=True)
        for _ in range(40):
            action = learner.act(obs, explore=True)
            next_obs, reward, terminated, _, _ = env.step(action)
            learner.observe(obs, action, reward, next_obs, terminated)
            obs = next_obs
            assert learner.subgoal is None and not terminated
        settled.append(obs[1:3])
        learner.act(obs, explore=True)
        assert learner.subgoal is not None  # the first sub-goal comes after the settle
    np.testing.assert_array_equal(learner.q, q)
    np.testing.assert_array_equal(learner.critic_weights, critic)
    assert (np.std(settled, axis=0) < np.std(starts, axis=0) / 3).all()


def test_a_standing_trial_becomes_a_candidate_that_is_re_tested():
    """A trial that stands adds its sub-goals before the goal as a candidate with 1 try, 1 stand,
    score 1; with retest_probability 1 the next training trial plays it, then holds the goal posture."""
    demonstration = [list(target) for target in SWING] + [[0.0, 0.0]]
    learner = make_learner(
        subgoal_grid=DEMO_GRID, servo_damping=0.25, demonstration=demonstration, demonstration_trials=1,
        retest_probability=1.0, mutation_probability=0.0,
    )  # fmt: skip
    env = gym.make("rlcore/StandUp-v0")
    chosen = training_trial(learner, env, seed=0)
    demonstrated = [learner.subgoal_index(posture) for posture in demonstration]
    assert chosen[: len(demonstrated)] == demonstrated
    assert learner.standing_steps >= 150 and not learner.fell, "the demonstrated swing should stand up"
    prefix = tuple(chosen[: chosen.index(learner.goal)])
    retested = training_trial(learner, env, seed=1)
    assert learner.candidates == {prefix: [1, 1, 1.0]}
    assert learner.retest == prefix and retested[: len(prefix)] == list(prefix)
    assert set(retested[len(prefix) :]) == {learner.goal}
    learner.start_episode(explore=False)
    assert learner.candidates[prefix][0] == 2  # the re-test counted


def finish_trial(learner: Hierarchical, subgoals: list[int], longest_stand: int, stood: bool = False) -> None:
    """End a training trial that chose ``subgoals`` and stood ``longest_stand`` steps in a row, and
    start the next one (which counts the trial)."""
    learner.training_trial, learner.first_box = True, 0
    learner.trial_subgoals, learner.longest_stand = list(subgoals), longest_stand
    learner.standing_steps, learner.fell = (150, False) if stood else (0, True)
    learner.start_episode(explore=True)


def test_a_near_miss_becomes_a_parent_scored_by_its_longest_stand():
    """A trial that fell after standing 90 steps in a row (candidate_steps 60) adds its prefix with
    score 90 / 150 and is re-tested; one that stood 59 adds nothing; a re-test adds to the score."""
    learner = make_learner(retest_probability=1.0, mutation_probability=0.0, candidate_steps=60)
    goal = learner.goal
    finish_trial(learner, [8, 11, 5, goal], longest_stand=59)
    assert learner.candidates == {} and learner.retest is None
    finish_trial(learner, [8, 11, 5, goal, goal], longest_stand=90)
    assert learner.candidates == {(8, 11, 5): [1, 0, pytest.approx(0.6)]}
    assert learner.retest == (8, 11, 5) and learner.plan == [8, 11, 5]
    finish_trial(learner, [8, 11, 5, goal], longest_stand=150, stood=True)
    assert learner.candidates[(8, 11, 5)] == [2, 1, pytest.approx(1.6)]


def test_thompson_sampling_prefers_the_parent_with_the_higher_score():
    """Of two parents tried 20 times each, the one scoring 18 is drawn far more often than the one
    scoring 6; a candidate below candidate_steps / success_steps is never drawn."""
    learner = make_learner(retest_probability=1.0, mutation_probability=0.0, candidate_steps=60)
    strong, weak, below = (8, 11, 5), (8, 4), (3,)
    learner.candidates = {strong: [20, 15, 18.0], weak: [20, 2, 6.0], below: [1, 0, 0.3]}
    drawn = []
    for _ in range(200):
        learner.choose_retest()
        drawn.append(learner.retest)
    assert drawn.count(strong) > 190 and below not in drawn


def test_a_mutant_differs_by_one_mutation_of_each_kind():
    learner = make_learner(candidate_length=6)
    prefix = (8, 11, 11, 5)
    lengths, replaced = set(), 0
    for _ in range(400):
        child = learner.mutant(prefix)
        if child is None:
            continue
        assert child != prefix and 0 < len(child) <= 6
        lengths.add(len(child) - len(prefix))
        if len(child) == len(prefix):
            replaced += 1
            assert sum(a != b for a, b in zip(child, prefix, strict=True)) == 1
        elif len(child) < len(prefix):
            assert any(child == prefix[:i] + prefix[i + 1 :] for i in range(len(prefix)))
        else:
            assert any(prefix == child[:i] + child[i + len(child) - len(prefix) :] for i in range(len(child)))
    assert lengths == {-1, 0, 1, 2} and replaced > 0  # deleted, replaced, inserted or repeated (capped at 6)


def test_the_option_is_the_most_robust_candidate_and_learns_by_smdp_q_learning():
    """A candidate tried 10 times with 9 stands becomes the option of the box its trials began in;
    where its value is the highest there, the first decision plays its prefix; at its end
    Q(s, o) moves towards R + gamma^k max Q(s')."""
    learner = make_learner(retest_probability=0.5)
    env = gym.make("rlcore/StandUp-v0")
    obs, _ = env.reset(seed=0)
    box = learner.boxes(obs)
    robust, fragile = (8, 11, 11, 5), (8, 11, 4)
    learner.candidates = {fragile: [12, 5, 9.0], robust: [10, 9, 9.5]}
    learner.candidate_box = {fragile: box, robust: box}
    learner.count_trial()
    assert learner.option == robust and learner.option_box == box
    assert learner.option_q > learner.q[box].max()
    learner.start_episode(explore=True)
    learner.act(obs, explore=True)
    assert learner.option_trial and learner.subgoal == robust[0]
    q_before, option_before = learner.q.copy(), learner.option_q
    for _ in robust:
        learner.update_option(0.2, obs, terminated=False)
    gamma, alpha = learner.config.upper_gamma, learner.config.upper_learning_rate
    target = sum(0.2 * gamma**k for k in range(4)) + gamma**4 * learner.q[box].max()
    assert learner.option_q == pytest.approx(option_before + alpha * (target - option_before))
    np.testing.assert_array_equal(learner.q, q_before)  # the choices inside the option are not learned from
    assert not learner.option_running


def test_a_planned_trial_does_not_take_the_option_and_a_fallen_option_is_dropped():
    """A re-test plays its candidate even where the option is the best choice; once the option's
    rate of stands falls below option_rate (and no other candidate qualifies), there is no option."""
    learner = make_learner(retest_probability=1.0, mutation_probability=0.0)
    env = gym.make("rlcore/StandUp-v0")
    obs, _ = env.reset(seed=0)
    box = learner.boxes(obs)
    robust, other = (8, 11, 11, 5), (3, 4)
    learner.candidates = {robust: [10, 9, 9.5], other: [3, 1, 1.5]}
    learner.candidate_box = {robust: box, other: box}
    learner.count_trial()
    assert learner.option == robust and learner.option_q > learner.q[box].max()
    learner.start_episode(explore=True)
    assert learner.retest is not None
    learner.act(obs, explore=True)
    assert not learner.option_trial and learner.subgoal == learner.retest[0]
    learner.candidates[robust] = [14, 9, 10.0]  # four more tries, all fallen: 9 of 14 < 0.8
    learner.count_trial()
    assert learner.option is None


def test_settling_needs_a_posture_per_joint():
    from rlcore.errors import BadInput

    with pytest.raises(BadInput, match="settle_posture"):
        HierarchicalConfig(settle_steps=10)


def test_a_near_miss_must_be_shorter_than_a_stand():
    from rlcore.errors import BadInput

    with pytest.raises(BadInput, match="candidate_steps"):
        HierarchicalConfig(candidate_steps=200)
