"""Why LSPI did not balance rlcore's bicycle without the lean reward: two measurements behind docs/bicycle.md.

The batch here pays 0 until the fall (``lean_reward=0``). With the lean reward of Lagoudakis &
Parr's simulator, LSPI balances (``experiment=lspi_bicycle``).

    python scripts/diagnose_bicycle.py [--seeds 3] [--gammas 0.8 0.9 0.95 0.98 0.99]

1. **The horizon.** How long an uncontrolled bicycle takes to fall from upright (each action held),
   and gamma ** steps: how much a fall that far ahead weighs in a Q-value at each discount.
2. **Evaluation, not improvement.** LSTD-Q evaluates a hand-written controller that balances
   (``rlcore.envs.bicycle.steer_into_the_lean``) on the same batch LSPI learns from
   (``experiment=lspi_bicycle``'s 5000 random episodes of at most 20 steps), with the same 20
   features per action. If the greedy policy of that Q-function falls too, no number of policy
   iterations from random data can help: the features (or the data) cannot express the
   improvement step, whatever the policy being improved.

Writes ``benchmarks/bicycle_diagnosis.{json,md}`` with the commit and the machine.
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np

from rlcore.algos.lspi import lstdq, state_action_features
from rlcore.bench import count
from rlcore.envs.bicycle import ACTIONS, BicycleEnv, steer_into_the_lean
from rlcore.features import BicycleFeatures
from rlcore.provenance import ROOT, git_commit, provenance

START_SPREAD = (0.2, 1.0, 1.0, 3.0, math.pi)  # experiment=lspi_bicycle's training starts
EPISODES, EPISODE_STEPS, TEST_STEPS = 5000, 20, 6000


def random_batch(seed: int) -> tuple[np.ndarray, ...]:
    """(s, a, r, s', terminated) of the preset's random-action episodes."""
    env = BicycleEnv(task="balance", start_spread=START_SPREAD, lean_reward=0.0)
    rng = np.random.default_rng(seed)
    rows = []
    for episode in range(EPISODES):
        obs, _ = env.reset(seed=seed * EPISODES + episode)
        for _ in range(EPISODE_STEPS):
            action = int(rng.integers(len(ACTIONS)))
            next_obs, reward, terminated, _, _ = env.step(action)
            rows.append((obs, action, reward, next_obs, terminated))
            if terminated:
                break
            obs = next_obs
    return tuple(np.array(column) for column in zip(*rows, strict=True))


def steps_upright(policy, seed: int) -> int:
    """Steps ``policy`` (obs -> action) keeps the bicycle up from upright, at most TEST_STEPS."""
    env = BicycleEnv(task="balance")
    obs, _ = env.reset(seed=seed)
    for step in range(1, TEST_STEPS + 1):
        obs, _, terminated, _, _ = env.step(policy(obs))
        if terminated:
            return step
    return TEST_STEPS


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=count(), default=3)
    parser.add_argument("--gammas", type=float, nargs="+", default=[0.8, 0.9, 0.95, 0.98, 0.99])
    args = parser.parse_args()

    fall_steps = {}
    for action, (torque, displacement) in enumerate(ACTIONS):
        env, steps, terminated = BicycleEnv(), 0, False
        env.reset(seed=0)
        while not terminated:
            terminated = env.step(action)[2]
            steps += 1
        fall_steps[f"T={torque:+g}, d={displacement:+g}"] = steps
    slowest = max(fall_steps.values())

    features = BicycleFeatures()
    evaluation = {gamma: [] for gamma in args.gammas}
    for seed in range(args.seeds):
        obs, actions, rewards, next_obs, terminated = random_batch(seed)
        phi, next_phi = features(obs), features(next_obs)
        next_phi[terminated] = 0.0
        controller_actions = np.array([steer_into_the_lean(o) for o in next_obs])
        for gamma in args.gammas:
            phi_sa = state_action_features(phi, actions, len(ACTIONS))
            next_phi_sa = state_action_features(next_phi, controller_actions, len(ACTIONS))
            weights = lstdq(phi_sa, rewards, next_phi_sa, gamma, 1e-6)
            q_weights = weights.reshape(len(ACTIONS), -1).T
            evaluation[gamma].append(steps_upright(lambda o, w=q_weights: int((features(o) @ w).argmax()), 1000 + seed))
    controller_steps = [steps_upright(steer_into_the_lean, 1000 + seed) for seed in range(args.seeds)]

    result = {
        **provenance(),
        "commit": git_commit(),
        "fall_steps_uncontrolled": fall_steps,
        "discount_weight_of_the_slowest_fall": {g: g**slowest for g in args.gammas},
        "controller_steps": controller_steps,
        "greedy_of_controller_q_steps": {str(g): v for g, v in evaluation.items()},
        "seeds": args.seeds,
        "test_steps": TEST_STEPS,
    }
    out = ROOT / "benchmarks"
    (out / "bicycle_diagnosis.json").write_text(json.dumps(result, indent=2) + "\n")
    falls = "\n".join(f"| {name} | {steps} |" for name, steps in fall_steps.items())
    rows = "\n".join(f"| {g} | {g**slowest:.1e} | {', '.join(str(s) for s in evaluation[g])} |" for g in args.gammas)
    table = (
        f"# Bicycle diagnosis\n\ncommit {result['commit']}, {result['date']}, {result['machine']}\n\n"
        f"## 1. Steps until an uncontrolled bicycle falls from upright (0.01 s each)\n\n"
        f"| action held | steps |\n|---|---|\n{falls}\n\n"
        f"## 2. Greedy policy of LSTD-Q's evaluation of a controller that balances\n\n"
        f"The controller itself keeps the bicycle up for {', '.join(map(str, controller_steps))} of "
        f"{TEST_STEPS} steps (seeds 1000-{999 + args.seeds}). Its Q-function, fitted by LSTD-Q on "
        f"{EPISODES} random episodes of at most {EPISODE_STEPS} steps (seeds 0-{args.seeds - 1}) with "
        "Lagoudakis & Parr's 20 features per action; the greedy policy of that Q-function, steps upright:\n\n"
        f"| gamma | gamma^{slowest} (the slowest fall) | steps upright, one per seed |\n|---|---|---|\n{rows}\n"
    )
    (out / "bicycle_diagnosis.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
