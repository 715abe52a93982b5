"""Gaussian radial basis features on a grid of centres, shared by LSPI and the RBF actor-critic,
and Lagoudakis & Parr's 20 polynomial features of the bicycle (:class:`BicycleFeatures`).

Seed 002, "Function approximation" (p.55): V(s) = sum_j w_j phi_j(s) with user-chosen basis
functions, e.g. RBFs. Dimension i has ``centres[i]`` centres evenly spaced from ``low[i]`` to
``high[i]`` (one centre: the middle of the range); the grid is their product, row-major. For a
state s, feature j is::

    phi_j(s) = exp( -1/2 * sum_i ((s_i - c_ji) / width_i)^2 )

``width_i`` defaults to the spacing of the centres in dimension i (the whole range for one
centre). With ``normalised`` the features are divided by their sum (a smooth interpolation that
never vanishes far from the grid); with ``constant`` a feature that is always 1 is appended; with
``linear`` the state itself, scaled to [-1, 1] over the grid's range, (2 s_i - low_i - high_i) /
(high_i - low_i), is appended too: a linear function of the state, which the local Gaussians of
a coarse grid can represent only roughly.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rlcore.errors import require


@dataclass
class RBFConfig:
    """The feature grid, as config keys of the algorithms that use it."""

    centres: list[int] = field(default_factory=lambda: [3, 3, 3, 3])
    low: list[float] = field(default_factory=lambda: [-2.4, -0.21, -2.0, -3.0])
    high: list[float] = field(default_factory=lambda: [2.4, 0.21, 2.0, 3.0])
    widths: list[float] = field(default_factory=list)
    normalised: bool = True
    constant: bool = False
    linear: bool = False

    def __post_init__(self):
        check_grid(self.centres, self.low, self.high, self.widths)


def check_grid(centres, low, high, widths) -> None:
    """Raise :class:`~rlcore.errors.ConfigError` for a grid with no centres or bad ranges and widths."""
    centres = list(centres)
    require(
        bool(centres) and all(int(n) >= 1 for n in centres),
        "centres",
        centres,
        "at least 1 centre per state dimension (a grid with no centres has no features)",
    )
    for key, values in (("low", low), ("high", high)):
        require(len(values) == len(centres), key, list(values), f"one value per entry of centres ({len(centres)})")
    require(all(lo < hi for lo, hi in zip(low, high, strict=True)), "high", list(high), "high > low in every dimension")
    require(
        len(widths) in (0, len(centres)),
        "widths",
        list(widths),
        f"empty (the spacing of the centres) or one value per entry of centres ({len(centres)})",
    )
    require(all(w > 0 for w in widths), "widths", list(widths), "widths > 0")


class RBFFeatures:
    """phi(s) for one state of shape (d,) or a batch of shape (n, d); see the module docstring."""

    def __init__(
        self, centres, low, high, widths=(), normalised: bool = True, constant: bool = False, linear: bool = False
    ):
        check_grid(centres, low, high, widths)
        low, high = np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)
        axes = [
            np.linspace(lo, hi, n) if n > 1 else np.array([(lo + hi) / 2])
            for lo, hi, n in zip(low, high, centres, strict=True)
        ]
        self.centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(axes))
        spacing = [(hi - lo) / max(n - 1, 1) for lo, hi, n in zip(low, high, centres, strict=True)]
        self.widths = np.asarray(widths if len(widths) else spacing, dtype=np.float64)
        self.middle, self.half_range = (low + high) / 2, (high - low) / 2
        self.normalised, self.constant, self.linear = normalised, constant, linear
        self.size = len(self.centres) + int(constant) + len(axes) * int(linear)

    @classmethod
    def from_config(cls, config: RBFConfig, obs_dim: int) -> RBFFeatures:
        """The features an algorithm's RBF settings describe, for observations of ``obs_dim`` values."""
        require(
            len(config.centres) == obs_dim,
            "algo.centres",
            list(config.centres),
            f"one centre count per observation dimension ({obs_dim})",
        )
        return cls(
            config.centres, config.low, config.high, config.widths, config.normalised, config.constant, config.linear
        )

    def __call__(self, states: np.ndarray) -> np.ndarray:
        states = np.asarray(states, dtype=np.float64)
        scaled = (states[..., None, :] - self.centres) / self.widths
        log_phi = -0.5 * np.sum(scaled * scaled, axis=-1)
        if self.normalised:  # shifted by the largest exponent: no 0 / 0 far from every centre
            phi = np.exp(log_phi - log_phi.max(axis=-1, keepdims=True))
            phi = phi / phi.sum(axis=-1, keepdims=True)
        else:
            phi = np.exp(log_phi)
        if self.constant:
            phi = np.concatenate([phi, np.ones(phi.shape[:-1] + (1,))], axis=-1)
        if self.linear:
            phi = np.concatenate([phi, (states - self.middle) / self.half_range], axis=-1)
        return phi


class BicycleFeatures:
    """Lagoudakis & Parr's (2003, section 9.3) 20 basis functions of the bicycle's state::

        1, w, w', w^2, w'^2, w w', t, t', t^2, t'^2, t t', w t, w t^2, w^2 t,
        p, p^2, p t, q, q^2, q t

    with w = omega (lean), w' = omega_dot, t = theta (handlebar), t' = theta_dot, p = psi (angle to
    the goal) and q = sign(psi) pi - psi; omega_ddot is not used. Observations are
    rlcore/Bicycle-v0's ``[theta, theta_dot, omega, omega_dot, omega_ddot, psi]``.
    """

    size = 20
    obs_dim = 6

    def __call__(self, states: np.ndarray) -> np.ndarray:
        states = np.asarray(states, dtype=np.float64)
        t, t_dot, w, w_dot, psi = (states[..., i] for i in (0, 1, 2, 3, 5))
        q = np.sign(psi) * np.pi - psi
        terms = [
            np.ones_like(w),
            w,
            w_dot,
            w**2,
            w_dot**2,
            w * w_dot,
            t,
            t_dot,
            t**2,
            t_dot**2,
            t * t_dot,
            w * t,
            w * t**2,
            w**2 * t,
            psi,
            psi**2,
            psi * t,
            q,
            q**2,
            q * t,
        ]
        # one state: np.array of the 20 numbers, twice as fast as np.stack (a ride is 72000 of them)
        return np.stack(terms, axis=-1) if states.ndim > 1 else np.array(terms)
