"""What the tabular learners (MC, SARSA, Q-learning) share: the Q table, epsilon-greedy, states.

Seed 002, "RL: the policy" (p.16) and "Exploration versus exploitation" (p.50): with probability
epsilon pick an action at random, otherwise the greedy one, argmax_a Q(s, a) (ties broken at
random while exploring, by the lowest index when evaluating).

A state is a table row: the observation itself for a ``Discrete`` observation space (the
gridworld), or its box of a :class:`~rlcore.discretizer.StateDiscretizer` configured with
``bins``, ``low`` and ``high`` (the cart-pole). When the env exposes its model, ``update()`` also
reports the value error against V* of the same discount: ``value_error_mean`` and
``value_error_max`` of |max_a Q(s, a) - V*(s)| over the non-terminal states.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np

from rlcore import sizes
from rlcore.algos.base import StepLearner
from rlcore.discretizer import StateDiscretizer, check_boxes
from rlcore.errors import check_discount, require
from rlcore.mdp import model_of, solve_values

OPTIMAL_VALUES_TOLERANCE = 1e-10
OPTIMAL_VALUES_MAX_SWEEPS = 100_000


@dataclass
class TabularConfig:
    """Settings of every tabular learner; each learner's config adds its name and step size."""

    gamma: float = 0.99
    epsilon: float = 0.1
    initial_q: float = 0.0
    bins: list[int] = field(default_factory=list)
    low: list[float] = field(default_factory=list)
    high: list[float] = field(default_factory=list)

    def __post_init__(self):
        check_discount(self.gamma)
        require(0 <= self.epsilon <= 1, "epsilon", self.epsilon, "0 <= epsilon <= 1")
        check_boxes(self.bins, self.low, self.high)


class TabularLearner(StepLearner):
    """A Q table over discrete (or discretised) states and discrete actions, epsilon-greedy."""

    actions = "discrete"
    observations = "any"
    env_model = "optional"  # only to report the value error against V*, where the env has a model

    @classmethod
    def memory_use(cls, config, observation_space, action_space) -> dict[str, int]:
        """The Q table (and, where the env has a model, V*: smaller)."""
        return {"bins": sizes.grid_points(config.bins) * int(action_space.n) * sizes.FLOAT64}

    def __init__(
        self, config: TabularConfig, observation_space: gym.Space, action_space: gym.Space, seed: int, env_model=None
    ):
        name = config.name
        if isinstance(observation_space, gym.spaces.Discrete):
            require(not config.bins, "algo.bins", list(config.bins), "no discretizer for a discrete observation space")
            self.discretizer, n_states = None, int(observation_space.n)
        else:
            shape = observation_space.shape
            require(
                bool(config.bins),
                "algo.bins",
                list(config.bins),
                f"algo={name} needs a discrete observation space or a state discretizer: "
                f"set algo.bins, algo.low and algo.high ({shape[0]} values each)",
            )
            require(
                len(shape) == 1 and len(config.bins) == shape[0],
                "algo.bins",
                list(config.bins),
                f"one bin count per observation dimension ({shape[0]})",
            )
            self.discretizer = StateDiscretizer(config.bins, config.low, config.high)
            n_states = self.discretizer.n_states
        self.config = config
        self.n_actions = int(action_space.n)
        self.q = np.full((n_states, self.n_actions), config.initial_q)
        self.epsilon = config.epsilon  # the exploration rate now (MC's may decay)
        self.rng = np.random.default_rng(seed)
        self.squared_error_sum, self.updates = 0.0, 0
        self._last_observation, self._last_box = None, 0
        model = model_of(env_model)
        if model is None or len(model.terminal) != n_states:
            self.optimal_values, self.nonterminal = None, None
        else:
            self.optimal_values, _, _ = solve_values(
                model, config.gamma, OPTIMAL_VALUES_TOLERANCE, OPTIMAL_VALUES_MAX_SWEEPS
            )
            self.nonterminal = ~model.terminal

    def state(self, obs) -> int:
        """The table row of ``obs``. A step asks for each observation twice (``act`` on it, then
        ``observe`` on it as the next or the last one), so the last box found is remembered."""
        if self.discretizer is None:
            return int(obs)
        key = obs.tobytes()
        if key != self._last_observation:
            self._last_observation, self._last_box = key, self.discretizer(obs)
        return self._last_box

    def act(self, obs, explore: bool) -> int:
        q = self.q[self.state(obs)]
        if not explore:
            return int(q.argmax())
        if self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.n_actions))
        values = q.tolist()  # a few actions: python's max and comparisons cost less than numpy's calls
        best = max(values)
        ties = [action for action, value in enumerate(values) if value == best]
        # numpy's choice among one draws no random number: the same stream as choosing always
        return ties[0] if len(ties) == 1 else int(self.rng.choice(ties))

    def max_q(self, state: int) -> float:
        """max_a Q(s, a)."""
        return max(self.q[state].tolist())

    def epsilon_greedy_value(self, state: int) -> float:
        """sum_a pi(a | s) Q(s, a) under the epsilon-greedy policy (ties share the greedy mass)."""
        q = self.q[state]
        greedy = q == q.max()
        probabilities = self.epsilon / self.n_actions + (1 - self.epsilon) * greedy / greedy.sum()
        return float(probabilities @ q)

    def step_towards(self, state: int, action: int, target: float, step_size: float) -> None:
        """Q(s, a) <- Q(s, a) + step_size * (target - Q(s, a)), remembering the squared error."""
        error = target - self.q[state, action]
        self.squared_error_sum += error * error
        self.updates += 1
        self.q[state, action] += step_size * error

    def losses(self) -> dict[str, float]:
        """``q_loss`` (mean squared update error since the last call) and the value error, if known."""
        losses = {"q_loss": self.squared_error_sum / max(self.updates, 1)}
        self.squared_error_sum, self.updates = 0.0, 0
        if self.optimal_values is not None:
            error = np.abs(self.q.max(axis=1) - self.optimal_values)[self.nonterminal]
            losses.update(value_error_mean=float(error.mean()), value_error_max=float(error.max()))
        return losses

    def state_dict(self) -> dict:
        return {"q": self.q.copy(), "rng": self.rng.bit_generator.state}

    def load_state_dict(self, state: dict) -> None:
        self.q = state["q"].copy()
        self.rng.bit_generator.state = state["rng"]
