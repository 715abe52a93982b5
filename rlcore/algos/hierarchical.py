"""Hierarchical RL for the stand-up task (Morimoto & Doya 2001): Q-learning over sub-goals on top
of continuous actor-critics that learn to reach them.

Seed 002 p.63-66. The task is split in two levels:

* **Upper level** -- Q-learning over a coarse box discretization of the posture (``bins``,
  ``low``, ``high`` over the observation; :mod:`rlcore.discretizer`). Its actions are sub-goals:
  postures (theta_m, q) as Morimoto & Doya's are: the centre of mass over the foot (theta_m = 0,
  the observation's ``balance_index``) with the joints q at a point of the grid ``subgoal_grid``
  (one list of angles per joint of ``joints``). Every ``subgoal_steps`` env steps (or at a fall)
  the sub-goal g taken in the box s ends in the box s' and earns the upper reward R, and::

      Q(s, g) <- Q(s, g) + alpha * [ R + gamma_upper * max_g' Q(s', g') - Q(s, g) ]   (R alone at a fall)

  where R = 1 if the robot is at the final goal, the upright posture (theta_m = 0, q =
  ``goal_posture``, within the same tolerances), R = ``subgoal_reward`` * Y / L (< 0.5; the env's
  reward is Y / L) if it reached the sub-goal (every joint within ``subgoal_tolerance`` and
  |theta_m| <= ``balance_tolerance``), and 0 otherwise: sitting, the centre of mass behind the
  foot, earns nothing, a crouch on the foot earns. Sub-goals are picked epsilon-greedily, except
  at the final goal: there the upper level picks the goal posture itself, and its servo holds the
  robot upright (whether it stays up is the env's to judge; Q learns it from the rewards that
  follow). At the start of the next episode (training or evaluation) the last training
  episode's sub-goal transitions are replayed ``replay_sweeps`` times, last to first (Lin's
  backward replay, 1992), so that a reward found deep in the sequence reaches the sitting start
  within one episode.

  Optionally the learner is bootstrapped by a demonstration (seed 002 p.6-7, learning from
  demonstration as a bootstrap): in its first ``demonstration_trials`` training trials the
  upper level follows ``demonstration``, a list of sub-goal postures taken one after the other
  (the goal posture is still held wherever it is reached; after the list, the upper level
  chooses as usual). Both levels learn from these trials as from any other: Q-learning is
  off-policy. Greedy (evaluation) episodes never follow it.

  Optionally it explores as Go-Explore does (Ecoffet et al. 2021, "first return, then explore"):
  an archive keeps, for every cell (the upper box and the head's height Y / L in bins of
  ``HEIGHT_BIN``) that a training trial has reached at a sub-goal's start, the sub-goals that
  took it there, from the trial with the highest return up to that point (then the shortest).
  With probability ``return_probability`` a training trial picks a cell, with weight
  (1 + height bin)^``return_height_power`` / sqrt(1 + times picked) (Go-Explore's count weight,
  and with a power above 0 a preference for the higher cells, as Go-Explore's domain-knowledge
  cells prefer the higher levels of a game), follows its sub-goals as it would a demonstration, and
  then chooses sub-goals at random (the goal posture still held where reached): the goal posture
  with probability ``goal_bias`` (the goal bias of rapidly-exploring random trees, LaValle &
  Kuffner 2001, which steers a random search towards its goal), otherwise one drawn uniformly.
  Q-learning learns from these trials as from any other.

  Optionally it searches around the swings it finds and keeps the most robust one as an option
  (``retest_probability`` > 0). A training trial *stands* when the env's reward Y / L is at least
  ``success_height`` for its last ``success_steps`` steps; its *score* is 1 if it stands and
  otherwise its longest run of steps at that height over ``success_steps`` (below 1). A trial
  that stands, or comes near it (a run of at least ``candidate_steps`` steps), makes its prefix,
  the sub-goals it chose before the first goal choice, a candidate with counts of tries, stands
  and its summed score. Once a candidate's summed score reaches candidate_steps / success_steps
  (it is a *parent*), a fraction ``retest_probability`` of the training trials re-test one: a
  parent is drawn by Thompson sampling over the scores (Beta(1 + score, 1 + tries - score), the
  fractional form of Agrawal & Goyal 2012's Bernoulli bandit), and with probability
  ``mutation_probability`` a mutant of it is played instead (one mutation, its kind drawn
  uniformly: a sub-goal repeated 1-4 more times, deleted, replaced, or one inserted), which becomes
  a candidate; the trial plays the prefix and then holds the goal posture. After every training
  trial the candidate with the highest posterior mean of its stands, Beta(1 + stands, 1 + tries -
  stands), among those tried at least ``option_tries`` times with a rate of stands of at least
  ``option_rate`` becomes the *option* (none while no candidate qualifies: an option whose rate
  falls below ``option_rate`` is dropped): one more choice at the first decision, in the box where
  its trials began, of an episode that follows no plan (not a re-test, a return or a
  demonstrated trial), its prefix played open loop, then the goal posture held. Its value is learned by
  SMDP Q-learning (Sutton, Precup & Singh 1999) over its k sub-goals,
  Q(s, o) <- Q(s, o) + alpha * [ R + gamma_upper^k * max_g Q(s', g) - Q(s, o) ], R the
  discounted upper rewards inside it, and the primitive choices do not learn from the sub-goals
  inside it. A new option starts just above the best primitive choice's value, so that it is
  tried at once; the trials that take it count as its tries.

  Optionally every episode starts by settling: for its first ``settle_steps`` steps the servo
  alone (no learned term, no noise) holds the joints at ``settle_posture``, which draws the noisy
  starts together; neither level learns from those steps.

* **Lower level** -- one continuous actor-critic per sub-goal g on Gaussian RBF features phi(s)
  of the full state (:mod:`rlcore.features`), rewarded at every step by how well the posture q
  achieves it, r_g = exp(-|q - g|^2 / (2 * subgoal_tolerance^2) - theta_m^2 / (2 * balance_tolerance^2))
  in (0, 1]::

      delta    = r_g + gamma * V_g(s') - V_g(s)          (V_g(s') = 0 at a fall)
      w_g     += alpha_critic * delta * phi(s)
      theta_g += alpha_actor * delta * (u - mu_g(s)) / sigma^2 * phi(s)

  The actor is u ~ N(mu_g(s), sigma^2) clipped to [-1, 1] with
  mu_g(s) = clip(servo_gain * (q_ref - q) - servo_damping * q_dot + theta_g^T phi(s), -1, 1): the
  learned term theta_g^T phi(s) shapes a saturating servo towards the sub-goal (Morimoto & Doya's
  actor is a truncated sigmoid of theta^T phi; the servo here is its starting point). The servo's
  reference q_ref moves in a straight line from the posture q_0 at the sub-goal's start to g in
  ``servo_ramp_steps`` steps, q_ref = q_0 + min(1, k / servo_ramp_steps) (g - q_0) at its k-th
  step (1 step: g at once). Optionally, while the upper level holds the goal posture it has
  reached, the servo has its own gain and damping, ``hold_servo`` = [gain, damping] (a softer
  hold, so that the stiff servo's chatter at 50 Hz does not rock the foot;
  docs/standup_experiments.md). Greedy actions are mu_g(s).

The trainer announces every episode (``start_episode``), so that the first sub-goal is chosen at
the first step. ``update()`` reports ``q_loss`` (upper) and ``td_error`` (lower), mean squared
errors since the previous update, ``subgoals_reached`` (fraction of sub-goals reached) and,
with returns, ``archive_cells``; with the search, ``candidates`` and ``option_stand_rate`` (the
option's stands over its tries; 0 before there is one).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np

from rlcore import sizes
from rlcore.algos.base import StepLearner
from rlcore.discretizer import StateDiscretizer, check_boxes
from rlcore.errors import check_discount, require
from rlcore.features import RBFFeatures, check_grid

HEIGHT_BIN = 0.1  # the archive's cells part the head's height Y / L in bins this wide


@dataclass
class HierarchicalConfig:
    name: str = "hierarchical"
    # upper level: Q-learning over boxes of the observation; its actions are sub-goal postures
    bins: list[int] = field(default_factory=lambda: [1, 4, 4, 2, 1, 1, 4])
    low: list[float] = field(default_factory=lambda: [-1.0, 0.0, -2.6, -1.0, -10.0, -10.0, -1.2])
    high: list[float] = field(default_factory=lambda: [1.0, 3.0, 0.0, 3.0, 10.0, 10.0, 1.2])
    joints: list[int] = field(default_factory=lambda: [1, 2])
    joint_velocities: list[int] = field(default_factory=lambda: [4, 5])
    subgoal_grid: list[list[float]] = field(default_factory=lambda: [[0.0, 1.6, 3.0], [0.0, -0.5, -1.6, -2.6]])
    subgoal_steps: int = 8
    subgoal_tolerance: float = 0.3
    balance_index: int = 6
    balance_tolerance: float = 0.5
    subgoal_reward: float = 0.4
    goal_posture: list[float] = field(default_factory=lambda: [0.0, 0.0])
    upper_gamma: float = 0.98
    upper_learning_rate: float = 0.3
    replay_sweeps: int = 1
    epsilon: float = 0.0
    initial_q: float = 1.0
    demonstration: list[list[float]] = field(default_factory=list)
    demonstration_trials: int = 0
    return_probability: float = 0.0
    return_height_power: float = 0.0
    goal_bias: float = 0.0
    retest_probability: float = 0.0
    mutation_probability: float = 0.5
    candidate_length: int = 11
    option_tries: int = 10
    option_rate: float = 0.8
    success_height: float = 0.9
    success_steps: int = 150
    candidate_steps: int = 60
    settle_steps: int = 0
    settle_posture: list[float] = field(default_factory=list)
    # lower level: one actor-critic per sub-goal on a Gaussian RBF grid (rlcore/features.py)
    centres: list[int] = field(default_factory=lambda: [3, 3, 3, 1, 1, 1, 3])
    rbf_low: list[float] = field(default_factory=lambda: [-1.0, 0.0, -2.6, -5.0, -10.0, -10.0, -1.2])
    rbf_high: list[float] = field(default_factory=lambda: [1.0, 3.0, 0.0, 5.0, 10.0, 10.0, 1.2])
    widths: list[float] = field(default_factory=list)
    normalised: bool = True
    gamma: float = 0.95
    critic_learning_rate: float = 0.1
    actor_learning_rate: float = 0.001
    sigma: float = 0.02
    servo_gain: float = 10.0
    servo_damping: float = 0.3
    servo_ramp_steps: int = 4
    hold_servo: list[float] = field(default_factory=list)

    def __post_init__(self):
        check_grid(self.centres, self.rbf_low, self.rbf_high, self.widths)
        check_discount(self.gamma)
        require(0 < self.upper_gamma < 1, "upper_gamma", self.upper_gamma, "0 < upper_gamma < 1")
        check_boxes(self.bins, self.low, self.high)
        require(bool(self.joints), "joints", list(self.joints), "at least one joint for the sub-goals")
        require(
            len(self.joint_velocities) == len(self.joints),
            "joint_velocities",
            list(self.joint_velocities),
            f"one observation index per joint ({len(self.joints)})",
        )
        require(
            len(self.subgoal_grid) == len(self.joints) and all(len(angles) >= 1 for angles in self.subgoal_grid),
            "subgoal_grid",
            [list(angles) for angles in self.subgoal_grid],
            f"one non-empty list of angles per joint ({len(self.joints)})",
        )
        require(self.subgoal_steps >= 1, "subgoal_steps", self.subgoal_steps, "subgoal_steps >= 1")
        require(self.servo_ramp_steps >= 1, "servo_ramp_steps", self.servo_ramp_steps, "servo_ramp_steps >= 1")
        for key in ("subgoal_tolerance", "balance_tolerance", "critic_learning_rate", "actor_learning_rate", "sigma"):
            require(getattr(self, key) > 0, key, getattr(self, key), f"{key} > 0")
        require(0 <= self.subgoal_reward < 0.5, "subgoal_reward", self.subgoal_reward, "0 <= subgoal_reward < 0.5")
        require(
            self.on_grid(self.goal_posture),
            "goal_posture",
            list(self.goal_posture),
            "one angle per joint, each in its list of subgoal_grid (the goal is a sub-goal)",
        )
        require(
            0 < self.upper_learning_rate <= 1,
            "upper_learning_rate",
            self.upper_learning_rate,
            "0 < upper_learning_rate <= 1",
        )
        require(0 <= self.epsilon <= 1, "epsilon", self.epsilon, "0 <= epsilon <= 1")
        require(
            0 <= self.return_probability <= 1,
            "return_probability",
            self.return_probability,
            "0 <= return_probability <= 1 (0: no returns to the archive)",
        )
        require(
            self.return_height_power >= 0,
            "return_height_power",
            self.return_height_power,
            "return_height_power >= 0 (0: the count weight alone)",
        )
        require(
            0 <= self.goal_bias <= 1,
            "goal_bias",
            self.goal_bias,
            "0 <= goal_bias <= 1 (0: the random sub-goals after a return drawn uniformly)",
        )
        require(self.replay_sweeps >= 0, "replay_sweeps", self.replay_sweeps, "replay_sweeps >= 0")
        for key in ("retest_probability", "mutation_probability"):
            require(0 <= getattr(self, key) <= 1, key, getattr(self, key), f"0 <= {key} <= 1")
        for key in ("candidate_length", "option_tries", "success_steps"):
            require(getattr(self, key) >= 1, key, getattr(self, key), f"{key} >= 1")
        require(
            1 <= self.candidate_steps <= self.success_steps,
            "candidate_steps",
            self.candidate_steps,
            f"1 <= candidate_steps <= success_steps ({self.success_steps})",
        )
        require(0 < self.option_rate <= 1, "option_rate", self.option_rate, "0 < option_rate <= 1")
        require(self.settle_steps >= 0, "settle_steps", self.settle_steps, "settle_steps >= 0 (0: no settling)")
        require(
            self.settle_steps == 0 or len(self.settle_posture) == len(self.joints),
            "settle_posture",
            list(self.settle_posture),
            f"one angle per joint ({len(self.joints)}), held while settling",
        )
        require(
            all(self.on_grid(posture) for posture in self.demonstration),
            "demonstration",
            [list(posture) for posture in self.demonstration],
            "sub-goal postures: one angle per joint, each in its list of subgoal_grid",
        )
        require(
            self.demonstration_trials >= 0,
            "demonstration_trials",
            self.demonstration_trials,
            "demonstration_trials >= 0",
        )
        require(
            self.demonstration_trials == 0 or bool(self.demonstration),
            "demonstration_trials",
            self.demonstration_trials,
            "0 without a demonstration (set algo.demonstration to the sub-goal postures to follow)",
        )
        require(
            not self.hold_servo or (len(self.hold_servo) == 2 and min(self.hold_servo) >= 0),
            "hold_servo",
            list(self.hold_servo),
            "[gain, damping], both >= 0, of the servo holding the reached goal posture ([]: the servo's own)",
        )
        for key in ("servo_gain", "servo_damping"):
            require(getattr(self, key) >= 0, key, getattr(self, key), f"{key} >= 0")

    def on_grid(self, posture: list[float]) -> bool:
        """One angle per joint, each in that joint's list of ``subgoal_grid``."""
        return len(posture) == len(self.joints) and all(
            angle in angles for angle, angles in zip(posture, self.subgoal_grid, strict=False)
        )


class Hierarchical(StepLearner):
    """Upper-level Q-learning over sub-goals, lower-level RBF actor-critics reaching them."""

    actions = "continuous"

    @classmethod
    def memory_use(cls, config, observation_space, action_space) -> dict[str, int]:
        """The upper Q table over boxes x sub-goals, one RBF critic and actor per sub-goal."""
        subgoals = sizes.grid_points(len(angles) for angles in config.subgoal_grid)
        return {
            "bins": sizes.grid_points(config.bins) * subgoals * sizes.FLOAT64,
            "centres": sizes.grid_points(config.centres) * subgoals * (1 + action_space.shape[0]) * sizes.FLOAT64,
        }

    def __init__(self, config: HierarchicalConfig, observation_space: gym.Space, action_space: gym.Space, seed: int):
        obs_dim = observation_space.shape[0]
        require(
            len(config.bins) == obs_dim,
            "algo.bins",
            list(config.bins),
            f"one bin count per observation dimension ({obs_dim})",
        )
        require(
            len(config.centres) == obs_dim,
            "algo.centres",
            list(config.centres),
            f"one centre count per observation dimension ({obs_dim})",
        )
        for key in ("joints", "joint_velocities"):
            indices = list(getattr(config, key))
            require(
                all(0 <= i < obs_dim for i in indices), f"algo.{key}", indices, f"observation indices in [0, {obs_dim})"
            )
        require(
            0 <= config.balance_index < obs_dim,
            "algo.balance_index",
            config.balance_index,
            f"the observation index of theta_m, in [0, {obs_dim})",
        )
        require(
            len(config.joints) == action_space.shape[0],
            "algo.joints",
            list(config.joints),
            f"one joint per action dimension ({action_space.shape[0]})",
        )
        self.config = config
        self.boxes = StateDiscretizer(config.bins, config.low, config.high)
        self.subgoals = np.array(list(itertools.product(*config.subgoal_grid)), dtype=np.float64)
        self.goal = self.subgoal_index(config.goal_posture)
        self.demonstration = [self.subgoal_index(posture) for posture in config.demonstration]
        self.demonstrated_trials = 0
        self.rbf = RBFFeatures(config.centres, config.rbf_low, config.rbf_high, config.widths, config.normalised)
        n_subgoals, n_features, action_dim = len(self.subgoals), self.rbf.size, action_space.shape[0]
        self.q = np.full((self.boxes.n_states, n_subgoals), config.initial_q)
        self.critic_weights = np.zeros((n_subgoals, n_features))
        self.actor_weights = np.zeros((n_subgoals, n_features, action_dim))
        self.rng = np.random.default_rng(seed)
        self.joints, self.joint_velocities = list(config.joints), list(config.joint_velocities)
        self._statistics = {"q_error": 0.0, "q_updates": 0, "td_error": 0.0, "steps": 0, "reached": 0}
        self.transitions: list[tuple[int, int, float, int, bool]] = []  # this episode's (s, g, R, s', fall)
        # Go-Explore's archive: (box, height bin) -> the sub-goals that reached it, their return, times picked
        self.archive: dict[tuple[int, int], dict] = {}
        # the search around the swings found: prefix -> [tries, stands, score], the box its trials began in
        self.candidates: dict[tuple[int, ...], list[float]] = {}
        self.candidate_box: dict[tuple[int, ...], int] = {}
        self.option: tuple[int, ...] | None = None  # the candidate kept as one more choice of option_box
        self.option_box, self.option_q = 0, 0.0
        self.training_trial = False
        self.start_episode(explore=False)

    def subgoal_index(self, posture: list[float]) -> int:
        """The index of a posture of the grid in ``subgoals``."""
        return int(np.flatnonzero((self.subgoals == np.asarray(posture)).all(axis=1))[0])

    # -- the upper level: which sub-goal ----------------------------------------------------------
    def start_episode(self, explore: bool) -> None:
        """A new episode: replay the last one's sub-goals backwards; the first ``act`` chooses a sub-goal.

        A training episode among the first ``demonstration_trials`` follows the demonstration."""
        if self.training_trial and self.config.retest_probability > 0:
            self.count_trial()
        for _ in range(self.config.replay_sweeps if self.transitions else 0):
            for transition in reversed(self.transitions):
                self.q_update(*transition)
        self.transitions = []
        self.subgoal: int | None = None
        self.holding_goal = False  # the upper level holds the goal posture it has reached
        self.subgoal_box, self.steps_in_subgoal = 0, 0
        self.trial_subgoals, self.trial_return, self.height = [], 0.0, None  # Go-Explore's record of this trial
        self.plan: list[int] = []  # sub-goals this trial takes first: the demonstration's or a return's
        self.explore_at_random = False
        if explore and self.demonstrated_trials < self.config.demonstration_trials:
            self.plan = self.demonstration
            self.demonstrated_trials += 1
        elif explore and self.archive and self.rng.random() < self.config.return_probability:
            self.plan, self.explore_at_random = self.return_to_a_cell(), True
        self.plan_step = 0
        self.training_trial, self.settle_left, self.first_box = explore, self.config.settle_steps, None
        self.standing_steps, self.longest_stand, self.fell, self.hold_goal = 0, 0, False, False
        self.retest, self.option_trial, self.option_running = None, False, False
        if explore and self.config.retest_probability > 0:
            self.choose_retest()

    # -- the search around the swings found, and the option ----------------------------------------
    def choose_retest(self) -> None:
        """With retest_probability, play a parent drawn by Thompson sampling, or a mutant of it."""
        config = self.config
        parents = [
            prefix
            for prefix, (_, _, score) in self.candidates.items()
            if score * config.success_steps >= config.candidate_steps
        ]
        if not parents or self.rng.random() >= config.retest_probability:
            return
        tries, _, scores = np.array([self.candidates[prefix] for prefix in parents], dtype=np.float64).T
        draws = self.rng.beta(1 + scores, 1 + tries - scores)
        prefix = parents[int(draws.argmax())]
        if self.rng.random() < config.mutation_probability:
            child = self.mutant(prefix)
            if child is not None:
                prefix = child
                self.candidates.setdefault(prefix, [0, 0, 0.0])
        self.retest = prefix
        self.plan, self.plan_step, self.explore_at_random, self.hold_goal = list(prefix), 0, False, True

    def mutant(self, prefix: tuple[int, ...]) -> tuple[int, ...] | None:
        """One mutation of the kind drawn uniformly; None if it gives nothing new of a valid length."""
        kind, n = int(self.rng.integers(4)), len(self.subgoals)
        if kind == 0:  # a sub-goal repeated 1-4 more times: held longer
            i = int(self.rng.integers(len(prefix)))
            child = prefix[:i] + (prefix[i],) * int(self.rng.integers(1, 5)) + prefix[i:]
        elif kind == 1:  # deleted
            i = int(self.rng.integers(len(prefix)))
            child = prefix[:i] + prefix[i + 1 :]
        elif kind == 2:  # replaced
            i = int(self.rng.integers(len(prefix)))
            child = prefix[:i] + (int(self.rng.integers(n)),) + prefix[i + 1 :]
        else:  # one inserted
            i = int(self.rng.integers(len(prefix) + 1))
            child = prefix[:i] + (int(self.rng.integers(n)),) + prefix[i:]
        return child if 0 < len(child) <= self.config.candidate_length and child != prefix else None

    def count_trial(self) -> None:
        """Count the last training trial for its candidate, then choose the option."""
        config = self.config
        stood = not self.fell and self.standing_steps >= config.success_steps
        score = 1.0 if stood else min(self.longest_stand / config.success_steps, 0.99)
        if self.retest is not None:
            self.candidate_box[self.retest] = self.first_box
            tried = self.retest
        elif self.option_trial:
            tried = self.option
        elif stood or self.longest_stand >= config.candidate_steps:
            goal_at = self.trial_subgoals.index(self.goal) if self.goal in self.trial_subgoals else None
            tried = tuple(int(g) for g in self.trial_subgoals[:goal_at])
            if not 0 < len(tried) <= config.candidate_length:
                tried = None
            else:
                self.candidate_box.setdefault(tried, self.first_box)
        else:
            tried = None
        if tried is not None:
            entry = self.candidates.setdefault(tried, [0, 0, 0.0])
            entry[0] += 1
            entry[1] += stood
            entry[2] += score
        eligible = [
            (prefix, tries, stands)
            for prefix, (tries, stands, _) in self.candidates.items()
            if tries >= config.option_tries and stands >= config.option_rate * tries
        ]
        if not eligible:
            self.option = None  # none qualifies, the option included: dropped until one does
            return
        best = max(eligible, key=lambda entry: (1 + entry[2]) / (2 + entry[1]))[0]
        if best != self.option:
            self.option, self.option_box = best, self.candidate_box[best]
            self.option_q = float(self.q[self.option_box].max()) + 1e-6

    def return_to_a_cell(self) -> list[int]:
        """The sub-goals to a cell of the archive, picked with weight
        (1 + height bin)^return_height_power / sqrt(1 + times picked)."""
        height_bins = np.array([height_bin for _, height_bin in self.archive], dtype=np.float64)
        entries = list(self.archive.values())
        picked = np.array([entry["picked"] for entry in entries])
        weights = (1 + height_bins) ** self.config.return_height_power / np.sqrt(1 + picked)
        entry = entries[self.rng.choice(len(entries), p=weights / weights.sum())]
        entry["picked"] += 1
        return entry["subgoals"]

    def archive_cell(self, box: int) -> None:
        """Keep the sub-goals that reached this cell, if no trial reached it with a higher return."""
        cell = (box, int(self.height / HEIGHT_BIN))
        entry = self.archive.get(cell)
        if entry is None or (self.trial_return, -len(self.trial_subgoals)) > (entry["score"], -len(entry["subgoals"])):
            picked = entry["picked"] if entry else 0
            self.archive[cell] = {"subgoals": list(self.trial_subgoals), "score": self.trial_return, "picked": picked}

    def reached(self, obs: np.ndarray, subgoal: int) -> bool:
        """The posture (theta_m, q) is within the tolerances of the sub-goal's (0, g)."""
        config = self.config
        joints_reached = np.all(np.abs(obs[self.joints] - self.subgoals[subgoal]) <= config.subgoal_tolerance)
        return bool(joints_reached and abs(obs[config.balance_index]) <= config.balance_tolerance)

    def choose_subgoal(self, obs: np.ndarray, explore: bool) -> None:
        box = self.boxes(obs)
        q = self.q[box]
        if self.first_box is None:  # the episode's first decision: the option, if best and no plan is followed
            self.first_box = box
            if self.option is not None and not self.plan and box == self.option_box and self.option_q >= q.max():
                self.plan, self.plan_step, self.explore_at_random, self.hold_goal = list(self.option), 0, False, True
                self.option_running, self.option_trial = True, explore
                self.option_return, self.option_subgoals = 0.0, 0
        if explore and self.config.return_probability > 0 and self.height is not None:
            self.archive_cell(box)
        self.holding_goal = self.reached(obs, self.goal)
        if self.holding_goal:
            self.subgoal = self.goal
        elif self.plan_step < len(self.plan):
            self.subgoal = self.plan[self.plan_step]
            self.plan_step += 1
        elif self.hold_goal or (self.explore_at_random and self.goal_drawn()):
            self.subgoal = self.goal
        elif self.explore_at_random or (explore and self.rng.random() < self.config.epsilon):
            self.subgoal = int(self.rng.integers(len(q)))
        elif explore:
            self.subgoal = int(self.rng.choice(np.flatnonzero(q == q.max())))
        else:
            self.subgoal = int(q.argmax())
        if explore:
            self.trial_subgoals.append(self.subgoal)
        self.subgoal_box, self.steps_in_subgoal = box, 0
        self.subgoal_start = obs[self.joints].copy()

    def goal_drawn(self) -> bool:
        """A random sub-goal after a return is the goal posture with probability goal_bias (no draw at 0)."""
        return self.config.goal_bias > 0 and self.rng.random() < self.config.goal_bias

    def upper_reward(self, next_obs: np.ndarray, height: float) -> float:
        """1 at the final goal, subgoal_reward * Y / L at the sub-goal, 0 elsewhere."""
        if self.reached(next_obs, self.goal):
            return 1.0
        if self.reached(next_obs, self.subgoal):
            self._statistics["reached"] += 1
            return self.config.subgoal_reward * height
        return 0.0

    def q_update(self, box: int, subgoal: int, reward: float, next_box: int, terminated: bool) -> None:
        config = self.config
        next_value = 0.0 if terminated else self.q[next_box].max()
        error = reward + config.upper_gamma * next_value - self.q[box, subgoal]
        self.q[box, subgoal] += config.upper_learning_rate * error
        self._statistics["q_error"] += error * error
        self._statistics["q_updates"] += 1

    def update_upper(self, next_obs: np.ndarray, height: float, terminated: bool) -> None:
        reward = 0.0 if terminated else self.upper_reward(next_obs, height)
        if self.option_running:
            self.update_option(reward, next_obs, terminated)
            return
        transition = (self.subgoal_box, self.subgoal, reward, self.boxes(next_obs), terminated)
        self.q_update(*transition)
        self.transitions.append(transition)

    def update_option(self, reward: float, next_obs: np.ndarray, terminated: bool) -> None:
        """Accumulate the option's discounted reward; at its end, its SMDP Q-learning update."""
        config = self.config
        self.option_return += config.upper_gamma**self.option_subgoals * reward
        self.option_subgoals += 1
        if terminated or self.option_subgoals == len(self.option):
            next_value = 0.0 if terminated else self.q[self.boxes(next_obs)].max()
            target = self.option_return + config.upper_gamma**self.option_subgoals * next_value
            self.option_q += config.upper_learning_rate * (target - self.option_q)
            self.option_running = False

    # -- the lower level: how to reach it ---------------------------------------------------------
    def servo_reference(self) -> np.ndarray:
        """q_ref: from the posture at the sub-goal's start to the sub-goal in servo_ramp_steps steps."""
        progress = min(1.0, self.steps_in_subgoal / self.config.servo_ramp_steps)
        return self.subgoal_start + progress * (self.subgoals[self.subgoal] - self.subgoal_start)

    def servo(self, obs: np.ndarray, reference: np.ndarray) -> np.ndarray:
        """The servo's torques towards the joint reference, before the clip to the limits."""
        config = self.config
        gain, damping = config.servo_gain, config.servo_damping
        if self.holding_goal and config.hold_servo:
            gain, damping = config.hold_servo
        return gain * (reference - obs[self.joints]) - damping * obs[self.joint_velocities]

    def mean_action(self, obs: np.ndarray, features: np.ndarray) -> np.ndarray:
        servo = self.servo(obs, self.servo_reference())
        return np.clip(servo + features @ self.actor_weights[self.subgoal], -1.0, 1.0)

    def achievement(self, obs: np.ndarray) -> float:
        config, error = self.config, obs[self.joints] - self.subgoals[self.subgoal]
        balance_error = obs[config.balance_index] / config.balance_tolerance
        return float(np.exp(-(error @ error) / (2 * config.subgoal_tolerance**2) - balance_error**2 / 2))

    # -- the protocol ------------------------------------------------------------------------------
    def act(self, obs: np.ndarray, explore: bool) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float64)
        if self.settle_left > 0:  # settling: the servo alone holds settle_posture
            self.settle_left -= 1
            servo = self.servo(obs, np.asarray(self.config.settle_posture))
            return np.clip(servo, -1.0, 1.0).astype(np.float32)
        if self.subgoal is None or self.steps_in_subgoal >= self.config.subgoal_steps:
            self.choose_subgoal(obs, explore)
        self.steps_in_subgoal += 1
        action = self.mean_action(obs, self.rbf(obs))
        if explore:
            action = np.clip(action + self.config.sigma * self.rng.standard_normal(action.shape), -1.0, 1.0)
        return action.astype(np.float32)

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        self.fell = self.fell or bool(terminated)
        if self.subgoal is None:  # settling: nothing to learn
            return
        self.standing_steps = self.standing_steps + 1 if reward >= self.config.success_height else 0
        self.longest_stand = max(self.longest_stand, self.standing_steps)
        config, g = self.config, self.subgoal
        obs, next_obs = np.asarray(obs, dtype=np.float64), np.asarray(next_obs, dtype=np.float64)
        features = self.rbf(obs)
        next_value = 0.0 if terminated else float(self.rbf(next_obs) @ self.critic_weights[g])
        td_error = self.achievement(next_obs) + config.gamma * next_value - float(features @ self.critic_weights[g])
        exploration = (np.asarray(action, dtype=np.float64) - self.mean_action(obs, features)) / config.sigma**2
        self.critic_weights[g] += config.critic_learning_rate * td_error * features
        self.actor_weights[g] += config.actor_learning_rate * td_error * np.outer(features, exploration)
        self._statistics["td_error"] += td_error * td_error
        self._statistics["steps"] += 1
        self.trial_return, self.height = self.trial_return + float(reward), float(reward)  # the env's reward is Y / L
        if terminated or self.steps_in_subgoal >= config.subgoal_steps:
            self.update_upper(next_obs, float(reward), terminated)

    def update(self) -> dict[str, float]:
        """Learning happens step by step in ``observe``; this reports the errors since the last call."""
        stats = self._statistics
        losses = {
            "q_loss": stats["q_error"] / max(stats["q_updates"], 1),
            "td_error": stats["td_error"] / max(stats["steps"], 1),
            "subgoals_reached": stats["reached"] / max(stats["q_updates"], 1),
        }
        if self.config.return_probability > 0:
            losses["archive_cells"] = float(len(self.archive))
        if self.config.retest_probability > 0:
            losses["candidates"] = float(len(self.candidates))
            tries, stands, _ = self.candidates[self.option] if self.option else (0, 0, 0.0)
            losses["option_stand_rate"] = stands / tries if tries else 0.0
        self._statistics = {key: 0 for key in stats}
        return losses

    def state_dict(self) -> dict:
        return {
            "q": self.q.copy(),
            "critic_weights": self.critic_weights.copy(),
            "actor_weights": self.actor_weights.copy(),
            "rng": self.rng.bit_generator.state,
            "transitions": list(self.transitions),
            "demonstrated_trials": self.demonstrated_trials,
            "archive": {cell: dict(entry) for cell, entry in self.archive.items()},
            "statistics": dict(self._statistics),  # the replays at evaluation episodes add to them
            "search": {
                "candidates": {prefix: list(entry) for prefix, entry in self.candidates.items()},
                "candidate_box": dict(self.candidate_box),
                "option": (self.option, self.option_box, self.option_q),
                "trial": (self.training_trial, self.first_box, self.standing_steps, self.fell, self.retest),
                "longest_stand": self.longest_stand,
                "option_trial": self.option_trial,
                "trial_subgoals": list(self.trial_subgoals),
            },
        }

    def load_state_dict(self, state: dict) -> None:
        self.q = state["q"].copy()
        self.critic_weights = state["critic_weights"].copy()
        self.actor_weights = state["actor_weights"].copy()
        self.rng.bit_generator.state = state["rng"]
        self.transitions = list(state["transitions"])
        self.demonstrated_trials = state.get("demonstrated_trials", 0)  # absent: written before demonstrations
        self.archive = {cell: dict(entry) for cell, entry in state.get("archive", {}).items()}
        self._statistics = dict(state.get("statistics", self._statistics))
        search = state.get("search")  # absent: written before the search
        if search:
            self.candidates = {  # [tries, stands] without a score: written before scores, the stands as score
                prefix: [*entry, float(entry[1])][:3] for prefix, entry in search["candidates"].items()
            }
            self.candidate_box = dict(search["candidate_box"])
            self.option, self.option_box, self.option_q = search["option"]
            self.training_trial, self.first_box, self.standing_steps, self.fell, self.retest = search["trial"]
            self.longest_stand = search.get("longest_stand", self.standing_steps)  # absent: written before scores
            self.option_trial, self.trial_subgoals = search["option_trial"], list(search["trial_subgoals"])
