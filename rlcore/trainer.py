"""The training loop: collect episodes, update, evaluate the greedy policy, log, checkpoint.

One *iteration* of a step-based or batch learner (rlcore/algos/base.py) collects
``episodes_per_iteration`` episodes with its behaviour policy, then calls ``algo.update()`` once.
One iteration of an episodic policy-search learner (the same file) rolls out the
population that ``algo.ask()`` returns -- batched across ``rollout_workers`` processes, each
episode from its own seeded start state -- and hands the episodes to ``algo.tell()``.

Every ``eval_every`` iterations (after the solve only with ``eval_after_solved``, and always at
the end of the run) the greedy policy is run on ``eval_episodes`` fixed start states;
the first evaluation in which at least ``eval_success_threshold`` of them succeed (default 1.0:
all of them) sets ``episodes_to_solve`` (training episodes consumed so far), the number the seeds
measure learning by. The learner's own convergence test (``convergence_test``: the training
return stops changing, or a metric the learner logs, such as its gradient norm, falls below a
threshold) sets ``episodes_to_converge``, which Bocsi & Csato count (seed 001, sec. 3).

After every ``checkpoint_every`` iterations, once ``checkpoint_interval_s`` seconds of training
have passed since the last checkpoint (0: at once), the whole training state is written to
``checkpoint.pt``; the last iteration always writes it. A resumed run continues from it with the
same numbers as a run never interrupted, so the interval trades only the work replayed.
"""

from __future__ import annotations

import math
import os
import random
import time
from collections import deque
from dataclasses import dataclass, field, replace
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from tqdm import tqdm

from rlcore.algos.base import Learner, check_finite_losses
from rlcore.config import TrainerConfig
from rlcore.episode import run_episode
from rlcore.errors import BadInput, ConfigError, TrainingDiverged
from rlcore.logger import RunLogger
from rlcore.rollout import Rollouts, RolloutTask

CHECKPOINT_FILE = "checkpoint.pt"
ROLLOUT_WINDOW = 100  # training episodes averaged in the rollout/ metrics, as in Stable-Baselines3
EVAL_SEED_OFFSET = 1_000_000  # evaluation start states are seeded apart from training's
Outcome = tuple[float, int, bool]  # an episode's return, length and success


@dataclass
class Progress:
    """Counters that a checkpoint carries, so a resumed run continues where it stopped."""

    iterations: int = 0
    episodes: int = 0
    steps: int = 0
    training_successes: int = 0  # training episodes that ended in the env's success
    episodes_to_solve: int | None = None
    last_eval_return: float | None = None
    last_eval_iteration: int | None = None
    episodes_to_converge: int | None = None
    convergence_values: list[float] = field(default_factory=list)  # per iteration, the last 2 windows
    wall_time_s: float = 0.0
    failed_starts: list[int] = field(default_factory=list)  # evaluation starts, the latest failure first


class Trainer:
    def __init__(
        self,
        env: gym.Env,
        eval_env: gym.Env,
        algo: Learner,
        config: TrainerConfig,
        run_dir: Path,
        seed: int,
        rollouts: Rollouts | None = None,
        identity: dict | None = None,
    ):
        """``rollouts`` is required for an episodic learner (``algo.kind == "episodic"``);
        ``identity`` (the settings that define the run) is stored in every checkpoint."""
        self.env, self.eval_env, self.algo, self.config = env, eval_env, algo, config
        self.rollouts = rollouts
        self.identity = identity or {}
        self.episodic = algo.kind == "episodic"
        self.run_dir = Path(run_dir)
        self.seed = seed
        self.episode_seeds = np.random.default_rng([seed, 1])
        self.progress = Progress()
        self.recent_returns: deque[float] = deque(maxlen=ROLLOUT_WINDOW)
        self.recent_lengths: deque[int] = deque(maxlen=ROLLOUT_WINDOW)
        self.recent_successes: deque[bool] = deque(maxlen=ROLLOUT_WINDOW)
        self.env.reset(seed=seed)
        self.env.action_space.seed(seed)

    @property
    def checkpoint_path(self) -> Path:
        return self.run_dir / CHECKPOINT_FILE

    def fit(self, logger: RunLogger) -> Progress:
        """Train until the episode budget is spent (or, with ``stop_when_solved``, solved)."""
        config, progress = self.config, self.progress
        session_start, session_steps = time.perf_counter(), 0
        last_checkpoint = session_start
        wall_time_before = progress.wall_time_s
        bar = tqdm(total=config.max_episodes, initial=progress.episodes, unit="ep", disable=not config.progress)
        while not self._done():
            episodes, losses = self._episodic_iteration() if self.episodic else self._step_based_iteration()
            check_finite_losses(losses)
            for episode_return, length, success in episodes:
                self.recent_returns.append(episode_return)
                self.recent_lengths.append(length)
                self.recent_successes.append(success)
            iteration_steps = sum(length for _, length, _ in episodes)
            progress.episodes += len(episodes)
            progress.training_successes += sum(success for *_, success in episodes)
            progress.steps += iteration_steps
            session_steps += iteration_steps
            progress.iterations += 1
            elapsed = time.perf_counter() - session_start
            progress.wall_time_s = wall_time_before + elapsed
            metrics = {
                "rollout/ep_rew_mean": float(np.mean(self.recent_returns)),
                "rollout/ep_len_mean": float(np.mean(self.recent_lengths)),
                "rollout/success_rate": float(np.mean(self.recent_successes)),
                **{f"train/{name}": value for name, value in losses.items()},
                "time/fps": session_steps / max(elapsed, 1e-9),
                "time/episodes": progress.episodes,
                "time/iterations": progress.iterations,
            }
            self._test_convergence(episodes, metrics)
            if self._evaluation_due() or self._done():
                metrics.update(self._evaluate())
            logger.log(progress.steps, progress.episodes, metrics)
            bar.update(len(episodes))
            bar.set_postfix(
                ret=f"{metrics['rollout/ep_rew_mean']:.1f}",
                eval=f"{progress.last_eval_return:.1f}" if progress.last_eval_return is not None else "-",
                solved_at=progress.episodes_to_solve,
            )
            since_checkpoint = time.perf_counter() - last_checkpoint
            if self._done() or (
                progress.iterations % config.checkpoint_every == 0 and since_checkpoint >= config.checkpoint_interval_s
            ):
                logger.flush()
                self.save_checkpoint()
                last_checkpoint = time.perf_counter()
        bar.close()
        return progress

    def _step_based_iteration(self) -> tuple[list[Outcome], dict[str, float]]:
        episodes = [self._run_episode(self.env, explore=True) for _ in range(self.config.episodes_per_iteration)]
        return episodes, self.algo.update()

    def _episodic_iteration(self) -> tuple[list[Outcome], dict[str, float]]:
        tasks = self.algo.ask()
        # Common random numbers: the whole population starts from one state, new every iteration,
        # so that its returns differ by the policies and not by the start states.
        start_seed = int(self.episode_seeds.integers(2**31))
        episodes = self.rollouts.run([replace(task, env_seed=start_seed) for task in tasks])
        losses = self.algo.tell(episodes)
        if not np.isfinite(self.algo.greedy_parameters()).all():
            raise TrainingDiverged("the policy parameters became non-finite")
        return [(e.episode_return, e.length, e.success) for e in episodes], losses

    def _evaluation_due(self) -> bool:
        """Every ``eval_every`` iterations; once solved, only if ``eval_after_solved``."""
        solved = self.progress.episodes_to_solve is not None
        return self.progress.iterations % self.config.eval_every == 0 and (self.config.eval_after_solved or not solved)

    def _done(self) -> bool:
        """The budget is spent, or every condition the run stops at (solved, converged) holds."""
        config, progress = self.config, self.progress
        if progress.episodes >= config.max_episodes:
            return True
        if not (config.stop_when_solved or config.stop_when_converged):
            return False
        solved = not config.stop_when_solved or progress.episodes_to_solve is not None
        converged = not config.stop_when_converged or progress.episodes_to_converge is not None
        return solved and converged

    def _test_convergence(self, episodes: list[Outcome], metrics: dict[str, float]) -> None:
        """Set ``episodes_to_converge`` the first time the learner's convergence test fires."""
        config, progress = self.config, self.progress
        if progress.episodes_to_converge is not None:
            return
        if config.convergence_test == "return_change":
            value = float(np.mean([episode_return for episode_return, *_ in episodes]))
        elif config.convergence_test in metrics:
            value = metrics[config.convergence_test]
        else:
            logged = sorted(key for key in metrics if key.startswith("train/"))
            allowed = f"return_change, or one of the metrics this learner logs: {', '.join(logged) or 'none'}"
            raise ConfigError("trainer.convergence_test", config.convergence_test, allowed)
        window = config.convergence_window
        progress.convergence_values = values = [*progress.convergence_values, value][-2 * window :]
        if config.convergence_test == "return_change":
            if len(values) < 2 * window:
                return
            before, last = np.mean(values[:window]), np.mean(values[window:])
            converged = abs(last - before) <= config.convergence_threshold * max(abs(before), 1.0)
        else:
            converged = len(values) >= window and np.mean(values[-window:]) <= config.convergence_threshold
        if converged:
            progress.episodes_to_converge = progress.episodes

    def _run_episode(self, env: gym.Env, explore: bool, seed: int | None = None) -> Outcome:
        algo = self.algo
        algo.start_episode(explore)
        episode = run_episode(env, lambda obs: algo.act(obs, explore), seed, algo.observe if explore else None)
        return episode.episode_return, episode.length, episode.success

    def _evaluate(self) -> dict[str, float]:
        """Greedy episodes from fixed start states (the same ones at every evaluation).

        With ``eval_stop_at_failure`` an evaluation ends as soon as too many episodes have failed
        for it to reach ``eval_success_threshold``: it falls short either way, so
        ``episodes_to_solve`` is the same, and the episodes not run are not averaged into
        ``eval/mean_reward``. It runs the starts that failed before first, the latest first: a
        policy that failed from a start tends to fail there again, and ends the evaluation sooner.
        The evaluation that ends the run always runs every episode (it gives ``final_eval_return``).
        """
        seeds = [self.seed + EVAL_SEED_OFFSET + k for k in range(self.config.eval_episodes)]
        needed = self.successes_needed()
        if self.config.eval_stop_at_failure and not self._done():
            failed, by_start = self.progress.failed_starts, {}
            for start in failed + [k for k in range(len(seeds)) if k not in failed]:
                (by_start[start],) = self._greedy_episodes([seeds[start]])
                if not by_start[start][-1]:
                    failed = [start] + [k for k in failed if k != start]
                if sum(not success for *_, success in by_start.values()) > len(seeds) - needed:
                    break
            self.progress.failed_starts = failed
            results = [by_start[start] for start in sorted(by_start)]  # averaged in the starts' order
        else:
            results = self._greedy_episodes(seeds)
        returns, lengths, successes = zip(*results, strict=True)
        success_rate = float(np.mean(successes))
        progress = self.progress
        progress.last_eval_return = float(np.mean(returns))
        progress.last_eval_iteration = progress.iterations
        if sum(successes) >= needed and progress.episodes_to_solve is None:
            progress.episodes_to_solve = progress.episodes
        return {
            "eval/mean_reward": progress.last_eval_return,
            "eval/mean_ep_length": float(np.mean(lengths)),
            "eval/success_rate": success_rate,
        }

    def successes_needed(self) -> int:
        """Successful evaluation episodes that solve the task: ``eval_success_threshold`` of them."""
        return math.ceil(self.config.eval_success_threshold * self.config.eval_episodes - 1e-9)

    def _greedy_episodes(self, seeds: list[int]) -> list[Outcome]:
        """(return, length, success) of the greedy policy from each seeded start state."""
        if self.episodic:
            theta = self.algo.greedy_parameters()
            episodes = self.rollouts.run([RolloutTask(theta=theta, env_seed=seed) for seed in seeds])
            return [(e.episode_return, e.length, e.success) for e in episodes]
        return [self._run_episode(self.eval_env, explore=False, seed=seed) for seed in seeds]

    # -- checkpoints ---------------------------------------------------------------------------
    def save_checkpoint(self) -> None:
        """Write the whole training state atomically: a kill leaves the old or the new file."""
        state = {
            "identity": self.identity,
            "algo": self.algo.state_dict(),
            "progress": vars(self.progress).copy(),
            "recent_returns": list(self.recent_returns),
            "recent_lengths": list(self.recent_lengths),
            "recent_successes": list(self.recent_successes),
            "rng": {
                "python": random.getstate(),
                "numpy": np.random.get_state(),
                "torch": torch.get_rng_state(),
                "env": self.env.unwrapped.np_random.bit_generator.state,
                "action_space": self.env.action_space.np_random.bit_generator.state,
                "episode_seeds": self.episode_seeds.bit_generator.state,
            },
        }
        tmp = self.checkpoint_path.with_suffix(".pt.tmp")
        try:
            with open(tmp, "wb") as f:
                torch.save(state, f)
                f.flush()
                os.fsync(f.fileno())
        except BaseException:  # a full disk, a signal: the previous checkpoint stays as it was
            tmp.unlink(missing_ok=True)
            raise
        os.replace(tmp, self.checkpoint_path)

    def load_checkpoint(self) -> None:
        state = read_checkpoint(self.checkpoint_path)
        self.algo.load_state_dict(state["algo"])
        self.progress = Progress(**state["progress"])
        self.recent_returns.extend(state["recent_returns"])
        self.recent_lengths.extend(state["recent_lengths"])
        self.recent_successes.extend(state.get("recent_successes", []))  # absent: written before it was logged
        rng = state["rng"]
        random.setstate(rng["python"])
        np.random.set_state(rng["numpy"])
        torch.set_rng_state(rng["torch"])
        self.env.unwrapped.np_random.bit_generator.state = rng["env"]
        self.env.action_space.np_random.bit_generator.state = rng["action_space"]
        self.episode_seeds.bit_generator.state = rng["episode_seeds"]


def read_checkpoint(path: Path, set_aside: bool = True) -> dict:
    """A checkpoint's state; one that cannot be read (truncated, garbage) raises :class:`BadInput`,
    moved aside to ``checkpoint.pt.unreadable`` first (with ``set_aside``), so that a new start
    begins afresh and the bad file is kept to look at."""
    try:
        state = torch.load(path, weights_only=False)
        if not isinstance(state, dict) or not {"identity", "algo", "progress", "rng"} <= state.keys():
            raise ValueError("not a checkpoint of rlcore")
        return state
    except Exception as error:  # torch.load raises whatever its unpickler meets in a corrupted file
        reason = f"{path} cannot be read ({type(error).__name__})"
        if not set_aside:
            raise BadInput(reason) from None
        aside = path.with_name(path.name + ".unreadable")
        os.replace(path, aside)
        raise BadInput(f"{reason}; it is kept as {aside.name}; run again to start afresh") from None


def checkpoint_identity(path: Path) -> dict:
    """The identity stored in a checkpoint: the settings of the run that wrote it."""
    return read_checkpoint(path)["identity"]
