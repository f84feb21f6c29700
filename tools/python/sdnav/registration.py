"""Gymnasium registration: sdnav/ENV-I-v0 ... sdnav/ENV-IV-v0, one id per preset of
envs::kEnvPresets, so gymnasium.make("sdnav/ENV-II-v0", max_steps=500) works, and
gymnasium.make_vec("sdnav/ENV-II-v0", 64) makes one sdnav.VectorEnv (the vector entry point;
vectorization_mode "sync" or "async" makes Gymnasium's vector envs of single worlds)."""
from . import _sdnav
from ._gym import gymnasium


def env_ids():
    return [f"sdnav/{preset}-v0" for preset in _sdnav.PRESETS]


def register_envs():
    """Registers every preset; a no-op without Gymnasium, or for ids already registered."""
    if gymnasium is None:
        return
    for preset, env_id in zip(_sdnav.PRESETS, env_ids()):
        if env_id not in gymnasium.registry:
            # The world truncates at its own max_steps, so no TimeLimit wrapper is asked for.
            gymnasium.register(id=env_id, entry_point="sdnav.env:UavEnv", vector_entry_point="sdnav.vector:VectorEnv",
                               kwargs={"preset": preset})
