"""Gymnasium's spaces when gymnasium is importable, else small compatible ones of rookie's own.

The own spaces have what rookie's environments and most learners use: ``n`` or ``shape``,
``dtype``, ``sample(mask=None)``, ``contains(x)`` (also as ``x in space``) and ``seed(s)``.
"""

import numpy as np

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gymnasium
    from gymnasium import spaces as _gym_spaces
except ImportError:  # Debian 12 has no gymnasium package
    _gymnasium = None
    _gym_spaces = None

HAVE_GYMNASIUM = _gymnasium is not None


class Space:
    def __init__(self, shape, dtype, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def __contains__(self, x):
        return self.contains(x)


class Discrete(Space):
    """The integers 0 .. n-1."""

    def __init__(self, n, seed=None):
        super().__init__((), np.int64, seed)
        self.n = int(n)

    def sample(self, mask=None):
        if mask is None:
            return int(self._rng.integers(self.n))
        allowed = np.flatnonzero(np.asarray(mask))
        if allowed.size == 0:
            raise ValueError("sample: the mask allows no action")
        return int(self._rng.choice(allowed))

    def contains(self, x):
        if isinstance(x, np.ndarray):
            if x.shape != () or not np.issubdtype(x.dtype, np.integer):
                return False
            x = int(x)
        return isinstance(x, (int, np.integer)) and 0 <= x < self.n

    def __repr__(self):
        return f"Discrete({self.n})"


class MultiBinary(Space):
    """Arrays of 0/1 (int8) of length n."""

    def __init__(self, n, seed=None):
        super().__init__((int(n),), np.int8, seed)
        self.n = int(n)

    def sample(self, mask=None):
        return self._rng.integers(0, 2, size=self.shape, dtype=np.int8)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all((x == 0) | (x == 1)))

    def __repr__(self):
        return f"MultiBinary({self.n})"


class Box(Space):
    """Arrays of a shape with values in [low, high]."""

    def __init__(self, low, high, shape, dtype, seed=None):
        super().__init__(shape, dtype, seed)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)

    def sample(self, mask=None):
        if np.issubdtype(self.dtype, np.integer):
            return self._rng.integers(self.low, self.high, endpoint=True).astype(self.dtype)
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and x.dtype == self.dtype
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class MultiDiscrete(Space):
    """Arrays of integers, entry i in 0 .. nvec[i]-1 (a batch of Discrete spaces)."""

    def __init__(self, nvec, seed=None):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        super().__init__(self.nvec.shape, np.int64, seed)

    def sample(self, mask=None):
        return (self._rng.random(self.shape) * self.nvec).astype(np.int64)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.issubdtype(x.dtype, np.integer)
                and bool(np.all((x >= 0) & (x < self.nvec))))

    def __repr__(self):
        return f"MultiDiscrete({self.nvec.tolist()})"


class Dict(Space):
    """A dict of spaces, as PettingZoo's masked environments observe: {"observation": ...,
    "action_mask": ...}. ``contains`` asks for the same keys, each value in its space."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None
        self.seed(seed)

    def seed(self, seed=None):
        for i, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + i)
        return [seed]

    def sample(self, mask=None):
        return {key: space.sample() for key, space in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(space.contains(x[key]) for key, space in self.spaces.items()))

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {v!r}" for k, v in self.spaces.items()) + ")"


def batch(space, n):
    """The space of n stacked samples of `space`, as gymnasium.vector.utils.batch_space makes
    it: Discrete(k) -> MultiDiscrete([k] * n), MultiBinary and Box -> a Box with n rows."""
    if HAVE_GYMNASIUM:  # pragma: no cover
        from gymnasium.vector.utils import batch_space

        return batch_space(space, n)
    if isinstance(space, Discrete):
        return MultiDiscrete(np.full(n, space.n))
    if isinstance(space, MultiBinary):
        return Box(0, 1, (n, space.n), np.int8)
    return Box(space.low.flat[0], space.high.flat[0], (n, *space.shape), space.dtype)


def discrete(n):
    return _gym_spaces.Discrete(n) if HAVE_GYMNASIUM else Discrete(n)


def multi_binary(n):
    return _gym_spaces.MultiBinary(n) if HAVE_GYMNASIUM else MultiBinary(n)


def box(low, high, shape, dtype):
    return _gym_spaces.Box(low, high, shape, dtype) if HAVE_GYMNASIUM else Box(low, high, shape, dtype)


def dict_space(spaces):
    return _gym_spaces.Dict(spaces) if HAVE_GYMNASIUM else Dict(spaces)
