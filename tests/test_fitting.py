"""The flat Rprop of rlcore/fitting.py against torch.optim.Rprop, and the fit's stopping rules."""

import copy

import pytest
import torch
from torch import nn

from rlcore.fitting import FlatRprop, minimise_rprop
from rlcore.networks import mlp


def regression(seed: int = 0, samples: int = 500):
    generator = torch.Generator().manual_seed(seed)
    torch.manual_seed(seed)
    net = mlp(4, [20, 20], 3)
    inputs = torch.randn(samples, 4, generator=generator)
    actions = torch.randint(0, 3, (samples, 1), generator=generator)
    targets = torch.rand(samples, generator=generator)

    def loss(network: nn.Module) -> torch.Tensor:
        return nn.functional.mse_loss(network(inputs).gather(1, actions).squeeze(1), targets)

    return net, loss


def test_flat_rprop_gives_torch_rprops_weights_bit_for_bit():
    net, loss = regression()
    reference = copy.deepcopy(net)
    initial_loss = loss(net).item()
    flat, torch_rprop = FlatRprop(net.parameters()), torch.optim.Rprop(reference.parameters())
    for _ in range(200):
        for network, optimizer in ((net, flat), (reference, torch_rprop)):
            optimizer.zero_grad()
            loss(network).backward()
            optimizer.step()
    assert loss(net).item() < 0.5 * initial_loss  # the weights moved: the comparison is not of two untouched nets
    assert flat.step_size.max() > 0.01 > flat.step_size.min()  # steps grew (1.2) and shrank (0.5) on the way
    for mine, theirs in zip(net.parameters(), reference.parameters(), strict=True):
        assert torch.equal(mine, theirs)


def test_flat_rprop_refuses_a_parameter_the_loss_does_not_reach():
    net, loss = regression()
    extra = nn.Parameter(torch.zeros(2))
    optimizer = FlatRprop([*net.parameters(), extra])
    loss(net).backward()
    with pytest.raises(RuntimeError, match="no gradient"):
        optimizer.step()


def test_a_fit_stops_once_the_loss_stops_improving_and_on_a_non_finite_loss():
    net, loss = regression()
    _, epochs = minimise_rprop(lambda: loss(net), net.parameters(), max_epochs=10_000, tolerance=1e-2, patience=3)
    assert 3 < epochs < 10_000
    value, epochs = minimise_rprop(lambda: loss(net) * float("nan"), net.parameters(), max_epochs=50)
    assert epochs == 1 and value != value
