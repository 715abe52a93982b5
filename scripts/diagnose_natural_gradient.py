"""How well eNAC's and NPG's natural gradients are estimated on the cart-pole balance task.

    python scripts/diagnose_natural_gradient.py [--reference 2000] [--repeats 20] [--seed 0]

At the linear policy's start (theta = 0), for each exploration -- ``gaussian`` action noise at
every step (sigma 0.3, REINFORCE's default) and ``sde``, Theta_e drawn once per episode (sigma
1.0, eNAC's and NPG's default) -- a reference from ``--reference`` episodes with independent
start states: the vanilla gradient g, the Fisher matrix F and the natural gradient w = F^-1 g.
For ``gaussian``, g is the per-step gradient (score vectors against the reward-to-go, less a
per-time-step baseline: GPOMDP, Baxter & Bartlett 2001) and F = <sum_t grad log pi grad log pi^T>
(Kakade 2001). For ``sde`` on the linear policy the episode's score is that of its weight draw
W + Theta_e^T ~ N(W, sigma^2) (rlcore/likelihood.py): g is REINFORCE's episodic estimate and F
is exact, 1 / sigma^2 per gain and 2 per gain for log sigma (b is not explored).

Then batches of N episodes -- all from one start state, as the trainer rolls out a population,
or each from its own start state -- go to the estimators of rlcore/algos (REINFORCE, eNAC, NPG).
Reported, as means over ``--repeats`` batches: the Euclidean cosine of REINFORCE's estimate with
g, the Fisher-metric cosine  e^T F w / (|e|_F |w|_F)  of each estimate e with w (positive: a
step along e ascends J to first order), and the condition number of the batch's Fisher
estimate. Results go to benchmarks/natural_gradient_diagnosis.{json,md} with the commit and machine.
"""

from __future__ import annotations

import argparse
import json

import gymnasium as gym
import numpy as np

import rlcore.envs  # noqa: F401  (registers rlcore/CartPole-v0)
from rlcore.algos.enac import enac_gradient
from rlcore.algos.npg import fisher_natural_gradient
from rlcore.algos.reinforce import reinforce_gradient
from rlcore.bench import count
from rlcore.likelihood import score_vectors
from rlcore.provenance import ROOT, provenance
from rlcore.rollout import Exploration, PolicyLayout, RolloutTask, run_task

LAYOUT = PolicyLayout(obs_dim=4, action_dim=1)
SIGMAS = {"gaussian": 0.3, "sde": 1.0}
BATCH_SIZES = (10, 40, 200)
COLUMNS = ("reinforce_cos_g", "enac_fisher_cos_w", "npg_fisher_cos_w", "log10_fisher_condition")
EXPLORED = np.array([True, True, True, True, False, True])  # sde: every parameter but the bias b


def rollout(env, rng, kind, theta, sigma, count, start_seed=None):
    episodes = []
    for _ in range(count):
        env_seed = int(rng.integers(2**31)) if start_seed is None else start_seed
        exploration = Exploration(kind, (sigma,), int(rng.integers(2**31)))
        task = RolloutTask(theta=theta, exploration=exploration, record=True, env_seed=env_seed)
        episodes.append(run_task(env, LAYOUT, task))
    return episodes


def step_scores(episode, theta, sigma):
    """grad_[theta, log sigma] log pi(a_t | s_t) per step, closed form for a = w s + b + sigma eps."""
    features = np.hstack([episode.observations, np.ones((episode.length, 1))])
    noise = (episode.actions[:, 0] - features @ theta) / sigma
    return np.hstack([features * (noise / sigma)[:, None], (noise**2 - 1)[:, None]])


def gaussian_reference(episodes, theta, sigma):
    """GPOMDP's g with a per-time-step baseline, Kakade's F, and w = F^-1 g."""
    horizon = max(e.length for e in episodes)
    rewards_to_go = np.zeros((len(episodes), horizon))
    for i, episode in enumerate(episodes):
        rewards_to_go[i, : episode.length] = np.cumsum(episode.rewards[::-1])[::-1]
    advantages = rewards_to_go - rewards_to_go.mean(0)
    gradient, fisher = 0.0, 0.0
    for i, episode in enumerate(episodes):
        scores = step_scores(episode, theta, sigma)
        gradient = gradient + scores.T @ advantages[i, : episode.length]
        fisher = fisher + scores.T @ scores
    gradient, fisher = gradient / len(episodes), fisher / len(episodes)
    return gradient, fisher, np.linalg.solve(fisher, gradient)


def sde_reference(psi, returns, sigma):
    """REINFORCE's g, the exact Fisher matrix of the weight draw N(W, sigma^2), and w = F^+ g."""
    gradient = reinforce_gradient(psi, returns)
    fisher = np.diag([1 / sigma**2] * LAYOUT.obs_dim + [0.0] + [2.0 * LAYOUT.obs_dim])
    return gradient, fisher, np.linalg.pinv(fisher) @ gradient


def batch_fisher_condition(kind, batch, psi, theta, sigma):
    if kind == "gaussian":
        fisher = sum(step_scores(e, theta, sigma).T @ step_scores(e, theta, sigma) for e in batch)
    else:
        fisher = psi[:, EXPLORED].T @ psi[:, EXPLORED]
    return float(np.log10(np.linalg.cond(fisher)))


def fisher_cosine(estimate, natural_gradient, fisher):
    inner = estimate @ fisher @ natural_gradient
    return float(inner / np.sqrt((estimate @ fisher @ estimate) * (natural_gradient @ fisher @ natural_gradient)))


def cosine(a, b):
    return float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)))


def diagnose(kind: str, env, rng, args) -> dict:
    theta, sigma = np.zeros(LAYOUT.size), SIGMAS[kind]
    episodes = rollout(env, rng, kind, theta, sigma, args.reference)
    psi = score_vectors(LAYOUT, theta, np.log([sigma]), episodes, kind)
    returns = np.array([e.episode_return for e in episodes])
    if kind == "gaussian":
        np.testing.assert_allclose(psi, [step_scores(e, theta, sigma).sum(0) for e in episodes], rtol=1e-6, atol=1e-6)
        gradient, fisher, natural_gradient = gaussian_reference(episodes, theta, sigma)
    else:
        gradient, fisher, natural_gradient = sde_reference(psi, returns, sigma)

    rows = []
    for starts in ("common", "independent"):
        for size in BATCH_SIZES:
            measures = []
            for _ in range(args.repeats):
                start_seed = int(rng.integers(2**31)) if starts == "common" else None
                batch = rollout(env, rng, kind, theta, sigma, size, start_seed)
                psi = score_vectors(LAYOUT, theta, np.log([sigma]), batch, kind)
                returns = np.array([e.episode_return for e in batch])
                measures.append(
                    [
                        cosine(reinforce_gradient(psi, returns), gradient),
                        fisher_cosine(enac_gradient(psi, returns), natural_gradient, fisher),
                        fisher_cosine(fisher_natural_gradient(psi, returns), natural_gradient, fisher),
                        batch_fisher_condition(kind, batch, psi, theta, sigma),
                    ]
                )
            means = np.mean(measures, axis=0)
            rows.append(
                {
                    "starts": starts,
                    "population": size,
                    **dict(zip(COLUMNS, means.round(3).tolist(), strict=True)),
                    "repeats": args.repeats,
                }
            )
            print(kind, rows[-1], flush=True)
    return {
        "theta": theta.tolist(),
        "sigma": sigma,
        "reference_episodes": args.reference,
        "reference_mean_return": float(np.mean([e.episode_return for e in episodes])),
        "vanilla_gradient": gradient.round(4).tolist(),
        "natural_gradient": natural_gradient.round(4).tolist(),
        "cosine_natural_vanilla": cosine(natural_gradient, gradient),
        "fisher_eigenvalues": np.linalg.eigvalsh(fisher).round(4).tolist(),
        "batches": rows,
    }


def section(kind: str, result: dict) -> str:
    names = ["w_x", "w_angle", "w_x_dot", "w_angle_dot", "b", "log sigma"]
    table = "\n".join(
        f"| {r['starts']} | {r['population']} | {r['reinforce_cos_g']:.2f} | {r['enac_fisher_cos_w']:.2f} "
        f"| {r['npg_fisher_cos_w']:.2f} | {r['log10_fisher_condition']:.1f} |"
        for r in result["batches"]
    )
    return (
        f"## exploration={kind}, sigma = {result['sigma']}\n\n"
        f"Reference from {result['reference_episodes']} episodes "
        f"(mean return {result['reference_mean_return']:.1f}):\n\n"
        f"| | {' | '.join(names)} |\n|---|{'---|' * len(names)}\n"
        f"| vanilla g | {' | '.join(f'{v:.3g}' for v in result['vanilla_gradient'])} |\n"
        f"| natural w = F^-1 g | {' | '.join(f'{v:.3g}' for v in result['natural_gradient'])} |\n\n"
        f"cos(w, g) = {result['cosine_natural_vanilla']:.2f}; eigenvalues of F: "
        f"{', '.join(f'{v:.3g}' for v in result['fisher_eigenvalues'])}\n\n"
        f"Means over {result['batches'][0]['repeats']} batches:\n\n"
        "| start states | population | REINFORCE cos(e, g) | eNAC Fisher-cos(e, w) | NPG Fisher-cos(e, w) "
        "| log10 cond(batch F) |\n|---|---|---|---|---|---|\n"
        f"{table}\n"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", type=count(), default=2000)
    parser.add_argument("--repeats", type=count(), default=20)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    env, rng = gym.make("rlcore/CartPole-v0"), np.random.default_rng(args.seed)
    results = {kind: diagnose(kind, env, rng, args) for kind in SIGMAS}
    result = {**provenance(), "explorations": results}
    out = ROOT / "benchmarks"
    (out / "natural_gradient_diagnosis.json").write_text(json.dumps(result, indent=2) + "\n")
    text = (
        "# Natural-gradient estimates on the cart-pole balance task (theta = 0)\n\n"
        f"commit {result['commit']}, {result['date']}, {result['machine']}\n\n"
        + "\n".join(section(kind, results[kind]) for kind in SIGMAS)
    )
    (out / "natural_gradient_diagnosis.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
