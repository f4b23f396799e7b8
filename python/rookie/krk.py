"""KRK from Python: the relational vocabulary and the board view's move encoding on every
board; on the 8x8 board, every white-to-move start with its observations and exact evaluation
of a policy over all 175,168 starts.

The board view's move encoding on the n x n board (3 <= n <= 16): action = n^2 * piece + to,
piece 0 the white king and 1 the rook, ``to`` the target square n * rank + file (a1 = 0,
b1 = 1, ...), 2 n^2 actions. On 8x8 that is 64 * piece + to, h8 = 63, 128 actions.
"""

import numpy as np

from . import _rookie

RELATIONS = tuple(_rookie.relation_names())
RACTIONS = tuple(_rookie.raction_names())
BOARD_ACTIONS = 128  # the 8x8 board's: board_actions(8)


def board_actions(size=8):
    """The number of board-view actions on the n x n board: 2 n^2."""
    return 2 * int(size) ** 2
_positions = None


def positions():
    """Every white-to-move start (the rook on the board), in the order evaluate_positions
    takes: a dict of ``fen`` (list), ``observation`` (uint8, N x 3 x 8 x 8 piece planes),
    ``action_mask`` (bool, N x 128 legal moves), ``relations`` (int8, N x 26), ``rstate``
    (the relation bits as a number) and ``raction_mask`` (bool, N x 27: the r-actions offered).
    Computed once (a second or two) and shared; do not modify the arrays."""
    global _positions
    if _positions is None:
        _positions = _rookie.positions()
        for key in ("observation", "action_mask", "relations", "rstate", "raction_mask"):
            _positions[key].setflags(write=False)
    return _positions


def rstate_key(relations):
    """The r-state number of a relational observation (bit i = relation i holds)."""
    bits = np.asarray(relations, dtype=np.int64)
    return int((bits << np.arange(bits.shape[-1], dtype=np.int64)).sum())


def preconditions(rstate):
    """Whether each r-action's precondition holds in an r-state (a list of 27 bools)."""
    return _rookie.preconditions(int(rstate))


def handmade_rspace():
    """The hand-made strategy as an r-space policy: in every r-state that occurs, the first
    r-action (in the paper's order) whose precondition holds."""
    out = {}
    for key in np.unique(positions()["rstate"]):
        pre = preconditions(int(key))
        if any(pre):
            out[int(key)] = pre.index(True)
    return out


def evaluate_rspace(actions, defender="random"):
    """Evaluates an r-space policy exactly: ``actions`` maps an r-state number to an r-action
    (0..26). Where it names none, or its r-action has no move, the hand-made choice is played
    (``fallback_starts`` counts those starts). Returns the fields of ``rookie eval --json``."""
    return _rookie.evaluate_rspace(dict(actions), defender)


def evaluate_positions(moves, defender="random"):
    """Evaluates a white policy exactly over every start: ``moves`` is one action per start
    (shape (175168,)) or a row of non-negative weights per start (shape (175168, 128), zero on
    illegal moves), in the order of positions(). Returns the fields of ``rookie eval --json``."""
    return _rookie.evaluate_positions(np.asarray(moves), defender)


def move_action(fen, move):
    """The board view's action of a move (UCI or SAN) in a white-to-move position of any board
    (the FEN's ranks give n)."""
    return _rookie.move_action(fen, move)


def action_move(fen, action):
    """The UCI move of a board-view action in a white-to-move position of any board."""
    return _rookie.action_move(fen, int(action))
