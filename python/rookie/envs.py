"""rookie's environments with Gymnasium's API (docs/python.md).

Every environment is a batch of copies stepped in C++ (``rookie._rookie.Batch``); a single
environment is a batch of one. ``make(id, **kwargs)`` builds one, ``make_vec(id, num_envs=N,
**kwargs)`` a batched one.
"""

import numpy as np

from . import _rookie
from . import spaces

if spaces.HAVE_GYMNASIUM:  # pragma: no cover - depends on the machine
    import gymnasium

    _EnvBase = gymnasium.Env
else:
    _EnvBase = object

# The domains of rookie's registry (experiments/registry.hpp) by their Gymnasium ids, with
# their environment options as data: names, defaults and choices come from C++.
_DOMAINS = {d["gym_id"]: d for d in _rookie.domains()}
IDS = tuple(_DOMAINS)

# What each environment adds to its domain's options: the view it observes, the first the
# default (KRK: the relational view or the board planes; grid and taxi: the primitive state or
# the relational one).
_OBSERVATIONS = {"KRK-v0": ("relational", "board"), "Grid-v0": ("primitive", "relational"),
                 "Taxi-v0": ("primitive", "relational")}


def _choice(name, value, allowed):
    # Numeric choices (KRK's board sizes) take integers only: not 12.0, "12" or True.
    integer = isinstance(value, (int, np.integer)) and not isinstance(value, bool)
    if value not in allowed or (all(isinstance(a, int) for a in allowed) and not integer):
        raise ValueError(f"{name}={value!r}: expected one of {', '.join(map(repr, allowed))}")
    return value


def _python_value(env_id, name, text):
    """A default from C++'s text as the Python option takes it: KRK's size 8, the grid's (5, 5)."""
    if name == "size":
        return int(text) if env_id == "KRK-v0" else tuple(int(v) for v in text.split("x"))
    return text


def defaults(env_id):
    """The options of an environment id and their defaults, as ``make`` takes them."""
    env_id = _strip(env_id)
    if env_id not in _DOMAINS:
        raise ValueError(f"unknown environment {env_id!r}: expected one of {', '.join(IDS)} "
                         "(or with the prefix 'rookie/')")
    options = {"observation": _OBSERVATIONS[env_id][0]}
    for p in _DOMAINS[env_id]["parameters"]:
        options[p["name"]] = _python_value(env_id, p["name"], p["default"])
    return options


def _check(env_id, options):
    """Each option's value within its choices (C++'s registry, and the views above)."""
    _choice("observation", options["observation"], _OBSERVATIONS[env_id])
    for p in _DOMAINS[env_id]["parameters"]:
        if p["choices"]:
            _choice(p["name"], options[p["name"]],
                    tuple(_python_value(env_id, p["name"], c) for c in p["choices"]))
    if env_id == "Grid-v0":
        size = options["size"]
        if (not isinstance(size, (tuple, list)) or len(size) != 2
                or not all(isinstance(v, (int, np.integer)) for v in size)):
            raise ValueError(f"size={size!r}: expected (width, height), two integers")


def _batch(env_id, num_envs, kwargs):
    """The C++ batch for an id and its options, and the options as understood."""
    kwargs = dict(kwargs)
    kwargs.pop("render_mode", None)
    options = defaults(env_id)
    for key in kwargs:
        if key not in options:
            raise TypeError(f"{env_id}: unexpected option {key!r} (options: "
                            f"{', '.join(options)}, render_mode)")
    options.update(kwargs)
    _check(env_id, options)
    relational = options["observation"] == "relational"
    if env_id == "KRK-v0":
        options["size"] = int(options["size"])
        batch = _rookie.make_krk(num_envs, options["observation"], options["defender"],
                                 options["size"])
    elif env_id == "Grid-v0":
        size = options["size"]
        batch = _rookie.make_grid(num_envs, int(size[0]), int(size[1]), relational)
    else:
        batch = _rookie.make_taxi(num_envs, str(options["variant"]), relational)
    return batch, options


def _spaces_of(batch):
    if batch.obs_kind == "discrete":
        obs = spaces.discrete(batch.obs_count)
    elif batch.obs_kind == "bits":
        obs = spaces.multi_binary(batch.obs_shape[0])
    else:
        obs = spaces.box(0, 1, tuple(batch.obs_shape), np.uint8)
    return obs, spaces.discrete(batch.action_count)


def _start_option(env_id, options):
    """The FEN of ``reset(options={"fen": ...})`` (KRK only), or None."""
    options = dict(options or {})
    fen = options.pop("fen", None) if env_id == "KRK-v0" else None
    if options:
        taken = "only 'fen' is taken" if env_id == "KRK-v0" else "none are taken"
        raise ValueError(f"reset: unknown options {sorted(options)} ({taken})")
    if fen is not None and not isinstance(fen, str):
        raise ValueError(f"reset: fen={fen!r}: expected a FEN string")
    return fen


def _strip(env_id):
    return env_id[len("rookie/"):] if env_id.startswith("rookie/") else env_id


class RookieEnv(_EnvBase):
    """One environment with Gymnasium's API.

    ``reset(seed=None, options=None) -> (obs, info)`` and ``step(action) -> (obs, reward,
    terminated, truncated, info)``; ``info["action_mask"]`` marks the actions offered (an
    action outside it raises ValueError). The same seed gives the same episode.
    """

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    def __init__(self, env_id, render_mode=None, **kwargs):
        self.env_id = _strip(env_id)
        if render_mode not in (None, "ansi"):
            raise ValueError(f"render_mode={render_mode!r}: expected None or 'ansi'")
        self.render_mode = render_mode
        self._batch, self.options = _batch(self.env_id, 1, kwargs)
        self.observation_space, self.action_space = _spaces_of(self._batch)
        self._over = True

    def _observation(self):
        obs = self._batch.observation()
        return int(obs[0]) if self._batch.obs_kind == "discrete" else obs[0]

    def _info(self):
        info = {"action_mask": self._batch.action_mask()[0],
                "steps": int(self._batch.steps()[0])}
        if self._batch.obs_kind == "bits":
            info["rstate"] = int(self._batch.keys()[0])
        return info

    def reset(self, *, seed=None, options=None):
        """Starts an episode: a random start, or for KRK ``options={"fen": fen}``, that position
        (a FEN of the board's size, white to move with the rook; ValueError otherwise)."""
        if spaces.HAVE_GYMNASIUM:
            super().reset(seed=seed)
        fen = _start_option(self.env_id, options)
        if seed is not None and (not isinstance(seed, (int, np.integer)) or seed < 0):
            raise ValueError(f"seed={seed!r}: expected a non-negative integer")
        if fen is not None:
            self._batch.reset_to(0, fen)  # first: a bad FEN changes nothing
        if seed is not None:
            self._batch.seed(0, int(seed))
        if fen is None:
            self._batch.reset(0)
        self._over = False
        return self._observation(), self._info()

    def step(self, action):
        if self._over:
            raise RuntimeError("step: the episode is over (or never started); call reset() first")
        self._batch.step(np.array([int(action)], dtype=np.int64), False)
        terminated = bool(self._batch.terminated()[0])
        truncated = bool(self._batch.truncated()[0])
        self._over = terminated or truncated
        info = self._info()
        info["success"] = bool(self._batch.success()[0])
        return (self._observation(), float(self._batch.reward()[0]), terminated, truncated, info)

    def render(self):
        text = self._batch.render(0)
        return text if self.render_mode == "ansi" else print(text)

    def close(self):
        pass


class KrkEnv(RookieEnv):
    def __init__(self, render_mode=None, **kwargs):
        super().__init__("KRK-v0", render_mode, **kwargs)


class GridEnv(RookieEnv):
    def __init__(self, render_mode=None, **kwargs):
        super().__init__("Grid-v0", render_mode, **kwargs)


class TaxiEnv(RookieEnv):
    def __init__(self, render_mode=None, **kwargs):
        super().__init__("Taxi-v0", render_mode, **kwargs)


class VecEnv:
    """N copies stepped together in C++, numpy in and out (Gymnasium's vector API).

    An episode that ends is reset in the same step (autoreset); its last observation is in
    ``info["final_observation"]`` where ``info["_final_observation"]`` is True.
    ``reset(seed=s)`` seeds copy i with s + i.
    """

    def __init__(self, env_id, num_envs, **kwargs):
        if not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs={num_envs!r}: expected a positive integer")
        self.env_id = _strip(env_id)
        self.num_envs = int(num_envs)
        self._batch, self.options = _batch(self.env_id, self.num_envs, kwargs)
        self.single_observation_space, self.single_action_space = _spaces_of(self._batch)
        self.action_count = self._batch.action_count

    def _info(self):
        info = {"action_mask": self._batch.action_mask(), "steps": self._batch.steps()}
        if self._batch.obs_kind == "bits":
            info["rstate"] = self._batch.keys()
        return info

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError(f"reset: unknown options {sorted(options)} (none are taken)")
        for i in range(self.num_envs):
            if seed is not None:
                self._batch.seed(i, int(seed) + i)
            self._batch.reset(i)
        return self._batch.observation(), self._info()

    def step(self, actions):
        self._batch.step(np.asarray(actions, dtype=np.int64), True)
        terminated = self._batch.terminated()
        truncated = self._batch.truncated()
        info = self._info()
        info["success"] = self._batch.success()
        done = terminated | truncated
        if done.any():
            info["final_observation"] = self._batch.final_observation()
            info["_final_observation"] = done
        return self._batch.observation(), self._batch.reward(), terminated, truncated, info

    def render(self, i=0):
        return self._batch.render(i)

    def close(self):
        pass


def make(env_id, **kwargs):
    """An environment by id: ``KRK-v0``, ``Grid-v0`` or ``Taxi-v0`` (``rookie/`` optional)."""
    return RookieEnv(env_id, **kwargs)


def make_vec(env_id, num_envs=1, **kwargs):
    """A batch of ``num_envs`` copies of an environment, stepped in C++."""
    return VecEnv(env_id, num_envs, **kwargs)


def register():
    """Registers the environments with gymnasium, when it is importable."""
    if not spaces.HAVE_GYMNASIUM:  # pragma: no cover
        return False
    for env_id, cls in (("KRK-v0", "KrkEnv"), ("Grid-v0", "GridEnv"), ("Taxi-v0", "TaxiEnv")):
        name = "rookie/" + env_id
        if name not in gymnasium.envs.registry:
            gymnasium.register(id=name, entry_point=f"rookie.envs:{cls}")
    return True
