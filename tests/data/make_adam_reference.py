#!/usr/bin/python3
"""Writes adam_reference.json: a small MLP trained a few optimiser steps by PyTorch.

Run once with Debian's interpreter (apt-get install python3-torch):
    /usr/bin/python3 tests/data/make_adam_reference.py
tests/core/reference_training_test.cpp replays the same steps with core/ and compares; the test
itself needs no torch. The file holds the initial parameters, the batch, and after every step the
loss and the parameters, for each case (Adam with weight decay on smooth-L1; SGD with momentum on MSE).
"""
import json
import os

import torch
import torch.nn as nn
import torch.nn.functional as F


def build(seed):
    torch.manual_seed(seed)
    # 3 -> 8 (relu) -> 8 (tanh) -> 2: both fused pairs of core's Sequential and a plain output layer.
    return nn.Sequential(nn.Linear(3, 8), nn.ReLU(), nn.Linear(8, 8), nn.Tanh(), nn.Linear(8, 2))


def params_json(net):
    # Bias stored 1 x out, as core keeps it.
    out = {}
    for name, p in net.named_parameters():
        t = p.detach()
        out[name] = (t.reshape(1, -1) if t.dim() == 1 else t).tolist()
    return out


def run_case(name, seed, make_opt, loss_fn, steps):
    net = build(seed)
    gen = torch.Generator().manual_seed(seed + 1)
    x = torch.randn(6, 3, generator=gen)
    y = torch.randn(6, 2, generator=gen)
    case = {"name": name, "x": x.tolist(), "y": y.tolist(), "initial": params_json(net), "steps": []}
    opt = make_opt(net.parameters())
    for _ in range(steps):
        opt.zero_grad()
        loss = loss_fn(net(x), y)
        loss.backward()
        opt.step()
        case["steps"].append({"loss": loss.item(), "params": params_json(net)})
    return case


def main():
    torch.set_num_threads(1)
    cases = [
        run_case("adam_smooth_l1", 7,
                 lambda p: torch.optim.Adam(p, lr=0.01, betas=(0.9, 0.999), eps=1e-8, weight_decay=0.01),
                 lambda p, t: F.smooth_l1_loss(p, t, beta=1.0), 6),
        run_case("adam_defaults_mse", 8, lambda p: torch.optim.Adam(p, lr=0.05), F.mse_loss, 6),
        run_case("sgd_momentum_mse", 9,
                 lambda p: torch.optim.SGD(p, lr=0.1, momentum=0.9, weight_decay=0.001), F.mse_loss, 6),
    ]
    doc = {"generator": "tests/data/make_adam_reference.py", "torch": torch.__version__, "cases": cases}
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "adam_reference.json")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    print("wrote", path)


if __name__ == "__main__":
    main()
