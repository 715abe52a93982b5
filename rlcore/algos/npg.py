"""Kakade's natural policy gradient (2001) with an estimated Fisher matrix.

From N episodes of the stochastic policy, with the score vectors psi_n = grad log p(episode n)
(rlcore/likelihood.py) and returns R_n::

    F = 1/N sum_n psi_n psi_n^T,    w = F^-1 g

with g the REINFORCE gradient with the optimal baseline (rlcore/algos/reinforce.py) and F
regularised by 1e-6 of its mean eigenvalue. The step follows the normalised w:
[theta, log sigma] += step_size * w / |w|. Like eNAC (rlcore/algos/enac.py), whose regression
estimates the same w, it explores by default with state-dependent exploration.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rlcore.algos.likelihood_ratio import LikelihoodRatioMethod, NaturalGradientConfig
from rlcore.algos.reinforce import reinforce_gradient


def fisher_natural_gradient(psi: np.ndarray, returns: np.ndarray, regularization: float = 1e-6) -> np.ndarray:
    fisher = psi.T @ psi / len(psi)
    fisher += regularization * np.trace(fisher) / len(fisher) * np.eye(len(fisher))
    return np.linalg.solve(fisher, reinforce_gradient(psi, returns))


@dataclass
class NPGConfig(NaturalGradientConfig):
    name: str = "npg"


class NPG(LikelihoodRatioMethod):
    square_matrix = True  # the Fisher matrix

    def gradient(self, psi: np.ndarray, returns: np.ndarray) -> np.ndarray:
        return fisher_natural_gradient(psi, returns)
