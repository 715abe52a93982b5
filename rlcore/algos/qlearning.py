"""Tabular Q-learning (Watkins 1989): off-policy TD control, epsilon-greedy behaviour.

Seed 002, "TD-Learning" (p.39-40) and the Q-learning update recalled on "Update on Bellman
residual error" (p.70). After every step (s, a, r, s')::

    Q(s, a) <- Q(s, a) + alpha * [ r + gamma * max_a' Q(s', a') - Q(s, a) ]     (target r if s' is terminal)

On the cart-pole the states are boxes of the state discretizer (``bins``, ``low``, ``high``): the
Q-learning baseline of seed 001. See :mod:`rlcore.algos.tabular` for what the learners share.
"""

from __future__ import annotations

from dataclasses import dataclass

from rlcore.algos.tabular import TabularConfig, TabularLearner
from rlcore.errors import require


@dataclass
class QLearningConfig(TabularConfig):
    name: str = "qlearning"
    learning_rate: float = 0.1

    def __post_init__(self):
        super().__post_init__()
        require(0 < self.learning_rate <= 1, "learning_rate", self.learning_rate, "0 < learning_rate <= 1")


class QLearning(TabularLearner):
    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        next_value = 0.0 if terminated else self.max_q(self.state(next_obs))
        target = reward + self.config.gamma * next_value
        self.step_towards(self.state(obs), action, target, self.config.learning_rate)

    def update(self) -> dict[str, float]:
        """Learning happens step by step in ``observe``; this reports the losses."""
        return self.losses()
