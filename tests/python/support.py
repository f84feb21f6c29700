"""What the Python tests share: where CTest says the build's pieces are, and the action schedule
of episode_fixture.cpp."""
import os

import numpy as np

SOURCE_DIR = os.environ.get("SDNAV_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SDNAV_BINARY = os.environ.get("SDNAV_BINARY", "")
EPISODE_FIXTURE = os.environ.get("SDNAV_EPISODE_FIXTURE", "")
MODELS_DIR = os.path.join(SOURCE_DIR, "data", "models")


def scheduled_action(step):
    """episode_fixture.cpp's schedule: exact binary fractions, the same float in both languages."""
    return np.array([((step * 7) % 21 - 10) / 10.0, ((step * 5) % 17 - 8) / 8.0, ((step * 3) % 13 - 6) / 6.0],
                    dtype=np.float32)
