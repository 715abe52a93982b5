"""rlcore/networks.py: the greedy action's forward pass in numpy."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from torch import nn

from rlcore.networks import NumpyForward, Standardizer, mlp


def test_numpy_forward_gives_the_networks_values_up_to_float32_rounding():
    torch.manual_seed(0)
    for activation in ("tanh", "relu", "sigmoid"):
        network = nn.Sequential(Standardizer(5), mlp(5, [20, 20], 3, activation))
        network[0].fit(torch.randn(100, 5) * 3 + 1)
        forward = NumpyForward(network)
        inputs = torch.randn(200, 5) * 4
        with torch.no_grad():
            expected = network(inputs).numpy()
        values = np.stack([forward(row) for row in inputs.numpy().astype(np.float64)])
        assert values.dtype == np.float32
        np.testing.assert_allclose(values, expected, rtol=1e-5, atol=1e-6)
        assert (values.argmax(axis=1) == expected.argmax(axis=1)).all()


def test_numpy_forward_refuses_a_layer_it_has_no_form_for():
    with pytest.raises(TypeError, match="LayerNorm"):
        NumpyForward(nn.Sequential(nn.Linear(3, 4), nn.LayerNorm(4)))
