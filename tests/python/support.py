"""What the Python tests share: where CTest says the build's pieces are, the action schedule of
episode_fixture.cpp, and the real Gymnasium.

Gymnasium is found on the import path, or in the folder SDNAV_GYMNASIUM_DIR names (.ci/run points
it at ../shared/vendor/gymnasium-1.3.0, Gymnasium's own package, when that folder exists). Import
this module before sdnav: sdnav decides at import whether Gymnasium is there. The folder is also
put on PYTHONPATH, so the interpreters the tests start see the same Gymnasium. Where neither has
it, the tests that need it are skipped, saying so; where SDNAV_GYMNASIUM_DIR is set (CI), a
Gymnasium that does not import is an error, so that none of them is skipped there."""
import json
import os
import subprocess
import sys
import unittest

import numpy as np

SOURCE_DIR = os.environ.get("SDNAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SDNAV_BINARY = os.environ.get("SDNAV_BINARY", "")
EPISODE_FIXTURE = os.environ.get("SDNAV_EPISODE_FIXTURE", "")
MODELS_DIR = os.path.join(SOURCE_DIR, "data", "models")

GYMNASIUM_DIR = os.environ.get("SDNAV_GYMNASIUM_DIR", "")
if GYMNASIUM_DIR:
    sys.path.insert(0, GYMNASIUM_DIR)
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (GYMNASIUM_DIR, os.environ.get("PYTHONPATH")) if p)
try:
    import gymnasium
    import gymnasium.vector
except ImportError as e:
    if GYMNASIUM_DIR:
        raise ImportError(f"SDNAV_GYMNASIUM_DIR={GYMNASIUM_DIR} holds no importable Gymnasium ({e}); "
                          "the Gymnasium tests may not be skipped where it is set") from e
    gymnasium = None

HAS_VECTOR_API = gymnasium is not None and hasattr(gymnasium.vector, "AutoresetMode")  # 1.1 and later
if GYMNASIUM_DIR and not HAS_VECTOR_API:
    raise ImportError(f"the Gymnasium of SDNAV_GYMNASIUM_DIR={GYMNASIUM_DIR} is {gymnasium.__version__}; "
                      "the tests need 1.1 or later")
needs_gymnasium = unittest.skipUnless(
    HAS_VECTOR_API, "Gymnasium 1.1 or later is not importable (not a Debian 12 package): set SDNAV_GYMNASIUM_DIR "
                    "to a folder holding its package, as .ci/run does with ../shared/vendor/gymnasium-1.3.0")


def scheduled_action(step):
    """episode_fixture.cpp's schedule: exact binary fractions, the same float in both languages."""
    return np.array([((step * 7) % 21 - 10) / 10.0, ((step * 5) % 17 - 8) / 8.0, ((step * 3) % 13 - 6) / 6.0],
                    dtype=np.float32)


def scripted_actions(steps, n):
    """A different scheduled action for every world at every step: steps arrays of shape (n, 3)."""
    return [np.stack([scheduled_action(t + 7 * i) for i in range(n)]) for t in range(steps)]


def train_memory_model(folder, memory="previous_action", recurrent_width=0):
    """A model with actor_memory `memory` (and a recurrent state of `recurrent_width`), trained by
    `sdnav train` for a few short episodes in ENV-I (speed_action change, so the action it
    remembers is the one the world is sent)."""
    config = json.loads(subprocess.run([SDNAV_BINARY, "config", "--algo", "sddpg", "--env", "ENV-I"], check=True,
                                       capture_output=True, text=True).stdout)
    config["agent"].update(actor_memory=memory, speed_action="change", batch_size=16, learning_starts=16,
                           critic_hidden=[16, 16], actor_recurrent_width=recurrent_width)
    config["agent"]["sddpg_actor"]["global_hidden"] = [16, 16]
    config["env"]["max_steps"] = 60
    config["train"].update(episodes=3, checkpoint_every=0)
    name = memory + ("-gru%d" % recurrent_width if recurrent_width else "")
    config_path, run = os.path.join(folder, name + "-config.json"), os.path.join(folder, name + "-run")
    with open(config_path, "w") as f:
        json.dump(config, f)
    subprocess.run([SDNAV_BINARY, "train", "--config", config_path, "--out", run, "--quiet"], check=True,
                   capture_output=True)
    return os.path.join(run, "model.safetensors")
