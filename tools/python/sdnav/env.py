"""sdnav.UavEnv: one C++ UAV world (envs::UavEnv) with the Gymnasium API.

A gymnasium.Env when Gymnasium is importable (and registered as sdnav/ENV-I-v0 ... ENV-IV-v0),
else a plain class with the same methods and attributes: only numpy is needed."""
import json
import os

import numpy as np

from . import _sdnav
from ._config import world_config_json
from ._gym import gymnasium
from .spaces import Box

_EnvBase = gymnasium.Env if gymnasium is not None else object


def observation_space():
    """The Box of one observation: bounds per component as envs/observation.h documents them."""
    low, high = _sdnav.observation_bounds()
    return Box(low, high, shape=(_sdnav.OBSERVATION_SIZE,), dtype=np.float32)


def action_space():
    """[-1, 1]^3: speed, heading and climb-rate change, scaled by the world's per-step maxima."""
    return Box(-1.0, 1.0, shape=(_sdnav.ACTION_SIZE,), dtype=np.float32)


class UavEnv(_EnvBase):
    """UavEnv(preset="ENV-I", **overrides) or UavEnv(config="run.json", **overrides).

    overrides are EnvConfig fields (docs/configuration.md), e.g. UavEnv("ENV-II", max_steps=500).
    reset(seed) draws a new scene and task; reset() without a seed continues the world's random
    stream (seeded 0 at construction, so an unseeded run is reproducible too);
    reset(options={"scene": path}) replays a scene.json written by save_scene or `sdnav eval`.
    info carries "outcome" (none|success|collision|stray), "contact" (what a collision hit:
    none|ground|obstacle|boundary), "reward_terms" (target, obstacle, step, terminal, ground, overspeed; they
    sum to the reward), distance_to_goal, step, position, heading, speed, climb, ranges (m) and
    refreshed.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, preset=None, config=None, **overrides):
        self._config_json = world_config_json(preset, config, overrides)
        self._world = _sdnav.World(self._config_json)
        self.observation_space = observation_space()
        self.action_space = action_space()

    @property
    def config(self):
        """The world's settings as constructed (EnvConfig fields)."""
        return json.loads(self._config_json)

    @property
    def episode_config(self):
        """The settings of the current episode: a replayed scene brings its own world size,
        ceiling and range finders."""
        return json.loads(self._world.config_json())

    def reset(self, seed=None, options=None):
        if gymnasium is not None:
            super().reset(seed=seed)
        options = dict(options or {})
        scene = options.pop("scene", None)
        if options:
            raise ValueError(f"UavEnv.reset: unknown option(s) {sorted(options)} (known: scene)")
        if seed is not None and (not isinstance(seed, (int, np.integer)) or seed < 0):
            raise ValueError(f"UavEnv.reset: seed must be a non-negative integer, got {seed!r}")
        return self._world.reset(None if seed is None else int(seed),
                                 "" if scene is None else os.fspath(scene))

    def step(self, action):
        return self._world.step(action)

    def save_scene(self, path):
        """Writes the current episode's scene.json (every obstacle set so far), atomically."""
        self._world.save_scene(os.fspath(path))

    def close(self):
        pass
