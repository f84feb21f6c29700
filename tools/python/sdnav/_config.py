"""How a Python constructor names its world: a preset, or a run config file, plus EnvConfig fields
as keyword overrides. The C++ side (EnvConfig::from_json) validates and names a bad key."""
import json
import os

from . import _sdnav


def _plain(value):
    """numpy scalars and arrays as the JSON numbers and lists they hold."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"world override {value!r} is not a number, boolean, string or list")


def world_config_json(preset=None, config=None, overrides=None):
    """The EnvConfig JSON text of preset (default "ENV-I") or of the world of run config file
    `config` (data/configs/*.json, `sdnav config`), with the EnvConfig fields of `overrides`."""
    if preset is not None and config is not None:
        raise ValueError("give a preset or a config file, not both (a config file names its own preset)")
    preset = "ENV-I" if preset is None and config is None else preset
    return _sdnav.resolve_world(preset or "", os.fspath(config) if config is not None else "",
                                json.dumps(overrides or {}, default=_plain))
