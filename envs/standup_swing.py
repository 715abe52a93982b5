"""Scripted servo swings for the stand-up leg: what a sequence of joint targets can do.

The tests use them to show that the leg can stand up with momentum and not without it;
``scripts/standup_swings.py`` uses them to measure how many start states a swing stands up from.
The servo is the hierarchical learner's (rlcore/algos/hierarchical.py) without its learned term:
u = clip(10 (q_ref - q) - d q_dot, -1, 1) on (hip, knee), the reference moving to each target
in ``ramp`` steps; the damping d is the learner's default, 0.3, unless given.
"""

from __future__ import annotations

from collections.abc import Sequence

import gymnasium as gym
import numpy as np

SERVO_GAIN, SERVO_DAMPING = 10.0, 0.3
JOINTS, JOINT_VELOCITIES, THETA_M = slice(1, 3), slice(4, 6), 6  # observation indices
# (hip, knee) targets found by search: kick the knee straight with the hip flexed (rolling back
# on the seat), fold the knee (rolling forward onto the foot), rise; then hold (0, 0) upright
SWING = [(3.0, 0.0), (3.0, -2.6), (3.0, -2.6), (3.0, -1.6), (2.6, -1.0), (1.6, -0.5)]


def servo_action(obs: np.ndarray, reference, damping: float = SERVO_DAMPING) -> np.ndarray:
    """A stiff joint servo towards the (hip, knee) reference, saturating at the torque limits."""
    torque = SERVO_GAIN * (np.asarray(reference) - obs[JOINTS]) - damping * obs[JOINT_VELOCITIES]
    return np.clip(torque, -1, 1).astype(np.float32)


def ramped_servo_sequence(
    env: gym.Env, targets: Sequence, steps: int = 8, ramp: int = 4, damping: float = SERVO_DAMPING
) -> tuple[int, bool, dict]:
    """Each target held for ``steps`` steps, the servo's reference moving to it in ``ramp`` steps.

    Returns (steps run, terminated, the last step's info).
    """
    obs = env.unwrapped._observation()
    steps_done, info = 0, {}
    for target in targets:
        start = obs[JOINTS].copy()
        for k in range(1, steps + 1):
            reference = start + min(1.0, k / ramp) * (np.asarray(target) - start)
            obs, _, terminated, truncated, info = env.step(servo_action(obs, reference, damping))
            steps_done += 1
            if terminated or truncated:
                return steps_done, terminated, info
    return steps_done, False, info
