"""rookie from Python: Gymnasium environments (KRK-v0, Grid-v0, Taxi-v0; registered with
gymnasium as rookie/KRK-v0, ... when it is importable), two-agent KRK in PettingZoo's AEC API
(rookie.aec.env()), a Stable-Baselines3 VecEnv adapter
(rookie.sb3, when SB3 is importable), the KRK tablebase in the shape of the Lichess tablebase
API, and exact evaluation over every start.

Needs Debian's /usr/bin/python3 (python3-numpy; python3-torch for rookie.dqn). See
docs/python.md.
"""

from . import _rookie
from . import aec
from . import krk
from .envs import make, make_vec, RookieEnv, register as _register
from .vector import VecEnv
from .krk import evaluate_positions, evaluate_rspace


class Tablebase:
    """The optimal KRK tablebase of an n x n board (3 <= n <= 16), read from a rookie database
    (``db=``) or built in memory (a few milliseconds on 8x8, under a second on 16x16).

    ``probe(fen)`` returns a dict shaped like the Lichess tablebase API's answer: ``category``
    (``win``, ``loss`` or ``draw`` for the side to move), ``dtm`` in signed plies (``2D-1`` when
    the side to move mates in D moves, ``-2D`` when it is mated after D moves of the winner, 0
    when checkmated, None for a draw), ``checkmate``, ``stalemate``, ``insufficient_material``
    and ``moves``, best first, each valued for the opponent after the move.
    """

    def __init__(self, size=8, db=None):
        self._tb = _rookie.Tablebase(int(size), None if db is None else str(db))

    @property
    def size(self):
        return self._tb.size

    def probe(self, fen):
        return self._tb.probe(fen)


_register()

__all__ = ["make", "make_vec", "RookieEnv", "VecEnv", "Tablebase", "evaluate_positions",
           "evaluate_rspace", "krk", "aec"]
