"""rookie's environments with Gymnasium's API (docs/python.md).

Every environment is a batch of copies stepped in C++ (``rookie._rookie.Batch``); a single
environment is a batch of one. ``make(id, **kwargs)`` builds one (``RookieEnv``, here), and
``make_vec(id, num_envs=N, **kwargs)`` a batched one (``rookie.vector.VecEnv``).

The contract, as Gymnasium's own environments keep it (Taxi-v3): every action of the action
space is accepted, and ``info["action_mask"]`` (int8) is advice. An action outside the mask is
handled by ``illegal_action``: "penalty" (the default: nothing moves, the domain's penalty
reward, the step counts towards the episode's limit), "terminate" (the episode ends, terminated,
with that reward) or "raise" (ValueError, nothing moves). ``info["illegal_action"]`` says when
a step's action was outside the mask.
"""

import warnings

import numpy as np

from . import _rookie
from . import spaces

if spaces.HAVE_GYMNASIUM:  # pragma: no cover - depends on the machine
    import gymnasium
    from gymnasium.envs.registration import EnvSpec

    _EnvBase = gymnasium.Env
else:
    _EnvBase = object

# What a step does with an action outside the mask (python/batch.hpp), the first the default.
ILLEGAL_ACTIONS = ("penalty", "terminate", "raise")
RENDER_MODES = ["ansi"]
SEED_LIMIT = 2 ** 64  # the C++ generators take 64-bit seeds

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
    options["illegal_action"] = ILLEGAL_ACTIONS[0]
    return options


def _check(env_id, options):
    """Each option's value within its choices (C++'s registry, and the views above)."""
    _choice("observation", options["observation"], _OBSERVATIONS[env_id])
    _choice("illegal_action", options["illegal_action"], ILLEGAL_ACTIONS)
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
    batch.illegal_action = options["illegal_action"]
    return batch, options


def _spaces_of(batch):
    if batch.obs_kind == "discrete":
        obs = spaces.discrete(batch.obs_count)
    elif batch.obs_kind == "bits":
        obs = spaces.multi_binary(batch.obs_shape[0])
    else:
        obs = spaces.box(0, 1, tuple(batch.obs_shape), np.uint8)
    return obs, spaces.discrete(batch.action_count)


# The reset option that starts an episode from a given state: KRK a FEN, grid and taxi a state
# id (the primitive observation).
START_OPTION = {"KRK-v0": "fen", "Grid-v0": "state", "Taxi-v0": "state"}


def start_text(env_id, value, where="reset"):
    """A start option's value as the C++ batch takes it (batch.hpp's reset_to)."""
    name = START_OPTION[env_id]
    if name == "fen":
        if not isinstance(value, str):
            raise ValueError(f"{where}: fen={value!r}: expected a FEN string")
        return value
    if not is_integer(value):
        raise ValueError(f"{where}: state={value!r}: expected an integer state id")
    return str(int(value))


def start_option(env_id, options, where="reset"):
    """The start in ``reset(options=...)``, or None: {"fen": FEN} for KRK, {"state": id} for
    grid and taxi."""
    options = dict(options or {})
    name = START_OPTION[env_id]
    start = options.pop(name, None)
    if options:
        raise ValueError(f"{where}: unknown options {sorted(options)} (only {name!r} is taken)")
    return start


def is_integer(x):
    """An integer and not a bool: int, numpy integers, 0-d integer arrays."""
    if isinstance(x, np.ndarray):
        return x.shape == () and np.issubdtype(x.dtype, np.integer)
    return isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_))


def check_seed(seed):
    """A seed as the C++ generators take it: None or an integer from 0 to 2**64 - 1."""
    if seed is None:
        return None
    if not is_integer(seed) or not 0 <= int(seed) < SEED_LIMIT:
        raise ValueError(f"seed={seed!r}: expected None or an integer from 0 to 2**64 - 1")
    return int(seed)


def check_action(action, n):
    """A single environment's action: an integer (Python, numpy, or a 0-d or one-element integer
    array); in range 0..n-1 is for the batch to check."""
    if type(action) is int or isinstance(action, np.integer):  # the common case, first
        return int(action)
    if isinstance(action, np.ndarray) and action.size == 1:
        action = action.reshape(())
    if not is_integer(action):
        raise TypeError(f"step: action {action!r} ({type(action).__name__}): expected an integer "
                        f"from 0 to {n - 1} (the action space is Discrete({n}))")
    return int(action)


def check_render_mode(render_mode):
    """None or "ansi". Another mode raises TypeError: what Stable-Baselines3 (make_vec_env, a
    string id given to an algorithm) catches before it makes the environment without one."""
    if render_mode not in (None, *RENDER_MODES):
        raise TypeError(f"render_mode={render_mode!r}: rookie's environments render text; expected "
                        "None or 'ansi'")
    return render_mode


def warn_no_render_mode(env_id):
    """Gymnasium's warning for render() without a render mode (render() then returns None)."""
    message = (f"render() was called without a render mode; make the environment with "
               f"render_mode='ansi', e.g. rookie.make({env_id!r}, render_mode='ansi')")
    if spaces.HAVE_GYMNASIUM:
        gymnasium.logger.warn(message)
    else:
        warnings.warn(message, stacklevel=3)


def spec_of(env_id, options, render_mode):  # pragma: no cover - with gymnasium only
    """The EnvSpec gymnasium.make would give, so that env.spec.make() and check_env's render
    and close checks work on an environment from rookie.make too."""
    kwargs = dict(options, render_mode=render_mode)
    return EnvSpec(id="rookie/" + env_id, entry_point=f"rookie.envs:{_CLASSES[env_id]}",
                   vector_entry_point=f"rookie.vector:{_CLASSES[env_id]}", kwargs=kwargs,
                   disable_env_checker=True, order_enforce=False)


def _strip(env_id):
    return env_id[len("rookie/"):] if env_id.startswith("rookie/") else env_id


class RookieEnv(_EnvBase):
    """One environment with Gymnasium's API.

    ``reset(seed=None, options=None) -> (obs, info)`` and ``step(action) -> (obs, reward,
    terminated, truncated, info)``. ``info["action_mask"]`` (int8) marks the actions offered
    and ``action_masks()`` (bool) gives the same for sb3-contrib's MaskablePPO. An action
    outside the mask is handled by ``illegal_action`` (module docstring). The same seed gives
    the same episode; ``copy.deepcopy`` and pickle keep the episode, the generator included.
    """

    metadata = {"render_modes": RENDER_MODES, "render_fps": 4}

    def __init__(self, env_id, render_mode=None, **kwargs):
        self.env_id = _strip(env_id)
        self.render_mode = check_render_mode(render_mode)
        self._batch, self.options = _batch(self.env_id, 1, kwargs)
        self.observation_space, self.action_space = _spaces_of(self._batch)
        self._over = True
        if spaces.HAVE_GYMNASIUM:  # pragma: no cover
            self.spec = spec_of(self.env_id, self.options, render_mode)

    def _observation(self):
        obs = self._batch.observation()
        return int(obs[0]) if self._batch.obs_kind == "discrete" else obs[0]

    def _info(self):
        info = {"action_mask": self._batch.action_mask(True)[0],
                "steps": int(self._batch.steps()[0])}
        if self._batch.obs_kind == "bits":
            info["rstate"] = int(self._batch.keys()[0])
        return info

    def reset(self, *, seed=None, options=None):
        """Starts an episode: a random start, or the one of ``options``: {"fen": FEN} for KRK (a
        FEN of the board's size, white to move with the rook), {"state": id} for the grid (the
        agent off the goal) and the taxi (the passenger not at the destination). A bad start or
        seed raises ValueError and changes nothing."""
        seed = check_seed(seed)
        start = start_option(self.env_id, options)
        if start is not None:
            self._batch.reset_to(0, start_text(self.env_id, start))  # first: a bad one changes nothing
        if spaces.HAVE_GYMNASIUM:  # pragma: no cover
            super().reset(seed=seed)
        if seed is not None:
            self._batch.seed(0, seed)
        if start is None:
            self._batch.reset(0)
        self._over = False
        return self._observation(), self._info()

    def step(self, action):
        action = check_action(action, self._batch.action_count)
        if self._over:
            raise RuntimeError("step: the episode is over (or never started); call reset() first")
        self._batch.step(np.array([action], dtype=np.int64), "off")
        terminated = bool(self._batch.terminated()[0])
        truncated = bool(self._batch.truncated()[0])
        self._over = terminated or truncated
        info = self._info()
        info["success"] = bool(self._batch.success()[0])
        info["illegal_action"] = bool(self._batch.illegal()[0])
        return (self._observation(), float(self._batch.reward()[0]), terminated, truncated, info)

    def action_masks(self):
        """The actions offered here, as bools (sb3-contrib's MaskablePPO calls this)."""
        return self._batch.action_mask()[0]

    def render(self):
        """The text of the state (a FEN for KRK, the map for the taxi) when render_mode is
        "ansi"; without a render mode, Gymnasium's warning and None."""
        if self.render_mode is None:
            warn_no_render_mode(self.env_id)
            return None
        return self._batch.render(0)

    def close(self):
        pass

    def __getstate__(self):
        state = dict(self.__dict__)
        state["_batch"] = self._batch.snapshot(0)
        return state

    def __setstate__(self, state):
        state = dict(state)
        snapshot = state.pop("_batch")
        self.__dict__.update(state)
        self._batch, _ = _batch(self.env_id, 1, self.options)
        self._batch.restore(0, snapshot)


class KrkEnv(RookieEnv):
    def __init__(self, render_mode=None, **kwargs):
        super().__init__("KRK-v0", render_mode, **kwargs)


class GridEnv(RookieEnv):
    def __init__(self, render_mode=None, **kwargs):
        super().__init__("Grid-v0", render_mode, **kwargs)


class TaxiEnv(RookieEnv):
    def __init__(self, render_mode=None, **kwargs):
        super().__init__("Taxi-v0", render_mode, **kwargs)


# Each id's class here (entry_point) and in rookie.vector (vector_entry_point).
_CLASSES = {"KRK-v0": "KrkEnv", "Grid-v0": "GridEnv", "Taxi-v0": "TaxiEnv"}


def make(env_id, **kwargs):
    """An environment by id: ``KRK-v0``, ``Grid-v0`` or ``Taxi-v0`` (``rookie/`` optional)."""
    return RookieEnv(env_id, **kwargs)


def make_vec(env_id, num_envs=1, **kwargs):
    """A batch of ``num_envs`` copies of an environment, stepped in C++ (rookie.vector.VecEnv)."""
    from .vector import VecEnv

    return VecEnv(env_id, num_envs, **kwargs)


def register():
    """Registers the environments with gymnasium, when it is importable: ``rookie/KRK-v0``,
    ``rookie/Grid-v0`` and ``rookie/Taxi-v0``, with vector entry points (gymnasium.make_vec)."""
    if not spaces.HAVE_GYMNASIUM:  # pragma: no cover
        return False
    for env_id, cls in _CLASSES.items():  # pragma: no cover
        name = "rookie/" + env_id
        if name not in gymnasium.envs.registry:
            gymnasium.register(id=name, entry_point=f"rookie.envs:{cls}",
                               vector_entry_point=f"rookie.vector:{cls}")
    return True  # pragma: no cover
