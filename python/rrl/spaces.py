"""Box spaces with the Gymnasium API (low, high, shape, dtype, seed, sample, contains).

gymnasium.spaces.Box is used when gymnasium is installed; otherwise this small Box stands in,
with the same sampling rule: uniform on bounded dimensions, normal on unbounded ones,
shifted exponential on half-bounded ones.
"""

import numpy as np

try:  # pragma: no cover - depends on what is installed
    from gymnasium.spaces import Box as _GymBox
except ImportError:  # pragma: no cover
    _GymBox = None


class _Box:
    """A box low <= x <= high of float64 vectors."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        low = np.asarray(low, dtype=dtype)
        high = np.asarray(high, dtype=dtype)
        if shape is not None:
            low = np.broadcast_to(low, shape).copy()
            high = np.broadcast_to(high, shape).copy()
        if low.shape != high.shape:
            raise ValueError("Box: low and high must have the same shape")
        if np.any(np.isnan(low)) or np.any(np.isnan(high)) or np.any(low > high):
            raise ValueError("Box: need low <= high, no NaN")
        self.low, self.high = low, high
        self.shape = low.shape
        self.dtype = np.dtype(dtype)
        self.seed(seed)

    def seed(self, seed=None):
        """Seeds sample(); returns [seed] as Gymnasium does."""
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A random point of the box (the rule of the module docstring)."""
        lo_ok, hi_ok = np.isfinite(self.low), np.isfinite(self.high)
        x = np.empty(self.shape, dtype=self.dtype)
        both = lo_ok & hi_ok
        x[both] = self.np_random.uniform(self.low[both], self.high[both])
        none = ~lo_ok & ~hi_ok
        x[none] = self.np_random.normal(size=int(none.sum()))
        lower = lo_ok & ~hi_ok
        x[lower] = self.low[lower] + self.np_random.exponential(size=int(lower.sum()))
        upper = ~lo_ok & hi_ok
        x[upper] = self.high[upper] - self.np_random.exponential(size=int(upper.sum()))
        return x

    def contains(self, x):
        x = np.asarray(x)
        return bool(x.shape == self.shape and np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


def Box(low, high, shape=None, dtype=np.float64, seed=None):
    """gymnasium.spaces.Box when gymnasium is installed, else rrl's stand-in."""
    if _GymBox is not None:  # pragma: no cover
        return _GymBox(low=low, high=high, shape=shape, dtype=dtype, seed=seed)
    return _Box(low, high, shape, dtype, seed)
