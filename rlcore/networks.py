"""Small torch networks shared by the algorithms."""

from __future__ import annotations

import numpy as np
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


class NumpyForward:
    """``network``'s forward pass on one input, in numpy: for a greedy action at every step.

    torch dispatches each operation at several microseconds on the 2-core machine, so one action
    of a 4-20-20-3 network took about 60 us through torch and takes about 10 here. The layers
    (``Standardizer``, ``nn.Linear``, tanh, ReLU and sigmoid, nested ``nn.Sequential``) are read
    once, as numpy views of their parameters and buffers; build it again whenever the network's
    tensors may have been replaced rather than updated in place (after a fit, a load). The
    outputs equal torch's up to float32 rounding (numpy's matrix product and ``tanh`` round
    differently from torch's), so an action chosen by ``argmax`` can differ only on a near tie.
    """

    def __init__(self, network: nn.Sequential):
        self.layers = []
        self.add(network)

    def add(self, network: nn.Sequential) -> None:
        for layer in network:
            if isinstance(layer, nn.Sequential):
                self.add(layer)
            elif isinstance(layer, nn.Linear):
                weight, bias = layer.weight.detach().numpy(), layer.bias.detach().numpy()
                self.layers.append(lambda x, w=weight, b=bias: w @ x + b)
            elif isinstance(layer, Standardizer):
                mean, std = layer.mean.numpy(), layer.std.numpy()
                self.layers.append(lambda x, m=mean, s=std: (x - m) / s)
            elif isinstance(layer, nn.Tanh):
                self.layers.append(np.tanh)
            elif isinstance(layer, nn.ReLU):
                self.layers.append(lambda x: np.maximum(x, 0))
            elif isinstance(layer, nn.Sigmoid):
                self.layers.append(lambda x: 0.5 * np.tanh(0.5 * x) + 0.5)  # 1 / (1 + e^-x), no overflow
            else:
                raise TypeError(f"NumpyForward: no numpy form for {type(layer).__name__}")

    def __call__(self, inputs: np.ndarray) -> np.ndarray:
        outputs = np.asarray(inputs, dtype=np.float32)
        for layer in self.layers:
            outputs = layer(outputs)
        return outputs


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
