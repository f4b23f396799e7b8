"""KRK with two agents, white and black, in PettingZoo's AEC API (docs/python.md, "Two agents").

``rookie.aec.env(size=8, observation="relational", illegal_action="terminate",
render_mode=None)`` gives one environment (``KrkAecEnv``); the C++ game is
``rookie._rookie.KrkGame`` (python/krk_game.hpp). When pettingzoo is importable the class
derives from ``pettingzoo.AECEnv`` and its spaces are gymnasium's; without it, a small base of
the same methods (``last``, ``agent_iter``, ``num_agents``, ...) and rookie's own spaces.

- Agents: ``"white"`` (king and rook, moves first) and ``"black"`` (the lone king).
- Observations: ``{"observation": view, "action_mask": int8 mask}``, as PettingZoo's classic
  chess observes; the mask is 1 on the legal actions of the agent to move and all 0 for the
  other agent and once the game is over.
- White's actions are KRK-v0's (27 r-actions, or the board view's 2 n^2 moves); black's are
  the 8 king steps, 0 north (up a rank) then clockwise to 7 north-west, in both views.
- Rewards are zero-sum: white gets KRK-v0's rewards (+1 mate; -1 stalemate, the rook taken,
  the fifty-move rule; 0 otherwise), on the step that ends the game, and black the negative.
- An action outside the mask: ``illegal_action="terminate"`` (the default) ends the game there,
  -1 for the agent that played it and +1 for the other; ``"raise"`` raises ValueError and
  nothing moves.
"""

import warnings

import numpy as np

from . import _rookie
from . import envs
from . import spaces

try:  # pragma: no cover - depends on the machine
    import pettingzoo as _pettingzoo
except ImportError:  # not a Debian package
    _pettingzoo = None

HAVE_PETTINGZOO = _pettingzoo is not None

AGENTS = ("white", "black")
OBSERVATIONS = ("relational", "board")
ILLEGAL_ACTIONS = ("terminate", "raise")
# Black's actions, the king steps by index (python/krk_game.hpp's KingSteps).
BLACK_STEPS = ("north", "north-east", "east", "south-east", "south", "south-west", "west",
               "north-west")
# Black's relations in the relational view, bit i of its observation (domains/krk/defender.hpp).
BLACK_RELATIONS = tuple(_rookie.black_relation_names())
# How a game can end (infos' "ending"), and which of them truncate rather than terminate.
ENDINGS = ("mate", "stalemate", "rook taken", "fifty-move rule", "illegal action")
TRUNCATING = ("fifty-move rule",)


def _sizes():
    """KRK's board sizes, from the C++ registry (the same choices as KRK-v0's size)."""
    for p in envs._DOMAINS["KRK-v0"]["parameters"]:
        if p["name"] == "size":
            return tuple(int(c) for c in p["choices"])
    raise AssertionError("the registry's KRK has no size")  # pragma: no cover


class _AECBase:
    """What pettingzoo.AECEnv gives an environment, for when pettingzoo is not importable:
    the same methods, as PettingZoo 1.26's pettingzoo/utils/env.py defines them."""

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def agent_iter(self, max_iter=2 ** 63):
        """Yields agent_selection while agents are left, at most max_iter times."""
        while self.agents and max_iter > 0:
            max_iter -= 1
            yield self.agent_selection

    def last(self, observe=True):
        """(observation, cumulative reward, terminated, truncated, info) of agent_selection."""
        agent = self.agent_selection
        observation = self.observe(agent) if observe else None
        return (observation, self._cumulative_rewards[agent], self.terminations[agent],
                self.truncations[agent], self.infos[agent])

    @property
    def unwrapped(self):
        return self

    def __str__(self):
        return self.metadata.get("name", type(self).__name__)


_Base = _pettingzoo.AECEnv if HAVE_PETTINGZOO else _AECBase


class KrkAecEnv(_Base):
    """KRK with two agents in PettingZoo's AEC API (module docstring). The same seed and the same
    actions give the same episode; ``reset(seed=s)`` draws the start KRK-v0's ``reset(seed=s)``
    draws on the same board."""

    metadata = {"name": "rookie_krk_v0", "render_modes": list(envs.RENDER_MODES),
                "is_parallelizable": False, "render_fps": 4}

    def __init__(self, size=8, observation="relational", illegal_action="terminate",
                 render_mode=None):
        super().__init__()
        self.size = envs._choice("size", size, _sizes())
        self.observation = envs._choice("observation", observation, OBSERVATIONS)
        self.illegal_action = envs._choice("illegal_action", illegal_action, ILLEGAL_ACTIONS)
        self.render_mode = envs.check_render_mode(render_mode)
        self._game = _rookie.KrkGame(int(size), observation)
        self.possible_agents = list(AGENTS)
        self.observation_spaces, self.action_spaces = {}, {}
        for i, agent in enumerate(AGENTS):
            n = self._game.action_count(i)
            self.action_spaces[agent] = spaces.discrete(n)
            self.observation_spaces[agent] = spaces.dict_space({
                "observation": self._view_space(i),
                "action_mask": spaces.box(0, 1, (n,), np.int8)})
        self.agents = []
        self.rewards, self._cumulative_rewards = {}, {}
        self.terminations, self.truncations, self.infos = {}, {}, {}
        self.agent_selection = None
        self._skip_agent_selection = None
        self._ending = None

    def _view_space(self, i):
        shape = tuple(self._game.obs_shape(i))
        if self.observation == "relational":
            return spaces.multi_binary(shape[0])
        return spaces.box(0, 1, shape, np.uint8)

    def observation_space(self, agent):
        return self.observation_spaces[self._check_agent(agent)]

    def action_space(self, agent):
        return self.action_spaces[self._check_agent(agent)]

    def _check_agent(self, agent):
        if agent not in AGENTS:
            raise ValueError(f"unknown agent {agent!r}: expected 'white' or 'black'")
        return agent

    # ---- Episodes ----------------------------------------------------------------------------

    def reset(self, seed=None, options=None):
        """Starts an episode: a start drawn from the generator (seeded by ``seed``), or the one
        of ``options={"fen": FEN}`` (a FEN of the board's size, white to move, the rook on the
        board). A bad seed or start raises ValueError and changes nothing. Other option keys are
        ignored with a warning: PettingZoo's api_test resets with ``options={"options": 1}``."""
        seed = envs.check_seed(seed)
        fen = self._start_option(options)
        if fen is not None:
            self._game.reset_to(envs.start_text("KRK-v0", fen))  # first: a bad one changes nothing
        if seed is not None:
            self._game.seed(seed)
        if fen is None:
            self._game.reset()
        self.agents = list(AGENTS)
        self.rewards = {a: 0.0 for a in AGENTS}
        self._cumulative_rewards = {a: 0.0 for a in AGENTS}
        self.terminations = {a: False for a in AGENTS}
        self.truncations = {a: False for a in AGENTS}
        self._ending = None
        self._update_infos()
        self.agent_selection = AGENTS[0]
        self._skip_agent_selection = None

    @staticmethod
    def _start_option(options):
        if options is None:
            return None
        if not isinstance(options, dict):
            raise ValueError(f"reset: options={options!r}: expected None or a dict")
        unknown = sorted(k for k in options if k != "fen")
        if unknown:
            warnings.warn(f"reset: options {unknown} ignored (only 'fen' is taken)", stacklevel=3)
        return options.get("fen")

    def observe(self, agent):
        """The agent's view ("observation") and its mask ("action_mask", int8)."""
        i = AGENTS.index(self._check_agent(agent))
        mask = self._game.mask(i)
        if self._ending is not None:
            mask[:] = 0
        return {"observation": self._game.observe(i), "action_mask": mask}

    def step(self, action):
        """Plays ``action`` for agent_selection; ``None`` is the dead step of an agent that is
        terminated or truncated, which removes it from ``agents``."""
        if not self.agents:
            raise RuntimeError("step: the episode is over (or never started); call reset() first")
        agent = self.agent_selection
        if self.terminations[agent] or self.truncations[agent]:
            return self._dead_step(agent, action)
        i = AGENTS.index(agent)
        n = self._game.action_count(i)
        if action is None:
            raise ValueError(f"step: None is the dead step, but {agent} is to move: expected an "
                             f"integer from 0 to {n - 1}")
        action = envs.check_action(action, n)
        if not 0 <= action < n:
            raise ValueError(f"step: action {action} is out of range: {agent}'s action space is "
                             f"Discrete({n})")
        legal = bool(self._game.mask(i)[action])
        if not legal and self.illegal_action == "raise":
            raise ValueError(f"step: action {action} is not offered to {agent} here (see "
                             f"observe({agent!r})['action_mask'], or make the environment with "
                             "illegal_action='terminate')")
        self._cumulative_rewards[agent] = 0.0
        if legal:
            white = self._game.step(action)
            self._ending = self._game.ending or None
        else:
            white = -1.0 if agent == "white" else 1.0
            self._ending = "illegal action"
        self.rewards = {"white": float(white), "black": float(-white)}
        if self._ending is not None:
            over = self.truncations if self._ending in TRUNCATING else self.terminations
            for a in self.agents:
                over[a] = True
        for a in self.agents:
            self._cumulative_rewards[a] += self.rewards[a]
        self._update_infos(illegal=not legal)
        self.agent_selection = AGENTS[1 - i]

    def _dead_step(self, agent, action):
        """PettingZoo's _was_dead_step: removes the agent, selects the next dead one (or the
        agent that was skipped for it), and clears the rewards."""
        if action is not None:
            raise ValueError(f"step: {agent} is done; its only action is None (the dead step), "
                             f"not {action!r}")
        for d in (self.terminations, self.truncations, self.rewards, self._cumulative_rewards,
                  self.infos):
            del d[agent]
        self.agents.remove(agent)
        dead = [a for a in self.agents if self.terminations[a] or self.truncations[a]]
        if dead:
            if self._skip_agent_selection is None:
                self._skip_agent_selection = self.agent_selection
            self.agent_selection = dead[0]
        else:
            if self._skip_agent_selection is not None:
                self.agent_selection = self._skip_agent_selection
            self._skip_agent_selection = None
        for a in self.rewards:
            self.rewards[a] = 0.0

    def _update_infos(self, illegal=False):
        """Each agent's info: the white moves so far ("steps"), in the relational view the
        r-state it observes ("rstate"), and once the game is over how it ended ("ending") and
        whether by an action outside the mask ("illegal_action")."""
        for a in self.agents:
            i = AGENTS.index(a)
            info = {"steps": int(self._game.white_moves)}
            if self.observation == "relational":
                info["rstate"] = int(self._game.key(i))
            if self._ending is not None:
                info["ending"] = self._ending
                info["illegal_action"] = illegal
            self.infos[a] = info

    # ---- Rendering ---------------------------------------------------------------------------

    def render(self):
        """The FEN of the position when render_mode is "ansi"; without a render mode,
        Gymnasium's warning and None."""
        if self.render_mode is None:
            message = ("render() was called without a render mode; make the environment with "
                       "render_mode='ansi', e.g. rookie.aec.env(render_mode='ansi')")
            if spaces.HAVE_GYMNASIUM:  # pragma: no cover
                import gymnasium

                gymnasium.logger.warn(message)
            else:
                warnings.warn(message, stacklevel=2)
            return None
        return self._game.render()

    def close(self):
        pass


def env(**kwargs):
    """One two-agent KRK environment (KrkAecEnv): size, observation, illegal_action,
    render_mode."""
    return KrkAecEnv(**kwargs)


raw_env = KrkAecEnv
