"""rookie's batches as a Stable-Baselines3 ``VecEnv`` (docs/python.md). Importable only when
stable_baselines3 is.

    from stable_baselines3.common.vec_env import VecMonitor
    from sb3_contrib import MaskablePPO
    from rookie.sb3 import RookieVecEnv

    env = VecMonitor(RookieVecEnv("KRK-v0", num_envs=8))
    MaskablePPO("MlpPolicy", env, seed=0).learn(10_000)

SB3's conventions, which differ from Gymnasium's vector API: ``reset()`` returns only the
observations (the seeds set by ``seed()`` are used once); ``step`` returns ``(obs, rewards,
dones, infos)`` with ``dones = terminated | truncated`` and ``infos`` a list of dicts; an episode
that ends is reset in the same step, its last observation in ``infos[i]["terminal_observation"]``
and ``infos[i]["TimeLimit.truncated"]`` true when it was cut by the step limit (KRK's fifty-move
rule) rather than ended. ``env_method("action_masks")`` gives each copy's mask (sb3-contrib).
"""

import numpy as np

try:
    from stable_baselines3.common.vec_env import VecEnv as _SB3VecEnv
except ImportError as e:  # pragma: no cover - depends on the machine
    raise ImportError("rookie.sb3 needs stable_baselines3 (pip install stable-baselines3); "
                      "rookie.make and rookie.make_vec work without it") from e

from . import envs


class RookieVecEnv(_SB3VecEnv):
    """``num_envs`` copies of a rookie environment stepped in C++, as an SB3 VecEnv. The
    options are ``rookie.make``'s (``illegal_action`` included)."""

    def __init__(self, env_id, num_envs=1, render_mode=None, **kwargs):
        if not envs.is_integer(num_envs) or num_envs < 1:
            raise ValueError(f"num_envs={num_envs!r}: expected a positive integer")
        self.env_id = envs._strip(env_id)
        self.render_mode = envs.check_render_mode(render_mode)
        self._batch, self.options = envs._batch(self.env_id, int(num_envs), kwargs)
        obs_space, action_space = envs._spaces_of(self._batch)
        self._actions = None
        self.num_envs = int(num_envs)  # before SB3's __init__, which calls get_attr
        super().__init__(self.num_envs, obs_space, action_space)

    def reset(self):
        for i in range(self.num_envs):
            seed = envs.check_seed(self._seeds[i])
            start = envs.start_option(self.env_id, self._options[i])
            if start is not None:
                self._batch.reset_to(i, envs.start_text(self.env_id, start))
            if seed is not None:
                self._batch.seed(i, seed)
            if start is None:
                self._batch.reset(i)
        self._reset_seeds()
        self._reset_options()
        self.reset_infos = [self._copy_info(i) for i in range(self.num_envs)]
        return self._batch.observation()

    def _copy_info(self, i):
        info = {"action_mask": self._batch.action_mask(True)[i]}
        if self._batch.obs_kind == "bits":
            info["rstate"] = int(self._batch.keys()[i])
        return info

    def step_async(self, actions):
        actions = np.asarray(actions)
        if actions.dtype.kind not in "iu":
            raise TypeError(f"step: actions of dtype {actions.dtype}: expected integers")
        self._actions = actions.reshape(self.num_envs).astype(np.int64)

    def step_wait(self):
        self._batch.step(self._actions, "same_step")
        terminated, truncated = self._batch.terminated(), self._batch.truncated()
        dones = terminated | truncated
        steps, success, illegal = self._batch.steps(), self._batch.success(), self._batch.illegal()
        final = self._batch.final_observation() if dones.any() else None
        infos = []
        for i in range(self.num_envs):
            info = self._copy_info(i)
            info.update(steps=int(steps[i]), success=bool(success[i]),
                        illegal_action=bool(illegal[i]))
            if dones[i]:
                info["terminal_observation"] = final[i]
                info["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
            infos.append(info)
        return (self._batch.observation(), self._batch.reward().astype(np.float32), dones,
                infos)

    def action_masks(self):
        """num_envs x actions bools: the actions each copy offers."""
        return self._batch.action_mask()

    def close(self):
        pass

    def render(self, mode=None):
        mode = mode or self.render_mode
        if mode != "ansi":
            envs.warn_no_render_mode(self.env_id)
            return None
        return "\n".join(self._batch.render(i) for i in range(self.num_envs))

    def _indices(self, indices):
        if indices is None:
            return range(self.num_envs)
        return [indices] if isinstance(indices, int) else list(indices)

    def get_attr(self, attr_name, indices=None):
        """The attribute of the environment for each copy: the batch's own (render_mode,
        options, action_masks, ...), which every copy shares."""
        return [getattr(self, attr_name) for _ in self._indices(indices)]

    def set_attr(self, attr_name, value, indices=None):
        setattr(self, attr_name, value)

    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        """``action_masks`` gives copy i's mask, ``render`` copy i's text; other methods are
        the batch's, called once for each copy."""
        rows = self._indices(indices)
        if method_name == "action_masks":
            masks = self._batch.action_mask()
            return [masks[i] for i in rows]
        if method_name == "render":
            return [self._batch.render(i) for i in rows]
        method = getattr(self, method_name)
        return [method(*method_args, **method_kwargs) for _ in rows]

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False for _ in self._indices(indices)]
