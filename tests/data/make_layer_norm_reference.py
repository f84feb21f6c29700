#!/usr/bin/python3
"""Writes layer_norm_reference.json: torch.nn.LayerNorm's output and gradients on fixed numbers.

Run once with Debian's interpreter (apt-get install python3-torch):
    /usr/bin/python3 tests/data/make_layer_norm_reference.py
tests/core/layer_norm_test.cpp runs core::LayerNorm on the same numbers and compares; the test
itself needs no torch. The loss is sum(y * w_out) with fixed output weights, so every element of
each gradient is seen. Rows of very different scale (one nearly constant) test eps's place.
"""
import json
import os

import torch


def main():
    torch.manual_seed(7)
    rows, features = 4, 6
    x = torch.randn(rows, features) * torch.tensor([[1.0], [10.0], [0.01], [3.0]]) + torch.tensor([[0.0], [5.0], [1.0], [-2.0]])
    norm = torch.nn.LayerNorm(features, eps=1e-5)
    with torch.no_grad():
        norm.weight.copy_(torch.rand(features) + 0.5)
        norm.bias.copy_(torch.randn(features))
    x.requires_grad_(True)
    w_out = torch.rand(rows, features) + 0.5
    y = norm(x)
    (y * w_out).sum().backward()
    out = {
        "eps": 1e-5,
        "x": x.detach().tolist(),
        "weight": norm.weight.detach().tolist(),
        "bias": norm.bias.detach().tolist(),
        "w_out": w_out.tolist(),
        "y": y.detach().tolist(),
        "grad_x": x.grad.tolist(),
        "grad_weight": norm.weight.grad.tolist(),
        "grad_bias": norm.bias.grad.tolist(),
        "torch": torch.__version__,
    }
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "layer_norm_reference.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
