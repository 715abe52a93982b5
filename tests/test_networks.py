"""rlcore/networks.py: the greedy action's forward pass without module calls."""

from __future__ import annotations

import torch
from torch import nn

from rlcore.networks import Standardizer, forward_one, mlp


def test_forward_one_gives_the_module_calls_numbers_bit_for_bit():
    torch.manual_seed(0)
    for activation in ("tanh", "relu", "sigmoid"):
        network = nn.Sequential(Standardizer(5), mlp(5, [20, 20], 3, activation))
        network[0].fit(torch.randn(100, 5) * 3 + 1)
        with torch.no_grad():
            for inputs in torch.randn(50, 5) * 4:
                assert torch.equal(forward_one(network, inputs), network(inputs))
