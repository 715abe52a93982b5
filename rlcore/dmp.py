"""Dynamic motor primitives (Ijspeert et al. 2013; Kober & Peters 2011), an open-loop policy kind.

One DMP per joint, in the form Kober & Peters use for ball-in-a-cup (seed 002 p.80): a
canonical system shared by the joints drives a forcing term made of ``basis_functions``
normalised Gaussians, which shapes a critically damped spring towards the goal g::

    tau x'  = -alpha_x x                                  x(0) = 1         (phase)
    tau^2 y'' = alpha_z (beta_z (g - y) - tau y') + f(x)  y(0) = y0, y'(0) = 0
    f(x)    = sum_i psi_i(x) w_i / sum_i psi_i(x) * x,    psi_i(x) = exp(-h_i (x - c_i)^2)

with alpha_z = 25, beta_z = alpha_z / 4 and alpha_x = 2, centres c_i spaced evenly in
time over the movement's duration tau. The policy's parameters are the weights w (joints x
basis functions, flattened row by row); its action at control step k is the acceleration y''_k.
The state advances under that acceleration held for one step, exactly as the ball-in-cup
tracking controller integrates it, so the arm's reference trajectory is the DMP's y.

``imitate`` fits w by least squares to a demonstrated trajectory.
The accelerations are affine in w, so ``action_jacobian`` gives the Gaussian policy's mean
and its derivative for likelihood-ratio methods.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from rlcore.envs import ball_in_cup

# Demonstrations to imitate, by name: each returns (dt, joint angles every dt from start to goal).
DEMONSTRATIONS = {
    "ball_in_cup": lambda: (ball_in_cup.CONTROL_PERIOD, ball_in_cup.demonstration()),
    "ball_in_cup_far": lambda: (
        ball_in_cup.CONTROL_PERIOD,
        ball_in_cup.demonstration(ball_in_cup.FAR_DEMONSTRATION_SCALE),
    ),
}
DEMONSTRATION_ENVS = {"ball_in_cup": "ball_in_cup", "ball_in_cup_far": "ball_in_cup"}  # the env each is for

ALPHA_Z = 25.0
BETA_Z = ALPHA_Z / 4
ALPHA_X = 2.0  # the phase is still 0.14 at the end of the movement: late weights stay moderate


@dataclass(frozen=True)
class DynamicMotorPrimitives:
    """DMPs for ``len(start)`` joints, from ``start`` to ``goal`` over ``duration`` s, stepped every ``dt`` s."""

    basis_functions: int
    duration: float
    dt: float
    start: tuple[float, ...]
    goal: tuple[float, ...]

    @property
    def dofs(self) -> int:
        return len(self.start)

    @cached_property
    def centres(self) -> np.ndarray:
        return np.exp(-ALPHA_X * np.linspace(0, 1, self.basis_functions))

    @cached_property
    def widths(self) -> np.ndarray:
        """h_i = 1 / (c_{i+1} - c_i)^2: neighbouring Gaussians cross at about 0.6 of their peak."""
        gaps = np.abs(np.diff(self.centres))
        return 1.0 / np.append(gaps, gaps[-1]) ** 2

    def phase_at(self, step):
        """x_k = exp(-alpha_x k dt / tau) at control step k (an int or an array of them)."""
        return np.exp(-ALPHA_X * self.dt * np.asarray(step) / self.duration)

    def features(self, phase):
        """phi_i(x) = psi_i(x) x / sum_j psi_j(x) (along the last axis); the forcing term is f = phi^T w."""
        phase = np.asarray(phase)[..., None]
        psi = np.exp(-self.widths * (phase - self.centres) ** 2)
        return psi * phase / psi.sum(axis=-1, keepdims=True)

    def step_features(self, steps: int) -> np.ndarray:
        """phi(x_k) for k = 0..steps-1, shape (steps, basis_functions)."""
        return self.features(self.phase_at(np.arange(steps)))

    def accelerations(self, theta: np.ndarray, steps: int) -> np.ndarray:
        """y''_k for k = 0..steps-1, shape (steps, dofs); ``theta`` may carry extra trailing columns."""
        return np.array(list(itertools.islice(self._acceleration_sequence(theta), steps)))

    def _acceleration_sequence(self, theta: np.ndarray):
        """Yields y''_0, y''_1, ... and advances y, y' under each for dt (the transformation system)."""
        theta = np.asarray(theta, dtype=np.float64)
        weights = theta.reshape(self.dofs, self.basis_functions, *theta.shape[1:])
        start = np.asarray(self.start).reshape(-1, *[1] * (theta.ndim - 1))
        goal = np.asarray(self.goal).reshape(start.shape)
        shape = (self.dofs, *theta.shape[1:])
        position, velocity = np.broadcast_to(start, shape).copy(), np.zeros(shape)
        tau, dt = self.duration, self.dt
        for k in itertools.count():
            features = self.features(self.phase_at(k))
            forcing = np.einsum("i,di...->d...", features, weights)
            acceleration = (ALPHA_Z * (BETA_Z * (goal - position) - tau * velocity) + forcing) / tau**2
            yield acceleration
            position = position + velocity * dt + 0.5 * acceleration * dt * dt
            velocity = velocity + acceleration * dt

    def action_jacobian(self, steps: int) -> tuple[np.ndarray, np.ndarray]:
        """(offset, jacobian): y''_k(theta) = offset[k] + jacobian[k] @ theta, shapes (steps, dofs[, size])."""
        size = self.dofs * self.basis_functions
        offset = self.accelerations(np.zeros(size), steps)
        unit_responses = self.accelerations(np.eye(size), steps)
        return offset, unit_responses - offset[:, :, None]

    def positions(self, accelerations: np.ndarray) -> np.ndarray:
        """y_k for k = 0..len-1 under ``accelerations`` (as from ``accelerations``), each held for dt."""
        position = np.broadcast_to(
            np.asarray(self.start).reshape(-1, *[1] * (accelerations.ndim - 2)), accelerations.shape[1:]
        ).copy()
        velocity = np.zeros_like(position)
        result = np.empty_like(accelerations)
        for k, acceleration in enumerate(accelerations):
            result[k] = position
            position = position + velocity * self.dt + 0.5 * acceleration * self.dt**2
            velocity = velocity + acceleration * self.dt
        return result

    def imitate(self, trajectory: np.ndarray) -> np.ndarray:
        """The weights whose DMP passes closest to ``trajectory`` (joint angles every dt, shape (K, dofs)).

        The positions y_k are affine in the weights, y_k(theta) = y_k(0) + P_k theta, so the fit is
        one linear least-squares regression of the demonstrated angles on P (over all k and joints).
        """
        steps = len(trajectory)
        offset, jacobian = self.action_jacobian(steps)
        start_only = self.positions(offset)
        with_unit_weights = self.positions(offset[:, :, None] + jacobian)
        design = (with_unit_weights - start_only[:, :, None]).reshape(steps * self.dofs, -1)
        target = (trajectory - start_only).reshape(-1)
        weights, *_ = np.linalg.lstsq(design, target, rcond=None)
        return weights

    def controller(self, theta: np.ndarray):
        """The open-loop policy: each call returns the next step's accelerations (the observation is unused)."""
        sequence = self._acceleration_sequence(theta)
        return lambda observation: next(sequence)


@dataclass(frozen=True)
class DMPLayout:
    """The flat parameters of a DMP policy (``algo.policy=dmp``), and its imitation-fitted start."""

    obs_dim: int
    dmp: DynamicMotorPrimitives
    imitation: tuple[float, ...]

    @property
    def action_dim(self) -> int:
        return self.dmp.dofs

    @property
    def size(self) -> int:
        return self.dmp.dofs * self.dmp.basis_functions

    def policy(self, theta: np.ndarray):
        return self.dmp.controller(theta)
