#pragma once
// The KRK geometry the relations and r-actions are written in (see docs/relations.md).
//
// Coordinates: files x = 0..7, ranks y = 0..7; WK = (wx, wy), WR = (rx, ry), BK = (bx, by).
// All functions expect a position with the rook on the board and are invariant under the 8
// board symmetries.

#include "board/position.hpp"

namespace rookie::krk {

/// The room (Janičić): the half-perimeter of the box the rook's lines confine the black king
/// to, (rx if bx < rx else 7 - rx) + (ry if by < ry else 7 - ry); 15 when the black king
/// shares a line with the rook (it is not confined).
[[nodiscard]] int room(const Position& p);

/// The critical square: next to the rook, diagonally on the black king's side (on the rook's
/// own file or rank when the black king shares it). The white king guards the rook from it and
/// supports the next squeeze.
[[nodiscard]] Square critical_square(const Position& p);

/// The rook's file lies strictly between the kings' files, or its rank between their ranks.
[[nodiscard]] bool rook_divides(const Position& p);

/// Bratko's test of whether the rook may be lost: with white to move d(WK, WR) > d(BK, WR) + 1,
/// with black to move d(WK, WR) > d(BK, WR). A rook that is not exposed cannot be taken.
[[nodiscard]] bool rook_exposed(const Position& p);

/// The L pattern (Janičić): kings in opposition and the rook next to the white king on its
/// line, one step off: (wy = by, |wx - bx| = 2, rx = wx, |ry - wy| = 1) or the same with files
/// and ranks swapped.
[[nodiscard]] bool l_pattern(const Position& p);

/// Kings on the same file or rank, two squares apart.
[[nodiscard]] bool kings_in_opposition(const Position& p);

/// A square on the edge of the board; two squares on a common edge line.
[[nodiscard]] bool on_edge(Square s);
[[nodiscard]] bool on_common_edge(Square a, Square b);

/// The black king stands on an edge line and the rook on the next line parallel to it, with
/// the white king not on the black king's side of it.
[[nodiscard]] bool bk_edge_confined(const Position& p);

/// Legal moves the black king would have in this placement with black to move.
[[nodiscard]] int black_mobility(const Position& p);

}  // namespace rookie::krk
