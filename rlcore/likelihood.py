"""Log-likelihood gradients of Gaussian policies, for the likelihood-ratio methods (REINFORCE, eNAC).

The policy is a ~ N(f(s; theta), diag(var(s))) with a learnable sigma per action dimension:
  * ``gaussian`` exploration: var(s) = sigma^2
  * ``sde`` (state-dependent exploration, Rueckstiess et al. 2008): a = f(s; theta) + Theta_e^T s with
    Theta_e ~ N(0, sigma^2) per episode, so that at each step a ~ N(f(s; theta), sigma^2 |s|^2).

For an episode, its *score vector* psi = grad log p(episode), taken with respect to theta and to
log sigma, is what REINFORCE and eNAC build their estimates from. With noise drawn at every step
(``gaussian``) it is psi = sum_t grad log pi(a_t | s_t) (seed 000 p.22-23).

SDE's noise is drawn once per episode, so the steps' noises are not independent. For a linear
policy a = W s + b the episode depends on W and Theta_e only through W' = W + Theta_e^T ~ N(W, sigma^2)
(Rueckstiess et al. 2010: SDE on a linear controller explores in parameter space), and the exact
score is that of this draw::

    psi_W = Theta_e^T / sigma^2,   psi_b = 0 (b is not explored),   psi_log sigma = sum_i (Theta_e,i^2 / sigma^2 - 1)

For an MLP policy no such density exists; its SDE score is the per-step form of Rueckstiess et
al. (2008), a_t ~ N(f(s_t; theta), sigma^2 |s_t|^2) summed over the steps as if they were independent.

A linear policy with ``gaussian`` noise has its score in closed form too: with the residuals
r_t = a_t - W s_t - b, psi_W = sum_t r_t s_t^T / sigma^2, psi_b = sum_t r_t / sigma^2 and
psi_log sigma = sum_t (r_t^2 / sigma^2 - 1); autograd gives the same to rounding, at about 20
times the cost for an episode of a few dozen steps. Other policies go through autograd.
"""

from __future__ import annotations

import math

import numpy as np
import torch
from torch import nn

from rlcore.dmp import DMPLayout
from rlcore.episode import Episode
from rlcore.networks import mlp
from rlcore.rollout import PolicyLayout


class DMPMean(nn.Module):
    """A DMP policy's mean actions over an episode, y''_k = offset_k + J_k theta (rlcore/dmp.py)."""

    def __init__(self, layout: DMPLayout):
        super().__init__()
        self.dmp = layout.dmp
        self.theta = nn.Parameter(torch.zeros(layout.size))
        self._affine_maps: dict[int, tuple[torch.Tensor, torch.Tensor]] = {}

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        """Row k for step k of an episode: the policy is open-loop, the observations give its length."""
        steps = len(observations)
        if steps not in self._affine_maps:
            offset, jacobian = self.dmp.action_jacobian(steps)
            self._affine_maps[steps] = (torch.as_tensor(offset), torch.as_tensor(jacobian))
        offset, jacobian = self._affine_maps[steps]
        return offset + jacobian @ self.theta


def policy_module(layout: PolicyLayout | DMPLayout) -> nn.Module:
    """The torch module whose ``parameters_to_vector`` layout is the flat theta of ``layout``."""
    if isinstance(layout, DMPLayout):
        return DMPMean(layout)
    return mlp(layout.obs_dim, list(layout.hidden), layout.action_dim, "tanh")


def step_variances(observations: torch.Tensor, sigma: torch.Tensor, exploration: str) -> torch.Tensor:
    variance = sigma.pow(2).expand(len(observations), -1)
    if exploration == "sde":
        variance = variance * observations.pow(2).sum(dim=1, keepdim=True)
    return variance.clamp_min(1e-12)


def linear_sde_score_vectors(log_sigma: np.ndarray, episodes: list[Episode]) -> np.ndarray:
    """psi_n = grad_[W, b, log sigma] log N(W + Theta_e^T; W, sigma^2), one row per episode."""
    sigma = np.exp(log_sigma)
    rows = []
    for episode in episodes:
        weight_noise = episode.exploration_matrix.T  # (action_dim, obs_dim), as W
        score_weight = weight_noise / sigma[:, None] ** 2
        score_log_sigma = (score_weight * weight_noise - 1).sum(axis=1)
        rows.append(np.concatenate([score_weight.reshape(-1), np.zeros(len(sigma)), score_log_sigma]))
    return np.asarray(rows)


def linear_gaussian_score_vectors(
    layout: PolicyLayout, theta: np.ndarray, log_sigma: np.ndarray, episodes: list[Episode]
) -> np.ndarray:
    """psi_n = grad_[W, b, log sigma] sum_t log N(a_t; W s_t + b, sigma^2), one row per episode."""
    ((weight, bias),) = layout.layers(theta)
    variance = np.exp(2 * log_sigma)
    clamped = variance < 1e-12  # as step_variances: the variance's floor, which log sigma does not move
    variance = np.maximum(variance, 1e-12)
    rows = []
    for episode in episodes:
        residuals = episode.actions - episode.observations @ weight.T - bias  # (steps, action_dim)
        score_mean = residuals / variance
        score_weight = score_mean.T @ episode.observations
        score_log_sigma = np.where(clamped, 0.0, (score_mean * residuals - 1).sum(axis=0))
        rows.append(np.concatenate([score_weight.reshape(-1), score_mean.sum(axis=0), score_log_sigma]))
    return np.asarray(rows)


def score_vectors(
    layout: PolicyLayout | DMPLayout,
    theta: np.ndarray,
    log_sigma: np.ndarray,
    episodes: list[Episode],
    exploration: str,
) -> np.ndarray:
    """psi_n = grad_[theta, log sigma] log p(episode n), one row per episode (see the module docstring)."""
    linear = isinstance(layout, PolicyLayout) and not layout.hidden
    if linear and exploration == "sde":
        return linear_sde_score_vectors(log_sigma, episodes)
    if linear and exploration == "gaussian":
        return linear_gaussian_score_vectors(layout, theta, log_sigma, episodes)
    return autograd_score_vectors(layout, theta, log_sigma, episodes, exploration)


def autograd_score_vectors(
    layout: PolicyLayout | DMPLayout,
    theta: np.ndarray,
    log_sigma: np.ndarray,
    episodes: list[Episode],
    exploration: str,
) -> np.ndarray:
    """psi_n = grad_[theta, log sigma] sum_t log N(a_t; f(s_t; theta), var(s_t)) by autograd."""
    module = policy_module(layout).double()
    nn.utils.vector_to_parameters(torch.as_tensor(theta, dtype=torch.float64), module.parameters())
    log_sigma_tensor = torch.as_tensor(log_sigma, dtype=torch.float64).requires_grad_(True)
    parameters = [*module.parameters(), log_sigma_tensor]
    rows = []
    for episode in episodes:
        observations = torch.as_tensor(episode.observations, dtype=torch.float64)
        actions = torch.as_tensor(episode.actions, dtype=torch.float64)
        variance = step_variances(observations, log_sigma_tensor.exp(), exploration)
        mean = module(observations)
        log_likelihood = -0.5 * ((actions - mean).pow(2) / variance + torch.log(2 * math.pi * variance)).sum()
        gradients = torch.autograd.grad(log_likelihood, parameters)
        rows.append(torch.cat([g.reshape(-1) for g in gradients]).numpy())
    return np.asarray(rows)
