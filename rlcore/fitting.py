"""Batch fitting with Rprop, as NFQ and NFQCA train their networks (Riedmiller 2005, sec. 2.3),
or with L-BFGS (NFQ's ``optimizer=lbfgs``).

Each call trains on the *whole* data set, full batch, with a fresh optimiser: Rprop for up to
``max_epochs`` epochs, stopping early once the loss has not improved by a relative
``tolerance`` for ``patience`` epochs (training to convergence, not one epoch per iteration), or
L-BFGS for up to ``max_iterations`` iterations.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

import torch


class FlatRprop:
    """Rprop without weight backtracking (Riedmiller & Braun 1993; ``torch.optim.Rprop``'s update,
    element for element, with its defaults), on all parameters as one vector.

    Per weight w with gradient g and the previous epoch's (possibly zeroed) gradient g':
      step <- clamp(step * (1.2 if g g' > 0, 0.5 if g g' < 0, else 1), 1e-6, 50),   step_0 = 0.01
      g    <- 0 where g g' < 0;   w <- w - sign(g) * step;   g' <- g

    ``torch.optim.Rprop`` runs about 15 operations per parameter tensor, some of them masked
    assignments; this runs them once for the whole network, which makes an NFQ epoch on a small
    data set about twice as fast. The weights come out bit for bit the same
    (``tests/test_fitting.py``).
    """

    def __init__(self, parameters: Iterable[torch.nn.Parameter], lr: float = 0.01):
        self.parameters = list(parameters)
        self.sizes = [p.numel() for p in self.parameters]
        total, dtype = sum(self.sizes), self.parameters[0].dtype
        self.previous_gradient = torch.zeros(total, dtype=dtype)
        self.step_size = torch.full((total,), lr, dtype=dtype)

    def zero_grad(self) -> None:
        for parameter in self.parameters:
            parameter.grad = None

    def step(self) -> None:
        gradients = [p.grad for p in self.parameters]
        if any(g is None for g in gradients):
            raise RuntimeError("FlatRprop: a parameter got no gradient from the loss")
        gradient = torch.cat([g.reshape(-1) for g in gradients])
        agreement = (gradient * self.previous_gradient).sign()
        unchanged = torch.where(agreement == 0, 1.0, agreement)  # a NaN stays NaN, as in torch's Rprop
        factor = torch.where(agreement > 0, 1.2, torch.where(agreement < 0, 0.5, unchanged))
        self.step_size.mul_(factor).clamp_(1e-6, 50)
        gradient = torch.where(factor == 0.5, 0.0, gradient)
        update = gradient.sign() * self.step_size
        with torch.no_grad():
            for parameter, change in zip(self.parameters, update.split(self.sizes), strict=True):
                parameter.sub_(change.view_as(parameter))
        self.previous_gradient = gradient


def minimise_rprop(
    loss_fn: Callable[[], torch.Tensor],
    parameters: Iterable[torch.nn.Parameter],
    max_epochs: int,
    tolerance: float = 1e-4,
    patience: int = 10,
) -> tuple[float, int]:
    """Minimise ``loss_fn()`` over ``parameters`` with full-batch Rprop.

    Returns the last loss and the number of epochs run. A non-finite loss ends the fit at once
    and is returned as it is, for the caller to report.
    """
    optimizer = FlatRprop(parameters)
    best = float("inf")
    epochs_without_improvement = 0
    loss_value = float("nan")
    epochs = 0
    while epochs < max_epochs:
        epochs += 1
        optimizer.zero_grad()
        loss = loss_fn()
        loss_value = float(loss.detach())
        if not math.isfinite(loss_value):
            break
        loss.backward()
        optimizer.step()
        if loss_value < best * (1 - tolerance):
            best = loss_value
            epochs_without_improvement = 0
        else:
            epochs_without_improvement += 1
            if epochs_without_improvement >= patience:
                break
    return loss_value, epochs


def minimise_lbfgs(
    loss_fn: Callable[[], torch.Tensor],
    parameters: Iterable[torch.nn.Parameter],
    max_iterations: int,
    history: int = 20,
    tolerance: float = 1e-9,
) -> tuple[float, int]:
    """Minimise ``loss_fn()`` over ``parameters`` with full-batch L-BFGS (Nocedal & Wright 2006,
    Algorithms 7.4 and 7.5), all weights as one vector.

    Each iteration takes the two-loop recursion's quasi-Newton direction d from the last
    ``history`` steps (the first iteration the negative gradient, scaled so that its elements sum
    to at most 1 in size), and then the longest step t of 1, 1/2, 1/4, ... that decreases the
    loss enough: f(w + t d) <= f(w) + 1e-4 t g^T d (Armijo's condition), and strictly. The fit
    ends after ``max_iterations`` iterations, once no gradient element is larger than
    ``tolerance``, or when 10 halvings find no such step (the loss has converged). Returns the
    last loss and the number of loss and gradient evaluations. A non-finite loss ends the fit at
    once and is returned as it is.

    Not ``torch.optim.LBFGS``: the first ``torch.optim`` optimiser a process builds imports
    ``torch._dynamo``, about 4 s on the 2-core machine, a third of a short NFQ run.
    """
    parameters = list(parameters)
    sizes = [parameter.numel() for parameter in parameters]

    def set_weights(weights: torch.Tensor) -> None:
        with torch.no_grad():
            for parameter, part in zip(parameters, weights.split(sizes), strict=True):
                parameter.copy_(part.view_as(parameter))

    def loss_and_gradient() -> tuple[float, torch.Tensor | None]:
        for parameter in parameters:
            parameter.grad = None
        loss = loss_fn()
        value = float(loss.detach())
        if not math.isfinite(value):
            return value, None
        loss.backward()
        return value, torch.cat([parameter.grad.reshape(-1) for parameter in parameters])

    weights = torch.cat([parameter.detach().reshape(-1) for parameter in parameters])
    loss, gradient = loss_and_gradient()
    evaluations = 1
    memory: list[tuple[torch.Tensor, torch.Tensor, float]] = []  # (s, y, 1 / y^T s), the oldest first
    for iteration in range(max_iterations):
        if gradient is None or float(gradient.abs().max()) <= tolerance:
            break
        direction, alphas = -gradient, []
        for s, y, rho in reversed(memory):
            alphas.append(rho * float(s @ direction))
            direction = direction - alphas[-1] * y
        if memory:
            s, y, _ = memory[-1]
            direction = direction * (float(s @ y) / float(y @ y))
        for (s, y, rho), alpha in zip(memory, reversed(alphas), strict=True):
            direction = direction + (alpha - rho * float(y @ direction)) * s
        slope = float(gradient @ direction)
        if slope >= 0:  # not downhill (rounding): start the memory afresh
            memory, direction = [], -gradient
            slope = float(gradient @ direction)
        step_size = 1.0 if iteration else min(1.0, 1.0 / float(gradient.abs().sum()))
        for _ in range(10):
            set_weights(weights + step_size * direction)
            new_loss, new_gradient = loss_and_gradient()
            evaluations += 1
            if new_gradient is None:
                return new_loss, evaluations
            if new_loss < loss and new_loss <= loss + 1e-4 * step_size * slope:
                break
            step_size /= 2
        else:
            set_weights(weights)
            return loss, evaluations
        s, y = step_size * direction, new_gradient - gradient
        if float(y @ s) > 1e-10:  # the curvature condition; otherwise the pair would spoil the recursion
            memory = [*memory, (s, y, 1.0 / float(y @ s))][-history:]
        weights, loss, gradient = weights + s, new_loss, new_gradient
    return loss, evaluations
