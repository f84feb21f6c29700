"""What the Python tests share: where CTest says the build's pieces are, the action schedule of
episode_fixture.cpp, and the real Gymnasium.

Gymnasium is found on the import path, or in the folder SDNAV_GYMNASIUM_DIR names (.ci/run points
it at ../shared/vendor/gymnasium-1.3.0, Gymnasium's own package, when that folder exists). Import
this module before sdnav: sdnav decides at import whether Gymnasium is there. The folder is also
put on PYTHONPATH, so the interpreters the tests start see the same Gymnasium. Where neither has
it, the tests that need it are skipped, saying so; where SDNAV_GYMNASIUM_DIR is set (CI), a
Gymnasium that does not import is an error, so that none of them is skipped there."""
import os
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
