"""Policies on batches of observations: a model file's actor (sdnav.load_policy) or a baseline
controller (sdnav.baseline_policy). Call one on an (n, OBSERVATION_SIZE) float32 array for
(n, ACTION_SIZE) actions in [-1, 1], or on one observation for one action.

A model is stateless (one batched forward pass). A controller keeps state between steps, one per
row: call policy.reset(rows) when those rows' episodes end (policy.reset() restarts all), and a
call with another number of rows starts fresh controllers."""
import json
import os

import numpy as np

from . import _sdnav


class Policy:
    def __init__(self, native):
        self._native = native

    def __call__(self, observations):
        return self._native(observations)

    def reset(self, rows=None):
        """Restarts the controllers of `rows` (indices or a boolean mask; None: all)."""
        if not self._native.stateful:
            return
        if rows is None:
            self._native.reset([])
            return
        rows = np.asarray(rows)
        indices = np.flatnonzero(rows) if rows.dtype == bool else rows.astype(np.int64).ravel()
        if indices.size:
            self._native.reset(indices.tolist())

    @property
    def stateful(self):
        return self._native.stateful

    @property
    def series(self):
        """sddpg, ddpg, td3, straight, apf: the key of tables and figures."""
        return self._native.series

    @property
    def description(self):
        """What `sdnav eval` records about the policy (model path and metadata, or settings)."""
        return json.loads(self._native.description_json())

    def __repr__(self):
        return f"sdnav.Policy({self.series})"


def _world_json(env):
    return env._config_json if env is not None else ""


def load_policy(path, env=None):
    """The actor of a model file (docs/model-format.md), loaded and checked by the C++ loader.
    With env (a UavEnv or VectorEnv), a model trained with other observation or action scales is
    refused as `sdnav eval` refuses it."""
    return Policy(_sdnav.Policy.from_model(os.fspath(path), _world_json(env)))


def baseline_policy(name, env):
    """"straight" or "apf" (nets/baselines.h) with the tuned settings, for env's world scales."""
    if env is None:
        raise ValueError("baseline_policy needs the env it flies in (the controllers read its scales)")
    return Policy(_sdnav.Policy.baseline(name, _world_json(env)))
