"""Seconds per NFQ / NFQCA update against the number of transitions stored, capped and uncapped.

    python scripts/bench_fit.py [--sizes 1000,3000,10000,30000,100000,300000] [--uncapped-up-to 100000]
    python scripts/bench_fit.py --presets nfq_cartpole --sizes 1000,3000,10000,30000 --name fit_cost_balance

Fills each learner's buffer with random-action transitions of its preset's env (the swing-up for
``experiment=nfqca_swingup`` and ``experiment=nfq_swingup``, the default presets; the balance task
for ``experiment=nfq_cartpole``), then times one ``update()`` at each size: with the preset's
``fit_transitions`` (0: every transition; N: a fresh sample of N per update) and with
``fit_transitions=0`` (every transition, as Riedmiller's NFQ fits; only up to ``--uncapped-up-to``,
since its cost grows with the data). The same update runs on the same data from the same weights
in both rows. Writes ``benchmarks/<name>.{json,md}`` and ``benchmarks/<name>.png`` (``--name``,
default ``fit_cost``).
"""

from __future__ import annotations

import argparse
import copy
import json
import time

import gymnasium as gym
import numpy as np
import torch
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

import rlcore.envs  # noqa: F401  (registers rlcore/CartPole-v0)
from rlcore.bench import count
from rlcore.config import register_schemas, validate
from rlcore.provenance import ROOT, provenance
from rlcore.run import build

SWING_UP_PRESETS = "nfqca_swingup,nfq_swingup"


def preset_learner(preset: str, fit_transitions: int | None = None):
    """The env and learner of ``experiment=<preset>`` (optionally with another ``fit_transitions``)."""
    overrides = [f"experiment={preset}"]
    if fit_transitions is not None:
        overrides.append(f"algo.fit_transitions={fit_transitions}")
    cfg = compose("train", overrides=overrides)
    experiment = validate(cfg)
    env, _, algo = build(experiment)
    return env, algo, OmegaConf.to_container(cfg.algo)


def fill(algo, env: gym.Env, size: int, rng: np.random.Generator) -> None:
    """Add random-action transitions until the buffer holds ``size``."""
    obs, _ = env.reset(seed=int(rng.integers(2**31)))
    while algo.buffer.size < size:
        action = env.action_space.sample()
        next_obs, reward, terminated, truncated, _ = env.step(action)
        algo.observe(obs, action, reward, next_obs, terminated)
        obs = next_obs if not (terminated or truncated) else env.reset()[0]


def time_update(algo) -> float:
    start = time.perf_counter()
    algo.update()
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1000,3000,10000,30000,100000,300000")
    parser.add_argument("--uncapped-up-to", type=count(0), default=100_000)
    parser.add_argument("--presets", default=SWING_UP_PRESETS, help="experiment presets, comma-separated")
    parser.add_argument("--name", default="fit_cost", help="the results' file name in benchmarks/")
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    presets = args.presets.split(",")
    torch.set_num_threads(1)
    register_schemas()
    rows = []
    with initialize_config_dir(config_dir=str(ROOT / "configs"), version_base=None):
        for preset in presets:
            env, capped, algo_cfg = preset_learner(preset)
            _, uncapped, _ = preset_learner(preset, fit_transitions=0)
            rng = np.random.default_rng(0)
            env.action_space.seed(0)
            fill(uncapped, env, sizes[0], rng)
            uncapped.update()  # warm-up: torch's first calls are slow
            for size in sizes:
                fill(capped, env, size, rng)
                uncapped.load_state_dict(copy.deepcopy(capped.state_dict()))
                row = {"preset": preset, "transitions": size, "fit_transitions": algo_cfg["fit_transitions"]}
                row["capped_s"] = time_update(capped)
                row["uncapped_s"] = time_update(uncapped) if size <= args.uncapped_up_to else None
                rows.append(row)
                uncapped_text = f"{row['uncapped_s']:.2f} s" if row["uncapped_s"] is not None else "-"
                print(f"{preset} {size:7d}: the preset {row['capped_s']:.2f} s, all {uncapped_text}", flush=True)

    result = {**provenance(), "rows": rows}
    out = ROOT / "benchmarks"
    (out / f"{args.name}.json").write_text(json.dumps(result, indent=2) + "\n")
    table_rows = "\n".join(
        f"| {r['preset']} | {r['transitions']} | {r['fit_transitions']} | {r['capped_s']:.2f} | "
        + (f"{r['uncapped_s']:.2f}" if r["uncapped_s"] is not None else "-")
        + " |"
        for r in rows
    )
    (out / f"{args.name}.md").write_text(
        "# Seconds per update against transitions stored\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}, torch {result['torch']}, one thread\n\n"
        "One `update()` of each preset on random-action transitions of its env: with the preset's "
        "`fit_transitions` (0: every transition; N: a fresh sample of N per update) and with every "
        "transition (`fit_transitions=0`).\n\n"
        "| preset | transitions | preset's fit_transitions | s per update, the preset "
        "| s per update, all transitions |\n"
        f"|---|---|---|---|---|\n{table_rows}\n\n![seconds per update]({args.name}.png)\n"
    )
    plot(rows, presets, out / f"{args.name}.png")


def plot(rows: list[dict], presets: list[str], path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(6, 4))
    for preset in presets:
        mine = [r for r in rows if r["preset"] == preset]
        axes.plot([r["transitions"] for r in mine], [r["capped_s"] for r in mine], "o-", label=f"{preset}, the preset")
        full = [r for r in mine if r["uncapped_s"] is not None]
        axes.plot([r["transitions"] for r in full], [r["uncapped_s"] for r in full], "s--", label=f"{preset}, all")
    axes.set(xscale="log", yscale="log", xlabel="transitions stored", ylabel="seconds per update")
    axes.legend()
    axes.grid(True, which="both", alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, dpi=100)


if __name__ == "__main__":
    main()
