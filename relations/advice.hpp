#pragma once
// Classical KRK advice (Bratko; Janičić, Marić and Maliković) as conditions on white's moves.
// Each function returns the legal white moves of a white-to-move position P that qualify,
// judging each by P and by P', the position after it (black to move). The relations ask
// whether such moves exist; the r-actions stand for them.

#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie::krk {

/// Moves that checkmate.
[[nodiscard]] MoveList mating_moves(const Position& p);

/// Moves after which the rook is safe, black is not stalemated, and every black reply allows a
/// mate in one.
[[nodiscard]] MoveList mate_in_two_moves(const Position& p);

/// Maximal squeeze: rook moves that shrink the room, keep the rook safe and dividing and do not
/// stalemate; only those reaching the smallest room.
[[nodiscard]] MoveList squeeze_moves(const Position& p, bool maximal = true);

/// King moves towards the critical square (Manhattan distance shrinks) keeping the rook safe,
/// dividing or in the L pattern, no stalemate, and not crowding the black king on a small
/// room at the edge; diagonal moves when there are any, else orthogonal ones.
/// With `diagonal_first` false: every qualifying move.
[[nodiscard]] MoveList approach_moves(const Position& p, bool diagonal_first = true);

/// Waiting king moves that keep the room: the rook safe and dividing, king and rook not moving
/// apart, no stalemate, the same edge condition; diagonal moves first.
[[nodiscard]] MoveList keep_room_moves(const Position& p, bool diagonal_first = true);

/// Rook moves to the line next to the white king on the black king's side, safely.
[[nodiscard]] MoveList rook_home_moves(const Position& p);

/// Rook moves to an edge line the rook is not on, more than two squares from the black king.
[[nodiscard]] MoveList rook_safe_moves(const Position& p);

/// Shared post-conditions on P' (black to move).
[[nodiscard]] bool safe_after(const Position& after);  // rook not exposed, no stalemate

}  // namespace rookie::krk
