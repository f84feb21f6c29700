"""sdnav.VectorEnv: n C++ worlds stepped by one call, numpy arrays in and out.

Autoreset happens in the same step: when world i's episode ends (terminated or truncated), the
world draws its next scene and task from its own random stream at once, and the returned
observation row i is the first of the new episode. info["final_observation"][i] is the
observation the step produced before any reset (the s' of a replay buffer, for every row), and
info["episode_return"][i] the return of the episode so far including this step (where done, the
finished episode's). Outcomes are codes into sdnav.OUTCOMES.

World i equals a single UavEnv that is reset with seed s + i (reset(seed=s)) or with seed i (a
first reset() without a seed), then reset() without a seed after every episode; the tests check
this. Threads only spread the worlds over cores: every number is the same for any thread count.
"""
import json

import numpy as np

from . import _sdnav
from ._config import world_config_json
from .env import action_space, observation_space
from .spaces import Box


class VectorEnv:
    """VectorEnv(n, preset="ENV-I", threads=1, **overrides) or VectorEnv(n, config=path, ...)."""

    def __init__(self, n, preset=None, config=None, threads=1, **overrides):
        self._config_json = world_config_json(preset, config, overrides)
        self._world = _sdnav.VectorWorld(int(n), self._config_json, int(threads))
        self.num_envs = int(n)
        self.single_observation_space = observation_space()
        self.single_action_space = action_space()
        low, high = self.single_observation_space.low, self.single_observation_space.high
        self.observation_space = Box(np.tile(low, (self.num_envs, 1)), np.tile(high, (self.num_envs, 1)),
                                     dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(self.num_envs, _sdnav.ACTION_SIZE), dtype=np.float32)

    @property
    def config(self):
        return json.loads(self._config_json)

    def __len__(self):
        return self.num_envs

    def reset(self, seed=None, options=None):
        """seed: None (each world's own stream), an int s (world i gets s + i) or n ints."""
        if options:
            raise ValueError(f"VectorEnv.reset: no options are supported, got {sorted(options)}")
        if seed is None:
            seeds = []
        elif np.ndim(seed) == 0:
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = [int(s) for s in seed]
        if any(s < 0 for s in seeds):
            raise ValueError("VectorEnv.reset: seeds must be non-negative integers")
        return self._world.reset(seeds)

    def step(self, actions):
        """actions (n, 3) -> (observations (n, 20), rewards (n,), terminated (n,), truncated (n,), info)."""
        return self._world.step(actions)

    def close(self):
        pass
