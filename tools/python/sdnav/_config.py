"""How a Python constructor names its world: a preset, or a run config file, plus EnvConfig fields
as keyword overrides. The C++ side (EnvConfig::from_json) validates and names a bad key; a value
JSON cannot carry (NaN, an object) is refused here with the same wording."""
import json
import math

import numpy as np

from . import _sdnav
from ._arguments import existing_file, shown


def _plain(key, value):
    """value as the JSON number, boolean, string or list it stands for (numpy scalars and arrays too)."""
    if isinstance(value, (np.generic, np.ndarray)):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [_plain(key, v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError(f"config key env.{key} must be a finite number, got {value}")
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    raise TypeError(f"world override {key}={shown(value)} is not a number, boolean, string or list")


def world_config_json(preset=None, config=None, overrides=None, recipe=None):
    """The EnvConfig JSON text of preset (default "ENV-I") under recipe (paper | sdnav-1 | ... | sdnav-6;
    None: the default recipe, the world `sdnav eval --env` flies) or of the world of run config file
    `config` (data/configs/*.json, `sdnav config`), with the EnvConfig fields of `overrides`."""
    if preset is not None and config is not None:
        raise ValueError("give a preset or a config file, not both (a config file names its own preset)")
    if recipe is not None and config is not None:
        raise ValueError("give a recipe or a config file, not both (a config file holds its recipe's settings)")
    if preset is not None and not isinstance(preset, str):
        raise TypeError(f"preset must be a name such as 'ENV-I' (a str), got {shown(preset)}")
    if recipe is not None and not isinstance(recipe, str):
        raise TypeError(f"recipe must be a name such as 'paper' (a str), got {shown(recipe)}")
    preset = "ENV-I" if preset is None and config is None else preset
    overrides = {key: _plain(key, value) for key, value in (overrides or {}).items()}
    return _sdnav.resolve_world(preset or "", recipe or "", existing_file(config) if config is not None else "",
                                json.dumps(overrides))
