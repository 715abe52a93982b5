"""Small torch networks shared by the algorithms."""

from __future__ import annotations

import torch
from torch import nn

ACTIVATIONS = {"tanh": nn.Tanh, "relu": nn.ReLU, "sigmoid": nn.Sigmoid}


def mlp(in_dim: int, hidden: list[int], out_dim: int, activation: str = "tanh") -> nn.Sequential:
    """A multi-layer perceptron ``in_dim -> hidden... -> out_dim`` with a linear output layer."""
    layers: list[nn.Module] = []
    for width in hidden:
        layers += [nn.Linear(in_dim, width), ACTIVATIONS[activation]()]
        in_dim = width
    layers.append(nn.Linear(in_dim, out_dim))
    return nn.Sequential(*layers)


def forward_one(network: nn.Sequential, inputs: torch.Tensor) -> torch.Tensor:
    """``network(inputs)`` through each layer's own ``forward`` (nested ``nn.Sequential`` walked the
    same way), skipping ``nn.Module.__call__`` and its hooks: the same operations on the same
    tensors, so the same numbers bit for bit, at a fraction of the cost for one small input (a
    greedy action at every step)."""
    for layer in network:
        inputs = forward_one(layer, inputs) if isinstance(layer, nn.Sequential) else layer.forward(inputs)
    return inputs


class Standardizer(nn.Module):
    """Scales inputs to zero mean and unit variance with statistics set by :meth:`fit`, or, given
    ``scale``, divides them by those fixed scales and ignores :meth:`fit`.

    Fixed scales suit data whose spread changes as learning goes on: in the swing-up the first
    episodes hold a hanging pole only, and statistics fitted on them would blow the inputs of a
    swinging pole up by orders of magnitude, and change the meaning of every weight at every refit.

    Kept inside the network (as buffers) so that checkpoints and greedy evaluation see the same
    input scaling the network was trained with.
    """

    def __init__(self, dim: int, scale: list[float] | None = None):
        super().__init__()
        self.fixed = bool(scale)
        self.register_buffer("mean", torch.zeros(dim))
        self.register_buffer("std", torch.tensor(scale, dtype=torch.float32) if scale else torch.ones(dim))

    def fit(self, inputs: torch.Tensor) -> None:
        if self.fixed:
            return
        self.mean.copy_(inputs.mean(dim=0))
        self.std.copy_(inputs.std(dim=0).clamp_min(1e-3) if len(inputs) > 1 else torch.ones_like(self.std))

    def forward(self, inputs: torch.Tensor) -> torch.Tensor:
        return (inputs - self.mean) / self.std
