"""Every-visit Monte Carlo control: Q(s, a) is the average of the returns that followed it.

Seed 002, "Monte-Carlo Sampling" (p.37) and "TD-Learning" (p.39): follow the policy for whole
episodes and average the return observed after every visit; the epsilon-greedy policy on the
averages improves as they do (Sutton & Barto ch. 5.4, every-visit, on-policy). In ``update()``,
for every episode collected since the last one, backwards from its end::

    G <- r_t + gamma * G                     (G = 0 after the last step)
    N(s_t, a_t) <- N(s_t, a_t) + 1
    Q(s_t, a_t) <- Q(s_t, a_t) + (G - Q(s_t, a_t)) / N(s_t, a_t)

An episode cut by its time limit has no return (its tail is unknown, and counting it as if the
episode had ended there makes standing still look good near the cut), so only episodes that reach
a terminal state are averaged. The trainer does not say when an episode was cut: one was when the
next transition does not start from its last successor, or when ``update()`` comes first (the
trainer calls it between episodes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rlcore.algos.tabular import TabularConfig, TabularLearner


@dataclass
class MonteCarloConfig(TabularConfig):
    name: str = "mc"


class MonteCarlo(TabularLearner):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.visits = np.zeros_like(self.q, dtype=np.int64)
        self.episodes: list[tuple[list[tuple[int, int, float]], int | None]] = []  # (s_t, a_t, r_t), cut at
        self.episode: list[tuple[int, int, float]] = []  # the episode under way
        self.last_next_state: int | None = None

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        state = self.state(obs)
        if self.episode and state != self.last_next_state:
            self._end_episode(cut_at=self.last_next_state)  # a new episode: the last one was cut
        self.episode.append((state, action, reward))
        self.last_next_state = self.state(next_obs)
        if terminated:
            self._end_episode(cut_at=None)

    def _end_episode(self, cut_at: int | None) -> None:
        self.episodes.append((self.episode, cut_at))
        self.episode = []

    def update(self) -> dict[str, float]:
        if self.episode:
            self._end_episode(cut_at=self.last_next_state)
        for episode, cut_at in self.episodes:
            episode_return = 0.0 if cut_at is None else self.epsilon_greedy_value(cut_at)
            for state, action, reward in reversed(episode):
                episode_return = reward + self.config.gamma * episode_return
                self.visits[state, action] += 1
                self.step_towards(state, action, episode_return, 1.0 / self.visits[state, action])
        self.episodes, self.last_next_state = [], None
        return self.losses()

    def state_dict(self) -> dict:
        return {**super().state_dict(), "visits": self.visits.copy()}

    def load_state_dict(self, state: dict) -> None:
        super().load_state_dict(state)
        self.visits = state["visits"].copy()
