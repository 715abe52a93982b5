"""Every-visit Monte Carlo control: Q(s, a) follows the returns observed after each visit of (s, a).

Seed 002, "Monte-Carlo Sampling" (p.37) and "TD-Learning" (p.39): follow the policy for whole
episodes and average the return observed after every visit; the epsilon-greedy policy on the
estimates improves as they do (Sutton & Barto ch. 5.4, every-visit, on-policy). At the end of
every episode, backwards from its last step::

    G <- r_t + gamma * G                     (G = 0 after the last step)
    N(s_t, a_t) <- N(s_t, a_t) + 1
    Q(s_t, a_t) <- Q(s_t, a_t) + alpha * (G - Q(s_t, a_t))

with alpha set by ``step_size``:

* ``forgetting`` (the default): the old estimate fades by a factor (1 - ``learning_rate``) per
  episode since (s, a) was last updated, alpha = 1 - (1 - learning_rate)^(k - k_last) after k
  episodes (a further visit within the same episode counts as one episode). A pair updated in
  every episode moves by learning_rate, like constant-alpha MC; a pair seen again after many
  episodes -- an action tried only on exploratory moves, or one on a path the greedy policy left
  long ago -- takes most of the new return, since its old estimate followed an older policy. The
  first return replaces the initial value.
* ``constant``: alpha = ``learning_rate`` at every visit, constant-alpha MC (Sutton & Barto 6.1,
  eq. 6.1). Off the greedy path the estimates go stale: on the 15x15 grid, an optimal action
  sampled only on exploratory moves, its last return spoilt by a fall into the pit, keeps its
  bad value for hundreds of episodes, and the final greedy policy takes detours or loops.
* ``sample_average``: alpha = 1 / N(s, a). The sample average never forgets the long, looping
  returns of the first near-random episodes, which make up most of the visits (on the 15x15
  grid it stays 2-12 moves off the shortest path after 2000 episodes).

After every episode epsilon decays as epsilon / (1 + k / epsilon_decay_episodes) after k
episodes (GLIE: greedy in the limit, every action tried infinitely often), which also takes the
noise of the exploratory moves out of the later returns.

An episode cut by its time limit has no observed tail: its return is bootstrapped from the
epsilon-greedy value of the state where it was cut. The trainer does not say when an episode was
cut: one was when the next transition does not start from its last successor (the episode is
learned from then, after the next episode's first action), or when ``update()`` comes first (the
trainer calls it between episodes, after ``episodes_per_iteration`` of them). Learning after each
episode rather than in ``update()`` matters: with the policy fixed for 5 episodes, the final
greedy policy on the 15x15 grid was optimal on 6 of 10 seeds after 5000 episodes, against 10.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rlcore.algos.tabular import TabularConfig, TabularLearner
from rlcore.errors import ConfigError, require

STEP_SIZES = ("forgetting", "constant", "sample_average")


@dataclass
class MonteCarloConfig(TabularConfig):
    name: str = "mc"
    epsilon: float = 0.2
    step_size: str = "forgetting"
    learning_rate: float = 0.005
    epsilon_decay_episodes: float = 500.0

    def __post_init__(self):
        super().__post_init__()
        require(self.step_size in STEP_SIZES, "step_size", self.step_size, f"one of {list(STEP_SIZES)}")
        require(
            0 < self.learning_rate <= 1,
            "learning_rate",
            self.learning_rate,
            "0 < learning_rate <= 1 (forgetting per episode, or constant alpha)",
        )
        require(
            self.epsilon_decay_episodes >= 0,
            "epsilon_decay_episodes",
            self.epsilon_decay_episodes,
            "epsilon_decay_episodes >= 0 (0: a constant epsilon)",
        )


class MonteCarlo(TabularLearner):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.visits = np.zeros_like(self.q, dtype=np.int64)
        self.last_update = np.zeros_like(self.q, dtype=np.int64)  # episodes learned at (s, a)'s last update
        self.episodes_learned = 0
        self.episode: list[tuple[int, int, float]] = []  # the episode under way: (s_t, a_t, r_t)
        self.last_next_state: int | None = None

    def observe(self, obs, action, reward, next_obs, terminated) -> None:
        state = self.state(obs)
        if self.episode and state != self.last_next_state:
            self.learn_episode(cut_at=self.last_next_state)  # a new episode: the last one was cut
        self.episode.append((state, action, reward))
        self.last_next_state = self.state(next_obs)
        if terminated:
            self.learn_episode(cut_at=None)

    def learn_episode(self, cut_at: int | None) -> None:
        """The every-visit update from the episode under way, then the GLIE decay of epsilon."""
        episode_return = 0.0 if cut_at is None else self.epsilon_greedy_value(cut_at)
        for state, action, reward in reversed(self.episode):
            episode_return = reward + self.config.gamma * episode_return
            self.visits[state, action] += 1
            self.step_towards(state, action, episode_return, self.alpha(state, action))
            self.last_update[state, action] = self.episodes_learned
        self.episodes_learned += 1
        self.episode = []
        self.epsilon = self.decayed_epsilon()

    def update(self) -> dict[str, float]:
        if self.episode:
            self.learn_episode(cut_at=self.last_next_state)
        self.last_next_state = None
        return {**self.losses(), "epsilon": self.epsilon}

    def alpha(self, state: int, action: int) -> float:
        """The step size alpha for this visit of (s, a) under ``step_size`` (N(s, a) counts the visit already)."""
        config, visits = self.config, self.visits[state, action]
        if config.step_size == "sample_average":
            return 1.0 / visits
        if config.step_size == "constant":
            return config.learning_rate
        if visits == 1:
            return 1.0  # forgetting: the first return replaces the initial value
        episodes_since = max(self.episodes_learned - self.last_update[state, action], 1)
        return 1.0 - (1.0 - config.learning_rate) ** episodes_since

    def decayed_epsilon(self) -> float:
        """GLIE: epsilon_k = epsilon / (1 + k / epsilon_decay_episodes) after k episodes (-> 0, never 0)."""
        if not self.config.epsilon_decay_episodes:
            return self.config.epsilon
        return self.config.epsilon / (1 + self.episodes_learned / self.config.epsilon_decay_episodes)

    def state_dict(self) -> dict:
        return {
            **super().state_dict(),
            "visits": self.visits.copy(),
            "last_update": self.last_update.copy(),
            "episodes_learned": self.episodes_learned,
        }

    def load_state_dict(self, state: dict) -> None:
        if "last_update" not in state:
            raise ConfigError(
                "algo.step_size",
                self.config.step_size,
                "the checkpoint was written by MC before it had step sizes (it ran constant alpha); "
                "start a new run (hydra.run.dir)",
            )
        super().load_state_dict(state)
        self.visits = state["visits"].copy()
        self.last_update = state["last_update"].copy()
        self.episodes_learned = state["episodes_learned"]
        self.epsilon = self.decayed_epsilon()
