"""Box spaces: gymnasium.spaces.Box when Gymnasium is importable, else a numpy-only Box with the
same constructor and the attributes and methods learning code reads (low, high, shape, dtype,
contains, sample, seed)."""
import numpy as np

from ._gym import gymnasium

if gymnasium is not None:
    from gymnasium.spaces import Box
else:

    class Box:
        """A box in R^n: every component between its low and high bound (either may be infinite)."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            if shape is None:
                shape = np.shape(low) if np.ndim(low) else np.shape(high)
            self.shape = tuple(int(d) for d in shape)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
            if np.any(self.low > self.high):
                raise ValueError("Box: some low bound is above its high bound")
            self._np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._np_random = np.random.default_rng(seed)
            return [seed]

        def contains(self, x):
            """As gymnasium.spaces.Box.contains: what is not an array (a list) is converted to the
            space's dtype first; then dtype, shape and bounds must fit."""
            if not isinstance(x, np.ndarray):
                try:
                    x = np.asarray(x, dtype=self.dtype)
                except (ValueError, TypeError):
                    return False
            return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                        and np.all(x >= self.low) and np.all(x <= self.high))

        __contains__ = contains

        def sample(self):
            """Uniform where both bounds are finite; low + exponential where only low is (as Gymnasium)."""
            low, high = self.low.astype(np.float64), self.high.astype(np.float64)
            bounded = np.isfinite(low) & np.isfinite(high)
            only_low = np.isfinite(low) & ~np.isfinite(high)
            only_high = ~np.isfinite(low) & np.isfinite(high)
            out = self._np_random.normal(size=self.shape)
            out[bounded] = self._np_random.uniform(low[bounded], high[bounded])
            out[only_low] = low[only_low] + self._np_random.exponential(size=int(only_low.sum()))
            out[only_high] = high[only_high] - self._np_random.exponential(size=int(only_high.sum()))
            return out.astype(self.dtype)

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                    and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
