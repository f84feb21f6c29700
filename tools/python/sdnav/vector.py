"""sdnav.VectorEnv: n C++ worlds stepped by one call, numpy arrays in and out.

A gymnasium.vector.VectorEnv when Gymnasium 1.1 or later is importable (so its vector wrappers
take it), else a plain class with the same attributes and methods. Autoreset is Gymnasium's
same-step mode (metadata["autoreset_mode"] = AutoresetMode.SAME_STEP): when world i's episode ends
(terminated or truncated), the world draws its next scene and task from its own random stream at
once, and the returned observation row i is the first of the new episode. Every info array
describes this step, before any reset: info["final_obs"] holds every row's observation of this
step (the s' of a replay buffer, for every row) and info["final_info"] the same arrays as info,
each with its Gymnasium mask ("_final_obs", "_final_info", True where the episode ended).
info["episode_return"][i] is the return of the episode so far including this step (where done, the
finished episode's). Outcomes are codes into sdnav.OUTCOMES.

World i equals a single UavEnv that is reset with seed s + i (reset(seed=s)) or with seed i (a
first reset() without a seed), then reset() without a seed after every episode; the tests check
this. Calls may come from several Python threads: each runs under the VectorEnv's lock; several
VectorEnvs stepped from several Python threads run in parallel (the GIL is released).
"""
import json

import numpy as np

from . import _sdnav
from ._arguments import SEED_LIMIT, seed as checked_seed, whole_number
from ._config import world_config_json
from ._gym import AutoresetMode, VectorEnvBase
from ._seeded import SeededRandom
from .env import action_space, observation_space
from .spaces import Box

class VectorEnv(SeededRandom, VectorEnvBase):
    """VectorEnv(n, preset="ENV-I", recipe=None, **overrides) or VectorEnv(n, config=path, **overrides):
    the worlds of UavEnv with the same arguments."""

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}
    render_mode = None
    spec = None
    closed = False

    def __init__(self, n, preset=None, config=None, recipe=None, **overrides):
        n = whole_number(n, "VectorEnv: n (the number of worlds)", 1, _sdnav.VECTOR_ENV_MAX_WORLDS + 1)
        if "threads" in overrides:  # not a world setting: say where it went
            raise TypeError("VectorEnv: threads is gone (spreading one call's worlds over threads was slower than one "
                            "thread); step several VectorEnvs from several Python threads (docs/python.md, Threads)")
        self._config_json = world_config_json(preset, config, overrides, recipe)
        self._world = _sdnav.VectorWorld(n, self._config_json)
        self.num_envs = n
        self.single_observation_space = observation_space()
        self.single_action_space = action_space()
        low, high = self.single_observation_space.low, self.single_observation_space.high
        self.observation_space = Box(np.tile(low, (n, 1)), np.tile(high, (n, 1)), dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(n, _sdnav.ACTION_SIZE), dtype=np.float32)

    @property
    def config(self):
        return json.loads(self._config_json)

    @property
    def unwrapped(self):
        return self

    def __len__(self):
        return self.num_envs

    def reset(self, *, seed=None, options=None):
        """seed: None (each world's own stream), an int s (world i gets s + i) or n ints."""
        if options:
            raise ValueError(f"VectorEnv.reset: no options are supported, got {sorted(options)}")
        if seed is None:
            seeds = []
        elif isinstance(seed, (list, tuple, np.ndarray)):
            seeds = [checked_seed(s, f"VectorEnv.reset: seed[{i}]") for i, s in enumerate(seed)]
        else:
            first = checked_seed(seed, "VectorEnv.reset: seed")
            if first + self.num_envs > SEED_LIMIT:
                raise ValueError(f"VectorEnv.reset: seed + {self.num_envs - 1} (the last world's) must be below 2**64, "
                                 f"got seed {first}")
            seeds = [first + i for i in range(self.num_envs)]
            self._seed_np_random(first)
        return self._world.reset(seeds)

    def step(self, actions):
        """actions (n, 3) -> (observations (n, 20), rewards (n,), terminated (n,), truncated (n,), info)."""
        return self._world.step(actions)

    def render(self):
        """No render mode: None (render a single UavEnv to watch a flight)."""
        return None

    def close(self, **kwargs):
        """Nothing to release; marks the env closed, as Gymnasium's VectorEnv.close does."""
        self.closed = True
