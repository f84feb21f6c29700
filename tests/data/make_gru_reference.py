#!/usr/bin/python3
"""Writes gru_reference.json: torch.nn.GRUCell's states and gradients over a short sequence.

Run once with Debian's interpreter (apt-get install python3-torch):
    /usr/bin/python3 tests/data/make_gru_reference.py
tests/core/gru_test.cpp runs core::GruCell on the same numbers and compares; the test itself needs
no torch. Three steps from a given state, so that the gradient runs back through h as a recurrent
actor's update does; the loss is sum(h_t * w_t) over the steps with fixed weights.
"""
import json
import os

import torch


def main():
    torch.manual_seed(11)
    rows, features, hidden, steps = 3, 5, 4, 3
    cell = torch.nn.GRUCell(features, hidden)
    xs = [torch.randn(rows, features, requires_grad=True) for _ in range(steps)]
    h0 = torch.randn(rows, hidden, requires_grad=True)
    weights = [torch.rand(rows, hidden) + 0.5 for _ in range(steps)]
    h, states, loss = h0, [], 0
    for x, w in zip(xs, weights):
        h = cell(x, h)
        states.append(h)
        loss = loss + (h * w).sum()
    loss.backward()
    out = {
        "weight_ih": cell.weight_ih.detach().tolist(),
        "weight_hh": cell.weight_hh.detach().tolist(),
        "bias_ih": [cell.bias_ih.detach().tolist()],
        "bias_hh": [cell.bias_hh.detach().tolist()],
        "x": [x.detach().tolist() for x in xs],
        "h0": h0.detach().tolist(),
        "w_out": [w.tolist() for w in weights],
        "h": [s.detach().tolist() for s in states],
        "grad_x": [x.grad.tolist() for x in xs],
        "grad_h0": h0.grad.tolist(),
        "grad_weight_ih": cell.weight_ih.grad.tolist(),
        "grad_weight_hh": cell.weight_hh.grad.tolist(),
        "grad_bias_ih": [cell.bias_ih.grad.tolist()],
        "grad_bias_hh": [cell.bias_hh.grad.tolist()],
    }
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gru_reference.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
