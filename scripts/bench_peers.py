"""rlcore's learners against Stable-Baselines3 (SAC, TD3, PPO with default settings), seed by seed.

    pip install -e ".[peers]"
    python scripts/bench_peers.py [--seeds 10] [--first-seed 1000] [--task swingup] [--observation sincos]
        [--peers sac,td3,ppo] [--rlcore experiment=nfqca_swingup,experiment=nfq_swingup]
        [--max-episodes 300] [--wall-cap 1200] [--jobs 1] [--out benchmarks/peers]

Every learner is judged by the trainer's own success test (rlcore/trainer.py): after every 5
training episodes, 5 greedy episodes from the trainer's evaluation start states (seeds
``seed + 1_000_000 + k``); solved at the first evaluation in which all 5 succeed. For each seed the
rlcore presets run first (``train.py`` in ``runs/bench/<preset>/seed<k>``, reused at the same commit,
``rlcore/bench.py``; a preset sets its own env, which should be the one given here), then each SB3
algorithm in this process, on ``rlcore/CartPole-v0`` with ``--task`` and ``--observation``. An SB3
run stops when solved, after ``--max-episodes`` training episodes, or when its wall time (training
and evaluations, as the trainer's ``wall_time_s`` counts them) passes ``--wall-cap``: a capped run
counts as not solved.
Torch runs on one thread for every learner, as the trainer's default ``torch_threads`` does.

With ``--jobs 2`` two runs go at once, one per core (each on one thread); wall times then include
a neighbour's share of the memory bus. Episodes, env steps and wall time go to
``<out>.{md,json}`` (default ``benchmarks/peers``) with the commit and machine.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch

import rlcore.envs  # noqa: F401  (registers rlcore/CartPole-v0)
from rlcore.bench import count, run_train_seed
from rlcore.provenance import ROOT, git_commit, median_iqr, provenance
from rlcore.trainer import EVAL_SEED_OFFSET

EVAL_EVERY_EPISODES = 5
EVAL_EPISODES = 5


def greedy_successes(model, env: gym.Env, seed: int) -> tuple[int, float]:
    """How many of the trainer's evaluation starts the model's greedy policy solves, and its mean return."""
    successes, returns = 0, []
    for k in range(EVAL_EPISODES):
        obs, _ = env.reset(seed=seed + EVAL_SEED_OFFSET + k)
        episode_return, done, info = 0.0, False, {}
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, reward, terminated, truncated, info = env.step(action)
            episode_return += float(reward)
            done = terminated or truncated
        successes += bool(info.get("is_success", False))
        returns.append(episode_return)
    return successes, float(np.mean(returns))


def run_sb3(algo_name: str, env_kwargs: dict, seed: int, max_episodes: int, wall_cap: float) -> dict:
    """Train one SB3 algorithm with its default settings until solved, out of episodes, or capped."""
    import stable_baselines3
    from stable_baselines3.common.callbacks import BaseCallback

    algo_class = getattr(stable_baselines3, algo_name.upper())
    env = gym.make("rlcore/CartPole-v0", **env_kwargs)
    eval_env = gym.make("rlcore/CartPole-v0", **env_kwargs)
    record = {"learner": f"sb3-{algo_name}", "seed": seed, "episodes_to_solve": None, "capped": False}

    class TrainersSuccessTest(BaseCallback):
        def __init__(self):
            super().__init__()
            self.episodes, self.start = 0, time.perf_counter()

        def _on_step(self) -> bool:
            for done in self.locals["dones"]:
                if not done:
                    continue
                self.episodes += 1
                if self.episodes % EVAL_EVERY_EPISODES == 0:
                    successes, mean_return = greedy_successes(self.model, eval_env, seed)
                    record["final_eval_return"] = mean_return
                    if successes == EVAL_EPISODES:
                        record["episodes_to_solve"] = self.episodes
                        return False
            if time.perf_counter() - self.start > wall_cap:
                record["capped"] = True
                return False
            return self.episodes < max_episodes

    model = algo_class("MlpPolicy", env, seed=seed, verbose=0)
    callback = TrainersSuccessTest()
    steps_per_episode = env.spec.max_episode_steps
    model.learn(total_timesteps=(max_episodes + 1) * steps_per_episode, callback=callback)
    record.update(
        total_episodes=callback.episodes,
        total_steps=model.num_timesteps,
        wall_time_s=round(time.perf_counter() - callback.start, 3),
    )
    record.setdefault("final_eval_return", float("nan"))
    return record


def run_task(task: tuple) -> dict:
    """One (learner, seed) of the benchmark, in a worker process: an rlcore preset or an SB3 algorithm."""
    kind, learner, seed, args, commit = task
    torch.set_num_threads(1)
    if kind == "rlcore":
        name = learner.replace("=", "-").replace("/", "-")
        summary = run_train_seed([learner], ROOT / "runs" / "bench" / name / f"seed{seed}", seed, commit)
        return {"learner": name, "capped": False, **summary}
    env_kwargs = {"task": args.task, "observation": args.observation}
    record = run_sb3(learner, env_kwargs, seed, args.max_episodes, args.wall_cap)
    capped = " (capped)" if record["capped"] else ""
    print(
        f"seed {seed:4d} sb3-{learner}: episodes_to_solve={record['episodes_to_solve']} "
        f"wall_time_s={record['wall_time_s']:.1f}{capped}",
        flush=True,
    )
    return record


def summarise(records: list[dict], learner: str) -> dict:
    runs = [r for r in records if r["learner"] == learner]
    solved = [r for r in runs if r["episodes_to_solve"] is not None]
    episodes = median_iqr([r["episodes_to_solve"] for r in solved])
    steps = median_iqr([r["total_steps"] for r in solved])
    wall = median_iqr([r["wall_time_s"] for r in solved])
    return {
        "learner": learner,
        "solved": len(solved),
        "runs": len(runs),
        "capped": sum(r.get("capped", False) for r in runs),
        "episodes_median": episodes[0],
        "episodes_iqr": list(episodes[1:]),
        "steps_median": steps[0],
        "wall_time_s_median": wall[0],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=count(), default=10)
    parser.add_argument(
        "--first-seed", type=count(0), default=1000, help="apart from the seeds the presets were tuned on"
    )
    parser.add_argument("--task", default="swingup")
    parser.add_argument("--observation", default="sincos", help="the env's observation, for every learner")
    parser.add_argument("--peers", default="sac,td3,ppo", help="SB3 algorithms, comma-separated")
    parser.add_argument("--rlcore", default="experiment=nfqca_swingup,experiment=nfq_swingup", help="presets")
    parser.add_argument("--max-episodes", type=count(), default=300)
    parser.add_argument("--wall-cap", type=float, default=1200.0, help="seconds per SB3 run, then 'not solved'")
    parser.add_argument("--jobs", type=count(), default=1, help="runs at once (more than 1 distorts wall times)")
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "peers", help="results path without suffix (.md, .json)"
    )
    args = parser.parse_args()
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        raise SystemExit('error: Stable-Baselines3 is not installed: pip install -e ".[peers]"') from None
    commit = git_commit()
    env_kwargs = {"task": args.task, "observation": args.observation}
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    tasks = [("rlcore", preset, seed, args, commit) for seed in seeds for preset in args.rlcore.split(",") if preset]
    tasks += [("sb3", peer, seed, args, commit) for seed in seeds for peer in args.peers.split(",") if peer]
    tasks.sort(key=lambda task: task[2])  # seed by seed: each seed's learners one after another
    with ProcessPoolExecutor(args.jobs, mp_context=multiprocessing.get_context("spawn")) as pool:
        records = list(pool.map(run_task, tasks))

    learners = list(dict.fromkeys(r["learner"] for r in records))
    result = {
        **provenance(),
        "commit": commit,
        "seeds": list(range(args.first_seed, args.first_seed + args.seeds)),
        "env": {"id": "rlcore/CartPole-v0", **env_kwargs},
        "max_episodes": args.max_episodes,
        "wall_cap_s": args.wall_cap,
        "summary": [summarise(records, learner) for learner in learners],
        "runs": records,
    }
    Path(f"{args.out}.json").write_text(json.dumps(result, indent=2) + "\n")
    summary_rows = "\n".join(
        f"| {s['learner']} | {s['solved']}/{s['runs']} | {s['capped']} | {s['episodes_median']:g} "
        f"| {s['episodes_iqr'][0]:g}-{s['episodes_iqr'][1]:g} | {s['steps_median']:g} | {s['wall_time_s_median']:.1f} |"
        for s in result["summary"]
    )
    run_rows = "\n".join(
        f"| {r['seed']} | {r['learner']} | {r['episodes_to_solve']} | {r['total_episodes']} | {r['total_steps']} "
        f"| {r['wall_time_s']:.1f} |{' capped' if r.get('capped') else ''} |"
        for r in records
    )
    table = (
        f"# rlcore against Stable-Baselines3: cart-pole {args.task}, observation {args.observation}\n\n"
        f"commit {commit}, {result['date']}, {result['machine']}, torch {result['torch']}, "
        f"{args.jobs} run(s) at a time, "
        f"seeds {args.first_seed}-{args.first_seed + args.seeds - 1}; the trainer's success test (5/5 greedy "
        f"episodes after every 5 training episodes); at most {args.max_episodes} episodes and {args.wall_cap:g} s "
        "per SB3 run. Medians over the solved seeds.\n\n"
        "| learner | solved | capped | episodes (median) | IQR | env steps (median) | wall time s (median) |\n"
        f"|---|---|---|---|---|---|---|\n{summary_rows}\n\n"
        "| seed | learner | episodes_to_solve | total_episodes | total_steps | wall_time_s | |\n"
        f"|---|---|---|---|---|---|---|\n{run_rows}\n"
    )
    Path(f"{args.out}.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
