"""sdnav.UavEnv: one C++ UAV world (envs::UavEnv) with the Gymnasium API.

A gymnasium.Env when Gymnasium is importable (and registered as sdnav/ENV-I-v0 ... ENV-IV-v0),
else a plain class with the same methods and attributes: only numpy is needed."""
import json

import numpy as np

from . import _sdnav
from ._arguments import existing_file, existing_folder_of, fresh_seed, seed as checked_seed, shown
from ._config import world_config_json
from ._gym import gymnasium
from ._seeded import RemadeWhenCopied, SeededRandom
from .spaces import Box

_EnvBase = gymnasium.Env if gymnasium is not None else object


def observation_space(config_json):
    """The Box of one observation in the world of config_json: bounds per component as
    envs/observation.h documents them (the world clamps every entry into them; the goal distance's
    bound follows from stray_distance, past which an episode ends)."""
    low, high = _sdnav.observation_bounds(config_json)
    return Box(low, high, shape=(_sdnav.OBSERVATION_SIZE,), dtype=np.float32)


def action_space():
    """[-1, 1]^3: speed, heading and climb-rate change, scaled by the world's per-step maxima."""
    return Box(-1.0, 1.0, shape=(_sdnav.ACTION_SIZE,), dtype=np.float32)


class UavEnv(SeededRandom, RemadeWhenCopied, _EnvBase):
    """UavEnv(preset="ENV-I", render_mode=None, recipe=None, **overrides) or UavEnv(config="run.json", ...).

    A preset's reward is its recipe's (recipe="paper" | "sdnav-1" | ... | "sdnav-6"; None: the default, the
    world `sdnav eval --env` flies). overrides are EnvConfig fields (docs/configuration.md), e.g.
    UavEnv("ENV-II", max_steps=500).
    reset(seed) draws a new scene and task; reset() without a seed continues the world's random
    stream, which a first reset without a seed starts from fresh entropy (as Gymnasium's envs do);
    reset(options={"scene": path}) replays a scene.json written by save_scene or `sdnav eval`.
    info carries "outcome" (none|success|collision|stray), "contact" (what a collision hit:
    none|ground|obstacle|boundary), "reward_terms" (target, obstacle, step, terminal, ground, overspeed; they
    sum to the reward), distance_to_goal, step, position, heading, speed, climb, ranges (m) and
    refreshed. render_mode "rgb_array": render() returns the top view of the flight so far.
    Calls may come from several Python threads: each runs under the world's lock. A pickled or
    copied env is a new world with the same settings, render mode and random streams, not in an
    episode: reset it (reset() without a seed draws what the original's would).
    """

    # A step has no duration in this world (speeds are m/step): 10 frames a second play a
    # 300-step episode in half a minute, for video recorders that ask.
    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    render_mode = None
    spec = None  # gymnasium.make sets it

    def __init__(self, preset=None, config=None, render_mode=None, recipe=None, **overrides):
        if render_mode is not None and not (isinstance(render_mode, str) and render_mode in self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {shown(render_mode)}")
        self.render_mode = render_mode
        self._config_json = world_config_json(preset, config, overrides, recipe)
        self._world = self._new_world()
        self._world_seeded = False  # no reset has seeded the world's stream yet
        self.observation_space = observation_space(self._config_json)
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

    @property
    def unwrapped(self):
        return self

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            seed = checked_seed(seed)
        if options is not None and not isinstance(options, dict):
            raise TypeError(f"UavEnv.reset: options must be a dict, got {type(options).__name__}")
        options = dict(options or {})
        scene = options.pop("scene", None)
        if options:
            raise ValueError(f"UavEnv.reset: unknown option(s) {sorted(options)} (known: scene)")
        scene_path = existing_file(scene) if scene is not None else ""
        if seed is not None:
            self._seed_np_random(seed)
        result = self._world.reset(seed if seed is not None or self._world_seeded else fresh_seed(), scene_path)
        self._world_seeded = True
        return result

    def step(self, action):
        return self._world.step(action)

    def _new_world(self):
        return _sdnav.World(self._config_json)

    def render(self):
        """render_mode "rgb_array": the top view of the current flight (obstacles in force, the path
        flown since the reset, start, goal, the UAV or how the flight ended) as an
        (RENDER_HEIGHT, RENDER_WIDTH, 3) uint8 RGB array. render_mode None: None."""
        if self.render_mode is None:
            return None
        return self._world.render()

    def save_scene(self, path):
        """Writes the current episode's scene.json (every obstacle set so far), atomically."""
        self._world.save_scene(existing_folder_of(path))

    def close(self):
        """Nothing to release (no window, no file is kept open); the world is freed with the env."""
