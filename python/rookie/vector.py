"""N copies of an environment stepped together in C++, with Gymnasium 1.x's vector API
(docs/python.md): a ``gymnasium.vector.VectorEnv`` when gymnasium is importable.

Autoreset (``autoreset_mode``, as in ``metadata["autoreset_mode"]``):
- "next_step" (the default, Gymnasium's; the only mode of Gymnasium 1.0): a copy whose episode
  ended starts the next one at its next step, whose action is ignored; that step returns the
  new start, reward 0, neither terminated nor truncated.
- "same_step": the new episode starts in the step that ended the last one. The step returns the
  new start; the ended episode's last observation is in ``info["final_obs"]`` and its info in
  ``info["final_info"]``, where ``info["_final_obs"]`` is true.

Every info key ``k`` comes with ``info["_k"]``, which copies have it (all of them, but for the
final ones). ``reset(seed=s)`` seeds copy i with ``s + i`` (a list gives each copy its own), so
copy i replays ``rookie.make(id).reset(seed=s + i)``.
"""

import numpy as np

from . import envs, spaces

if spaces.HAVE_GYMNASIUM:  # pragma: no cover - depends on the machine
    import gymnasium

    _VectorBase = gymnasium.vector.VectorEnv
    try:  # Gymnasium 1.1 and later name the modes
        from gymnasium.vector import AutoresetMode as _AutoresetMode
    except ImportError:
        _AutoresetMode = None
else:
    _VectorBase = object
    _AutoresetMode = None

AUTORESET_MODES = {"next_step": "NextStep", "same_step": "SameStep"}


def _autoreset_mode(mode):
    """"next_step" or "same_step", from those names, Gymnasium's ("NextStep", "SameStep") or
    its AutoresetMode."""
    name = getattr(mode, "value", mode)
    for ours, theirs in AUTORESET_MODES.items():
        if name in (ours, theirs):
            return ours
    raise ValueError(f"autoreset_mode={mode!r}: expected 'next_step' or 'same_step' "
                     "('disabled' is not offered)")


def _metadata_mode(mode):
    return _AutoresetMode(AUTORESET_MODES[mode]) if _AutoresetMode else mode


def _with_masks(info, present):
    """Gymnasium's vector info: each key k with "_k", which copies have it (`present`, shared
    and read-only when every copy has the key)."""
    for key in list(info):
        info["_" + key] = present
    return info


class VecEnv(_VectorBase):
    """``num_envs`` copies of one environment (``rookie.make_vec``), numpy arrays in and out."""

    def __init__(self, env_id, num_envs=1, render_mode=None, autoreset_mode="next_step",
                 **kwargs):
        if not envs.is_integer(num_envs) or num_envs < 1:
            raise ValueError(f"num_envs={num_envs!r}: expected a positive integer")
        self.env_id = envs._strip(env_id)
        self.num_envs = int(num_envs)
        self.render_mode = envs.check_render_mode(render_mode)
        self._mode = _autoreset_mode(autoreset_mode)
        self.metadata = {"render_modes": envs.RENDER_MODES, "render_fps": 4,
                         "autoreset_mode": _metadata_mode(self._mode)}
        self._batch, self.options = envs._batch(self.env_id, self.num_envs, kwargs)
        self.single_observation_space, self.single_action_space = envs._spaces_of(self._batch)
        self.observation_space = spaces.batch(self.single_observation_space, self.num_envs)
        self.action_space = spaces.batch(self.single_action_space, self.num_envs)
        self.action_count = self._batch.action_count
        self._every = np.ones(self.num_envs, dtype=bool)  # the "_k" of keys all copies have
        self._every.setflags(write=False)

    @property
    def autoreset_mode(self):
        return self.metadata["autoreset_mode"]

    def _info(self):
        info = {"action_mask": self._batch.action_mask(True), "steps": self._batch.steps()}
        if self._batch.obs_kind == "bits":
            info["rstate"] = self._batch.keys()
        return info

    def _seeds(self, seed):
        if seed is None or envs.is_integer(seed):
            seed = envs.check_seed(seed)
            if seed is not None and seed + self.num_envs > envs.SEED_LIMIT:
                raise ValueError(f"seed={seed}: copy i takes seed + i, which must stay under 2**64")
            return [None if seed is None else seed + i for i in range(self.num_envs)]
        seeds = list(seed)
        if len(seeds) != self.num_envs:
            raise ValueError(f"seed: {len(seeds)} seeds for {self.num_envs} environments")
        return [envs.check_seed(s) for s in seeds]

    def _starts(self, options):
        start = envs.start_option(self.env_id, options)
        if start is None:
            return [None] * self.num_envs
        starts = list(start) if isinstance(start, (list, tuple, np.ndarray)) else \
            [start] * self.num_envs
        if len(starts) != self.num_envs:
            raise ValueError(f"reset: {len(starts)} starts for {self.num_envs} environments")
        return [envs.start_text(self.env_id, s) for s in starts]

    def reset(self, *, seed=None, options=None):
        """Starts every copy: seeds as above; ``options`` as the single environment's, a start
        for every copy or a list of one per copy. Bad seeds or starts change nothing."""
        seeds, starts = self._seeds(seed), self._starts(options)
        if starts[0] is not None:  # every start checked before any copy changes
            probe = envs._batch(self.env_id, 1, self.options)[0]
            for text in starts:
                probe.reset_to(0, text)
        if spaces.HAVE_GYMNASIUM and envs.is_integer(seed):  # pragma: no cover
            super().reset(seed=int(seed))
        for i in range(self.num_envs):
            if starts[i] is not None:
                self._batch.reset_to(i, starts[i])
            if seeds[i] is not None:
                self._batch.seed(i, seeds[i])
            if starts[i] is None:
                self._batch.reset(i)
        return self._batch.observation(), _with_masks(self._info(), self._every)

    def step(self, actions):
        """One step of every copy: ``actions`` an integer array of num_envs actions."""
        if type(actions) is not np.ndarray:
            actions = np.asarray(actions)
        if actions.dtype.kind not in "iu":
            raise TypeError(f"step: actions of dtype {actions.dtype}: expected integers "
                            f"(an int array of {self.num_envs} actions)")
        b, every = self._batch, self._every
        b.step(actions, self._mode)  # the binding casts integer dtypes to int64
        terminated, truncated = b.terminated(), b.truncated()
        info = {"action_mask": b.action_mask(True), "_action_mask": every,
                "steps": b.steps(), "_steps": every, "success": b.success(), "_success": every,
                "illegal_action": b.illegal(), "_illegal_action": every}
        if b.obs_kind == "bits":
            info["rstate"], info["_rstate"] = b.keys(), every
        if self._mode == "same_step":
            done = terminated | truncated
            if done.any():
                self._final(info, done)
        return b.observation(), b.reward(), terminated, truncated, info

    def _final(self, info, done):
        """Same-step autoreset: the ended episodes' last observation and info under final_obs
        and final_info; the step's own info is the new episodes' start."""
        final = {key: info[key].copy() for key in ("steps", "success", "illegal_action")}
        info["final_obs"], info["_final_obs"] = self._batch.final_observation(), done.copy()
        info["final_info"] = _with_masks(final, done.copy())
        info["_final_info"] = done.copy()
        info["steps"][done] = 0
        info["success"][done] = False
        info["illegal_action"][done] = False

    def action_masks(self):
        """The actions each copy offers, num_envs x actions bools (sb3-contrib's convention)."""
        return self._batch.action_mask()

    def render(self, i=None):
        """Copy i's text when i is given (whatever the render mode); else, with render_mode
        "ansi", a tuple of every copy's text (Gymnasium's), and without one a warning and None."""
        if i is not None:
            return self._batch.render(i)
        if self.render_mode is None:
            envs.warn_no_render_mode(self.env_id)
            return None
        return tuple(self._batch.render(k) for k in range(self.num_envs))

    def close(self, **kwargs):
        self.closed = True

    def __getstate__(self):
        state = dict(self.__dict__)
        state["_batch"] = [self._batch.snapshot(i) for i in range(self.num_envs)]
        return state

    def __setstate__(self, state):
        state = dict(state)
        snapshots = state.pop("_batch")
        self.__dict__.update(state)
        self._batch, _ = envs._batch(self.env_id, self.num_envs, self.options)
        for i, text in enumerate(snapshots):
            self._batch.restore(i, text)


class KrkEnv(VecEnv):
    """rookie/KRK-v0's vector entry point (gymnasium.make_vec)."""

    def __init__(self, num_envs=1, **kwargs):
        super().__init__("KRK-v0", num_envs, **kwargs)


class GridEnv(VecEnv):
    """rookie/Grid-v0's vector entry point."""

    def __init__(self, num_envs=1, **kwargs):
        super().__init__("Grid-v0", num_envs, **kwargs)


class TaxiEnv(VecEnv):
    """rookie/Taxi-v0's vector entry point."""

    def __init__(self, num_envs=1, **kwargs):
        super().__init__("Taxi-v0", num_envs, **kwargs)
