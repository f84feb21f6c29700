"""Gymnasium when it is importable, else None: the one place that decides (sdnav needs only numpy)."""
try:
    import gymnasium
except ImportError:
    gymnasium = None
