"""sdnav.VectorEnv: n C++ worlds stepped by one call, numpy arrays in and out.

A gymnasium.vector.VectorEnv when Gymnasium 1.1 or later is importable (so its vector wrappers
take it), else a plain class with the same attributes and methods. autoreset_mode is one of
Gymnasium's three (metadata["autoreset_mode"]; docs/python.md, "Autoreset"):

  NEXT_STEP (the default, Gymnasium's): when world i's episode ends, the returned row is its last
    observation; the next step() call ignores world i's action, starts its next episode (its own
    random stream, as a single env's reset()) and returns that episode's first observation, reward
    0, terminated and truncated False, info "step" 0.
  SAME_STEP: world i starts its next episode within the step that ended the last one: the returned
    row is the new episode's first observation; info["final_obs"] holds every row's observation of
    this step (the s' of a replay buffer, for every row) and info["final_info"] the same arrays as
    info, each with its Gymnasium mask ("_final_obs", "_final_info", True where the episode ended).
  DISABLED: a world whose episode ended stays so until reset(options={"reset_mask": mask}) resets
    it; stepping it before is a RuntimeError.

Every info array describes this step (in SAME_STEP, before the reset): info["episode_return"][i]
is the return of the episode so far including this step, info["step"][i] its step count. Outcomes
are codes into sdnav.OUTCOMES.

Seeding is Gymnasium's: reset(seed=s) resets world i with seed s + i (a list: one seed per world,
None for "no seed"), a world's first reset without a seed draws fresh entropy, and later resets
without one continue its stream. World i equals a single UavEnv reset the same way, then reset()
after every episode; the tests check this. Calls may come from several Python threads: each runs
under the VectorEnv's lock. A pickled or copied VectorEnv is the same worlds with their random
streams, not in an episode: reset it.
"""
import json

import numpy as np

from . import _sdnav
from ._arguments import SEED_LIMIT, fresh_seed, seed as checked_seed, shown, whole_number
from ._config import world_config_json
from ._gym import AutoresetMode, VectorEnvBase
from ._seeded import RemadeWhenCopied, SeededRandom
from .env import action_space, observation_space
from .spaces import Box


def _autoreset_mode(value):
    """An AutoresetMode member, from a member or its value ("NextStep"), as Gymnasium takes it."""
    if isinstance(value, AutoresetMode):
        return value
    values = [m.value for m in AutoresetMode]
    if isinstance(value, str) and value in values:
        return AutoresetMode(value)
    raise ValueError(f"VectorEnv: autoreset_mode must be one of {[m.name for m in AutoresetMode]} "
                     f"(AutoresetMode members, or {values}), got {shown(value)}")


class VectorEnv(SeededRandom, RemadeWhenCopied, VectorEnvBase):
    """VectorEnv(num_envs, preset="ENV-I", recipe=None, autoreset_mode=AutoresetMode.NEXT_STEP, **overrides)
    or VectorEnv(num_envs, config=path, ...): num_envs worlds of UavEnv with the same arguments.
    max_episode_steps, Gymnasium's TimeLimit argument (which make_vec passes a vector entry point),
    truncates every world's episodes there, as TimeLimit would: max_steps becomes the smaller of
    the two."""

    render_mode = None
    spec = None
    closed = False

    def __init__(self, num_envs, preset=None, config=None, recipe=None, autoreset_mode=AutoresetMode.NEXT_STEP,
                 **overrides):
        num_envs = whole_number(num_envs, "VectorEnv: num_envs (the number of worlds)", 1,
                                _sdnav.VECTOR_ENV_MAX_WORLDS + 1)
        if "threads" in overrides:  # not a world setting: say where it went
            raise TypeError("VectorEnv: threads is gone (spreading one call's worlds over threads was slower than one "
                            "thread); step several VectorEnvs from several Python threads (docs/python.md, Threads)")
        self.autoreset_mode = _autoreset_mode(autoreset_mode)
        self.metadata = {"autoreset_mode": self.autoreset_mode, "render_modes": []}
        time_limit = overrides.pop("max_episode_steps", None)
        self._config_json = world_config_json(preset, config, overrides, recipe)
        if time_limit is not None:  # what TimeLimit(env, max_episode_steps) would do to each world
            time_limit = whole_number(time_limit, "VectorEnv: max_episode_steps", 1, 2 ** 31)
            if time_limit < self.config["max_steps"]:
                self._config_json = world_config_json(preset, config, dict(overrides, max_steps=time_limit), recipe)
        self.num_envs = num_envs
        self._world = self._new_world()
        self._world_seeded = np.zeros(num_envs, dtype=bool)  # which worlds a reset has seeded
        self.single_observation_space = observation_space(self._config_json)
        self.single_action_space = action_space()
        low, high = self.single_observation_space.low, self.single_observation_space.high
        self.observation_space = Box(np.tile(low, (num_envs, 1)), np.tile(high, (num_envs, 1)), dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(num_envs, _sdnav.ACTION_SIZE), dtype=np.float32)

    @property
    def config(self):
        return json.loads(self._config_json)

    @property
    def unwrapped(self):
        return self

    def __len__(self):
        return self.num_envs

    def reset(self, *, seed=None, options=None):
        """seed: None, an int s (world i gets s + i) or one int or None per world; options:
        {"reset_mask": bool array of shape (num_envs,)} resets only those worlds (the others' rows
        are their latest observations)."""
        mask = self._reset_mask(options)
        seeds = self._seeds(seed)
        for i in np.flatnonzero(mask if mask is not None else np.ones(self.num_envs, bool)):
            if seeds[i] is None and not self._world_seeded[i]:
                seeds[i] = fresh_seed()
        obs, info = self._world.reset(seeds, [] if mask is None else mask.tolist())
        self._world_seeded[mask if mask is not None else slice(None)] = True
        return obs, info

    def step(self, actions):
        """actions (n, 3) -> (observations (n, 20), rewards (n,), terminated (n,), truncated (n,), info)."""
        return self._world.step(actions)

    def render(self):
        """No render mode: None (render a single UavEnv to watch a flight)."""
        return None

    def close(self, **kwargs):
        """Nothing to release; marks the env closed, as Gymnasium's VectorEnv.close does."""
        self.closed = True

    def _new_world(self):
        return _sdnav.VectorWorld(self.num_envs, self._config_json, self.autoreset_mode.value)

    def _reset_mask(self, options):
        if options is None:
            return None
        if not isinstance(options, dict):
            raise TypeError(f"VectorEnv.reset: options must be a dict, got {type(options).__name__}")
        unknown = sorted(set(options) - {"reset_mask"})
        if unknown:
            raise ValueError(f"VectorEnv.reset: unknown option(s) {unknown} (known: reset_mask)")
        if "reset_mask" not in options:
            return None
        mask = options["reset_mask"]
        if not isinstance(mask, np.ndarray) or mask.dtype != np.bool_ or mask.shape != (self.num_envs,):
            raise ValueError(f"VectorEnv.reset: options['reset_mask'] must be a numpy bool array of shape "
                             f"({self.num_envs},), got {shown(mask)}")
        return mask

    def _seeds(self, seed):
        """One seed or None per world, as Gymnasium's vector envs read `seed`."""
        if seed is None:
            return [None] * self.num_envs
        if isinstance(seed, (list, tuple)) or (isinstance(seed, np.ndarray) and seed.ndim > 0):
            if len(seed) != self.num_envs:
                raise ValueError(f"VectorEnv.reset needs one seed per world ({self.num_envs}), got {len(seed)}")
            return [None if s is None else checked_seed(s, f"VectorEnv.reset: seed[{i}]") for i, s in enumerate(seed)]
        first = checked_seed(seed, "VectorEnv.reset: seed")
        if first + self.num_envs > SEED_LIMIT:
            raise ValueError(f"VectorEnv.reset: seed + {self.num_envs - 1} (the last world's) must be below 2**64, "
                             f"got seed {first}")
        self._seed_np_random(first)
        return [first + i for i in range(self.num_envs)]
