"""REINFORCE, Williams' likelihood-ratio policy gradient with the optimal baseline.

Seed 000 p.21-26; Peters & Schaal 2008, eq. for "episodic REINFORCE with an optimal baseline".
Each iteration, from N episodes of the Gaussian policy a ~ N(f(s; theta), sigma^2):

1. psi_n = sum_t grad log pi(a_t | s_t)   (w.r.t. theta and log sigma),  R_n the return
2. per parameter h, the variance-minimising baseline  b_h = sum_n psi_nh^2 R_n / sum_n psi_nh^2
3. g_h = 1/N sum_n psi_nh (R_n - b_h)
4. ascend along the normalised gradient: [theta, log sigma] += step_size * g / |g|.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rlcore.algos.likelihood_ratio import LikelihoodRatioConfig, LikelihoodRatioMethod


def reinforce_gradient(psi: np.ndarray, returns: np.ndarray) -> np.ndarray:
    """The REINFORCE gradient estimate with the optimal per-parameter baseline."""
    psi_squared = psi**2
    baseline = (psi_squared * returns[:, None]).sum(0) / np.maximum(psi_squared.sum(0), 1e-12)
    return (psi * (returns[:, None] - baseline)).mean(0)


@dataclass
class ReinforceConfig(LikelihoodRatioConfig):
    name: str = "reinforce"


class Reinforce(LikelihoodRatioMethod):
    def gradient(self, psi: np.ndarray, returns: np.ndarray) -> np.ndarray:
        return reinforce_gradient(psi, returns)
