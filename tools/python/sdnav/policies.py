"""Policies on batches of observations: a model file's actor (sdnav.load_policy) or a baseline
controller (sdnav.baseline_policy). Call one on an (n, OBSERVATION_SIZE) float32 array for
(n, ACTION_SIZE) actions in [-1, 1], or on one observation for one action.

A model is one batched forward pass, stateless unless its file records a memory (actor_memory
previous_action: each row's actor also reads the action it sent at the previous step). A
controller, and a model with a memory, keep state between steps, one per row (policy.stateful):
call policy.reset(rows) when those rows' episodes end, as a VectorEnv's autoreset rows or a
UavEnv's reset begin new missions (policy.reset() restarts all), and a call with another number
of rows starts fresh ones. Calls may come from several Python threads: each runs under the
policy's lock. A policy pickles and copies: a model from the bytes of its file as loaded (the file
need not exist where it is unpickled), a controller from its name and world, each with fresh
state."""
import json

from . import _sdnav
from ._arguments import existing_file, row_indices, shown
from .env import UavEnv
from .vector import VectorEnv


class Policy:
    def __init__(self, native, world_json):
        self._native = native
        self._world_json = world_json  # the world it was checked against ("": none), for pickling

    def __call__(self, observations):
        return self._native(observations)

    def reset(self, rows=None):
        """Restarts the controllers or memories of `rows` (indices or a boolean mask; None: all)."""
        if not self._native.stateful:
            return
        if rows is None:
            self._native.reset([])
            return
        indices = row_indices(rows, "policy.reset: rows")
        if indices:
            self._native.reset(indices)

    @property
    def stateful(self):
        return self._native.stateful

    @property
    def series(self):
        """sddpg, ddpg, td3, straight, apf, wallfollow: the key of tables and figures."""
        return self._native.series

    @property
    def description(self):
        """What `sdnav eval` records about the policy (model path and metadata, or settings)."""
        return json.loads(self._native.description_json())

    def __repr__(self):
        return f"sdnav.Policy({self.series})"

    def __reduce__(self):
        model_bytes = self._native.model_bytes()  # empty for a controller
        if not model_bytes:
            return _baseline, (self.series, self._world_json)
        return _model, (model_bytes, self.description["path"], self._world_json)


def _model(model_bytes, path, world_json):
    return Policy(_sdnav.Policy.from_model_bytes(model_bytes, path, world_json), world_json)


def _baseline(name, world_json):
    return Policy(_sdnav.Policy.baseline(name, world_json), world_json)


def _world_json(env, caller):
    """The world settings of env: a UavEnv or VectorEnv, or a Gymnasium wrapper around one."""
    if env is None:
        return ""
    world = getattr(env, "unwrapped", env)
    if not isinstance(world, (UavEnv, VectorEnv)):
        raise TypeError(f"{caller}: env must be an sdnav.UavEnv or sdnav.VectorEnv (or a Gymnasium wrapper of one), "
                        f"got {type(env).__name__}")
    return world._config_json


def load_policy(path, env=None):
    """The actor of a model file (docs/model-format.md), loaded and checked by the C++ loader.
    With env (a UavEnv or VectorEnv), a model trained with other observation or action scales is
    refused as `sdnav eval` refuses it."""
    world = _world_json(env, "load_policy")
    return Policy(_sdnav.Policy.from_model(existing_file(path), world), world)


def baseline_policy(name, env):
    """A registered controller by name ("straight", "apf", "wallfollow": nets/controllers/controller_registry.h)
    with its tuned settings, for env's world scales."""
    if env is None:
        raise ValueError("baseline_policy needs the env it flies in (the controllers read its scales)")
    if not isinstance(name, str):
        raise TypeError(f"baseline_policy: name must be a str such as 'apf', got {shown(name)}")
    return _baseline(name, _world_json(env, "baseline_policy"))
