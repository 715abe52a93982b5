"""Tabular SARSA (Rummery & Niranjan 1994): on-policy TD control, epsilon-greedy.

Seed 002, "Sarsa: On-Policy TD Control" (p.41-42). The update of step t waits for the action the
policy takes at s_{t+1}::

    Q(s_t, a_t) <- Q(s_t, a_t) + alpha * [ r_t + gamma * Q(s_{t+1}, a_{t+1}) - Q(s_t, a_t) ]

with target r_t when s_{t+1} is terminal. The trainer does not say when an episode was cut by its
time limit; a transition whose successor is not the state the next one starts from (a new
episode), and the last transition before ``update()``, bootstrap with the expected value of
s_{t+1} under the epsilon-greedy policy instead (the Expected SARSA target).
"""

from __future__ import annotations

from dataclasses import dataclass

from rlcore.algos.tabular import TabularConfig, TabularLearner
from rlcore.errors import require


@dataclass
class SarsaConfig(TabularConfig):
    name: str = "sarsa"
    learning_rate: float = 0.1

    def __post_init__(self):
        super().__post_init__()
        require(0 < self.learning_rate <= 1, "learning_rate", self.learning_rate, "0 < learning_rate <= 1")


class Sarsa(TabularLearner):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.pending: tuple[int, int, float, int] | None = None  # (s_t, a_t, r_t, s_{t+1}) awaiting a_{t+1}

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        state = self.state(obs)
        if self.pending is not None:
            pending_next = self.pending[3]
            if pending_next == state:
                self._apply(self.q[state, action])
            else:
                self._apply(self.epsilon_greedy_value(pending_next))
        if terminated:
            self.step_towards(state, action, reward, self.config.learning_rate)
        else:
            self.pending = (state, action, reward, self.state(next_obs))

    def _apply(self, next_value: float) -> None:
        state, action, reward, _ = self.pending
        self.step_towards(state, action, reward + self.config.gamma * next_value, self.config.learning_rate)
        self.pending = None

    def update(self) -> dict[str, float]:
        """Learning happens step by step in ``observe``; this settles a cut-off last step and reports."""
        if self.pending is not None:
            self._apply(self.epsilon_greedy_value(self.pending[3]))
        return self.losses()
