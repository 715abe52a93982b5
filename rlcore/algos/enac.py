"""Episodic Natural Actor-Critic (Peters & Schaal 2008) and Kakade's natural policy gradient (2001).

From N episodes of the stochastic policy, with the score vectors psi_n = grad log p(episode n)
(sum_t grad log pi(a_t | s_t) for noise drawn at every step; rlcore/likelihood.py) and returns R_n:

* ``estimator=regression`` (eNAC): regress the returns on the score vectors and a constant::

      [w; J] = (Phi^T Phi)^-1 Phi^T R,    Phi_n = [psi_n^T, 1]

  w is the natural gradient (the compatible critic's weights), J estimates the return.
* ``estimator=fisher`` (NPG, ``algo=npg``): w = F^-1 g with the estimated Fisher matrix
  F = 1/N sum_n psi_n psi_n^T and g the REINFORCE gradient with the optimal baseline.

Both ascend along the normalised w: [theta, log sigma] += step_size * w / |w|.

Both explore by default with state-dependent exploration (``exploration=sde``, Rueckstiess et al.
2008): Theta_e drawn once per episode, with the episode's exact score. For the linear policy its
Fisher matrix w.r.t. W is I / sigma^2 whatever the states (the episode's weights W + Theta_e^T
are a draw from N(W, sigma^2)), so w follows the gains that raise the return most per unit of
exploration noise. With noise at every step (``gaussian``) the Fisher matrix
sum_t s_t s_t^T / sigma^2 of the cart-pole's short first episodes is ill-conditioned, and w
points to the angle gain and to negative velocity gains (benchmarks/natural_gradient_diagnosis.md):
on the balance task eNAC and NPG then fail.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rlcore.algos.likelihood_ratio import LikelihoodRatioConfig, LikelihoodRatioMethod
from rlcore.algos.reinforce import reinforce_gradient
from rlcore.errors import require

ESTIMATORS = ("regression", "fisher")


def enac_gradient(psi: np.ndarray, returns: np.ndarray) -> np.ndarray:
    design = np.hstack([psi, np.ones((len(psi), 1))])
    solution, *_ = np.linalg.lstsq(design, returns, rcond=None)
    return solution[:-1]


def fisher_natural_gradient(psi: np.ndarray, returns: np.ndarray, regularization: float = 1e-6) -> np.ndarray:
    fisher = psi.T @ psi / len(psi)
    fisher += regularization * np.trace(fisher) / len(fisher) * np.eye(len(fisher))
    return np.linalg.solve(fisher, reinforce_gradient(psi, returns))


@dataclass
class ENACConfig(LikelihoodRatioConfig):
    name: str = "enac"
    estimator: str = "regression"
    exploration: str = "sde"
    sigma0: float = 1.0

    def __post_init__(self):
        super().__post_init__()
        require(self.estimator in ESTIMATORS, "estimator", self.estimator, f"one of {list(ESTIMATORS)}")


@dataclass
class NPGConfig(ENACConfig):
    name: str = "npg"
    estimator: str = "fisher"


class ENAC(LikelihoodRatioMethod):
    def gradient(self, psi: np.ndarray, returns: np.ndarray) -> np.ndarray:
        if self.config.estimator == "regression":
            return enac_gradient(psi, returns)
        return fisher_natural_gradient(psi, returns)
