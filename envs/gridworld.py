"""A gridworld with a goal and a fire pit: a small finite MDP whose model is known.

After seed 002 ("RL: Discrete State", "RL: Discrete Actions", "RL: the effect of the
environment", p.9-13): 15 x 15 = 225 states, four moves, deterministic or stochastic transitions.

Layout (``size`` n, default 15; row 0 at the top, state index ``row * n + col``)::

    . . . . G       G  goal, top-right corner (n - 1): the episode ends there
    . F F F .       F  fire pit, the central square of side n - 2 * (n // 3): the episode ends there
    . F F F .       S  start, bottom-left corner (n * (n - 1))
    . F F F .
    S . . . .       (n = 5 shown; for n = 15 the pit covers rows and columns 5-9, 25 cells)

Actions: 0 up, 1 right, 2 down, 3 left. A move into the border leaves the agent where it is.
With ``slip`` > 0 the agent moves in one of the two perpendicular directions instead, each with
probability ``slip / 2`` (seed 002 p.12: "transitions across states are not deterministic").

Reward per step: -1 for a move, +10 for the move into the goal, -100 for the move into the fire
pit; the goal and the pit are terminal. The shortest path from the start of the 15 x 15 grid has
28 moves, so the best episode return there is -27 + 10 = -17.

Tasks (``task=``): ``corner`` -- every episode starts at S; ``anywhere`` -- exploring starts,
uniform over the cells that are neither goal nor pit.

The model is exposed for dynamic programming: ``transitions[s, a, s']`` (P), ``rewards[s, a]``
(expected reward R of taking a in s), ``terminal[s]``; terminal states are absorbing with zero
reward. ``optimal_returns[s]`` is the best expected undiscounted return from s (value iteration
on those tables at construction). ``info["is_success"]`` says at every step whether the episode
would count as a success if it ended there: it is at the goal with a return at least
``optimal_returns[start]`` (on the deterministic grid: by a shortest path).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

TASKS = ("corner", "anywhere")
MOVES = np.array([(-1, 0), (0, 1), (1, 0), (0, -1)])  # up, right, down, left as (d_row, d_col)
STEP_REWARD = -1.0
GOAL_REWARD = 10.0
PIT_REWARD = -100.0
RETURN_TOLERANCE = 1e-9


class GridWorldEnv(gym.Env):
    """Gridworld with a goal and a fire pit; see the module docstring for layout and rewards."""

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    def __init__(self, size: int = 15, slip: float = 0.0, task: str = "corner", render_mode: str | None = None):
        if size < 3:
            raise ValueError(f"size={size} must be >= 3")
        if not 0 <= slip <= 1:
            raise ValueError(f"slip={slip} must be in [0, 1]")
        if task not in TASKS:
            raise ValueError(f"task={task!r} is not one of {list(TASKS)}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r} is not one of {self.metadata['render_modes']}")
        self.size, self.slip, self.task, self.render_mode = size, slip, task, render_mode
        n_states = size * size
        self.observation_space = gym.spaces.Discrete(n_states)
        self.action_space = gym.spaces.Discrete(len(MOVES))

        self.goal = size - 1
        self.start = size * (size - 1)
        margin = size // 3
        self.pit = np.zeros(n_states, dtype=bool)
        self.pit.reshape(size, size)[margin : size - margin, margin : size - margin] = True
        self.terminal = self.pit.copy()
        self.terminal[self.goal] = True
        self.transitions, self.rewards = self._model()
        self.optimal_returns = self._undiscounted_optimal_values()
        self.start_states = np.flatnonzero(~self.terminal)

        self._state = self.start
        self._episode_start = self.start
        self._episode_return = 0.0

    def _model(self) -> tuple[np.ndarray, np.ndarray]:
        """P[s, a, s'] and R[s, a] (expected reward), with absorbing zero-reward terminal states."""
        n_states, n_actions = self.observation_space.n, self.action_space.n
        transitions = np.zeros((n_states, n_actions, n_states))
        reward_on_arrival = np.full(n_states, STEP_REWARD)
        reward_on_arrival[self.goal] = GOAL_REWARD
        reward_on_arrival[self.pit] = PIT_REWARD
        for state in range(n_states):
            if self.terminal[state]:
                transitions[state, :, state] = 1.0
                continue
            row, col = divmod(state, self.size)
            for action in range(n_actions):
                perpendicular = ((action + 1) % 4, (action + 3) % 4)
                for move, probability in ((action, 1 - self.slip), *((p, self.slip / 2) for p in perpendicular)):
                    next_row = min(max(row + MOVES[move][0], 0), self.size - 1)
                    next_col = min(max(col + MOVES[move][1], 0), self.size - 1)
                    transitions[state, action, next_row * self.size + next_col] += probability
        rewards = transitions @ reward_on_arrival
        rewards[self.terminal] = 0.0
        return transitions, rewards

    def _undiscounted_optimal_values(self) -> np.ndarray:
        """V*(s) = max_a R(s, a) + sum_s' P(s, a, s') V*(s'), by value iteration with gamma = 1."""
        values = np.zeros(self.observation_space.n)
        while True:
            backup = np.where(self.terminal, 0.0, (self.rewards + self.transitions @ values).max(axis=1))
            if np.max(np.abs(backup - values)) < 1e-12:
                return backup
            values = backup

    # -- gymnasium API -----------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if self.task == "corner":
            self._state = self.start
        else:
            self._state = int(self.np_random.choice(self.start_states))
        self._episode_start, self._episode_return = self._state, 0.0
        return self._state, {"is_success": False}

    def step(self, action):
        state, action = self._state, int(action)
        next_state = int(self.np_random.choice(self.observation_space.n, p=self.transitions[state, action]))
        if next_state == self.goal:
            reward = GOAL_REWARD
        elif self.pit[next_state]:
            reward = PIT_REWARD
        else:
            reward = STEP_REWARD
        self._state = next_state
        self._episode_return += reward
        best = self.optimal_returns[self._episode_start]
        success = next_state == self.goal and self._episode_return >= best - RETURN_TOLERANCE
        return next_state, reward, bool(self.terminal[next_state]), False, {"is_success": success}

    def render(self):
        if self.render_mode != "ansi":
            return None
        cells = np.full(self.observation_space.n, ".")
        cells[self.pit] = "F"
        cells[self.goal] = "G"
        cells[self._state] = "A"
        return "\n".join(" ".join(row) for row in cells.reshape(self.size, self.size)) + "\n"
