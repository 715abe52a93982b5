"""Episodic Natural Actor-Critic (Peters & Schaal 2008).

From N episodes of the stochastic policy, with the score vectors psi_n = grad log p(episode n)
(sum_t grad log pi(a_t | s_t) for noise drawn at every step; rlcore/likelihood.py) and returns R_n,
regress the returns on the score vectors and a constant::

    [w; J] = (Phi^T Phi)^-1 Phi^T R,    Phi_n = [psi_n^T, 1]

w is the natural gradient (the compatible critic's weights), J estimates the return. The step
follows the normalised w: [theta, log sigma] += step_size * w / |w|.

It explores by default with state-dependent exploration (``exploration=sde``, Rueckstiess et al.
2008): Theta_e drawn once per episode, with the episode's exact score. For the linear policy its
Fisher matrix w.r.t. W is I / sigma^2 whatever the states (the episode's weights W + Theta_e^T
are a draw from N(W, sigma^2)), so w follows the gains that raise the return most per unit of
exploration noise. With noise at every step (``gaussian``) the Fisher matrix
sum_t s_t s_t^T / sigma^2 of the cart-pole's short first episodes is ill-conditioned, and w
points to the angle gain and to negative velocity gains (benchmarks/natural_gradient_diagnosis.md):
on the balance task eNAC then fails (and NPG, rlcore/algos/npg.py, with it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rlcore.algos.likelihood_ratio import LikelihoodRatioMethod, NaturalGradientConfig


def enac_gradient(psi: np.ndarray, returns: np.ndarray) -> np.ndarray:
    design = np.hstack([psi, np.ones((len(psi), 1))])
    solution, *_ = np.linalg.lstsq(design, returns, rcond=None)
    return solution[:-1]


@dataclass
class ENACConfig(NaturalGradientConfig):
    name: str = "enac"


class ENAC(LikelihoodRatioMethod):
    square_matrix = True  # the Fisher matrix

    def gradient(self, psi: np.ndarray, returns: np.ndarray) -> np.ndarray:
        return enac_gradient(psi, returns)
