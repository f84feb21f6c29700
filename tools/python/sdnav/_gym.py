"""Gymnasium when it is importable, else None: the one place that decides (sdnav needs only numpy).

VectorEnvBase is gymnasium.vector.VectorEnv from Gymnasium 1.1 on (the first with
gymnasium.vector.AutoresetMode, which sdnav.VectorEnv declares in its metadata; 1.0 has no
autoreset modes), else object. AutoresetMode is Gymnasium's, or without it a stand-in with the
same members and values, so metadata["autoreset_mode"] reads the same either way."""
from enum import Enum

try:
    import gymnasium
    import gymnasium.vector
except ImportError:
    gymnasium = None

if gymnasium is not None and hasattr(gymnasium.vector, "AutoresetMode"):
    AutoresetMode = gymnasium.vector.AutoresetMode
    VectorEnvBase = gymnasium.vector.VectorEnv
else:
    class AutoresetMode(Enum):
        """Gymnasium 1.1's gymnasium.vector.AutoresetMode: when a vector env resets a finished world."""
        NEXT_STEP = "NextStep"
        SAME_STEP = "SameStep"
        DISABLED = "Disabled"

    VectorEnvBase = object
