"""sdnav: the UAV navigation world of sdnav at C++ speed, for training in Python (docs/python.md).

    env = sdnav.UavEnv("ENV-I")             # Gymnasium API: reset / step / spaces
    vec = sdnav.VectorEnv(64, "ENV-I")       # 64 worlds per call, arrays in and out
    policy = sdnav.load_policy("data/models/sddpg-ENV-I-seed0.safetensors", env)
    apf = sdnav.baseline_policy("apf", env)

Sizes come from the C++ build: OBSERVATION_SIZE, ACTION_SIZE, RANGE_FINDER_COUNT and
OBSERVATION_BLOCKS (the [begin, end) columns of s_u, s_o, s_g), PRESETS, OUTCOMES, the
render() frame's RENDER_HEIGHT x RENDER_WIDTH, and VECTOR_ENV_MAX_WORLDS. C++ errors arrive as Python exceptions carrying the
C++ message: ValueError for a bad setting or file content, RuntimeError for a call out of order.
Every object may be shared by Python threads (docs/python.md, "Threads").
"""
from ._gym import AutoresetMode
from ._sdnav import (ACTION_SIZE, OBSERVATION_BLOCKS, OBSERVATION_SIZE, OUTCOMES, PRESETS,
                     RANGE_FINDER_COUNT, RENDER_HEIGHT, RENDER_WIDTH, VECTOR_ENV_MAX_WORLDS)
from .env import UavEnv
from .policies import Policy, baseline_policy, load_policy
from .registration import env_ids, register_envs
from .spaces import Box
from .vector import VectorEnv

register_envs()

__all__ = ["ACTION_SIZE", "OBSERVATION_BLOCKS", "OBSERVATION_SIZE", "OUTCOMES", "PRESETS", "RANGE_FINDER_COUNT",
           "RENDER_HEIGHT", "RENDER_WIDTH", "VECTOR_ENV_MAX_WORLDS", "AutoresetMode", "Box", "Policy", "UavEnv",
           "VectorEnv", "baseline_policy", "env_ids", "load_policy", "register_envs"]
