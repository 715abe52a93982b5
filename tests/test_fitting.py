"""The flat Rprop of rlcore/fitting.py against torch.optim.Rprop, the L-BFGS fit, and the fits' stopping rules."""

import copy

import pytest
import torch
from torch import nn

from rlcore.fitting import FlatRprop, minimise_lbfgs, minimise_rprop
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


def test_lbfgs_solves_a_quadratic_and_stops_once_converged():
    generator = torch.Generator().manual_seed(0)
    matrix = torch.randn(10, 10, generator=generator)
    matrix = matrix @ matrix.T + torch.eye(10)  # positive definite: one minimum, at matrix^-1 b
    b = torch.randn(10, generator=generator)
    weights = nn.Parameter(torch.zeros(10))

    def quadratic() -> torch.Tensor:
        return 0.5 * weights @ matrix @ weights - b @ weights

    _, evaluations = minimise_lbfgs(quadratic, [weights], 100, tolerance=1e-6)
    assert torch.allclose(weights.detach(), torch.linalg.solve(matrix, b), atol=1e-3)
    assert evaluations < 100  # it stopped once no step decreased the loss, not at the 100 iterations


def test_lbfgs_fits_in_50_iterations_about_as_well_as_rprop_in_100_epochs():
    net, loss = regression()
    reference = copy.deepcopy(net)
    initial_loss = loss(net).item()
    lbfgs_loss, evaluations = minimise_lbfgs(lambda: loss(net), net.parameters(), 50)
    rprop_loss, _ = minimise_rprop(lambda: loss(reference), reference.parameters(), 100, tolerance=0.0)
    assert 50 <= evaluations <= 75  # about one loss and gradient per iteration
    assert lbfgs_loss < 0.9 * initial_loss and rprop_loss < 0.9 * initial_loss
    assert lbfgs_loss < 1.5 * rprop_loss


def test_lbfgs_stops_at_a_non_finite_loss_without_moving_the_weights():
    net, loss = regression()
    before = [parameter.detach().clone() for parameter in net.parameters()]
    value, evaluations = minimise_lbfgs(lambda: loss(net) * float("nan"), net.parameters(), 50)
    assert evaluations == 1 and value != value
    assert all(torch.equal(a, b) for a, b in zip(before, net.parameters(), strict=True))
