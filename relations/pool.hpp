#pragma once
// The candidate pool: predicates generated from a small grammar over the three pieces, for a
// learner that corrects the r-space from played games (issue 27). Each is defined for any
// n x n board (3..16) and, like the 26 relations, invariant under the board's 8 symmetries,
// so that a representation built from them means the same on every board and commutes with
// the symmetries the exact evaluator uses.
//
// The grammar (WK, WR, BK the pieces; d the king's-move distance max(|dx|, |dy|); m the
// Manhattan distance |dx| + |dy|; L = n - 1):
//
//   d_X_Y_le_t        d(X, Y) <= t                  each pair, t = 1..4 (the kings: 2..5, as
//                                                   they are never adjacent)
//   m_X_Y_le_t        m(X, Y) <= t                  each pair, t = 2, 3, 4, 6
//   line_X_Y          X and Y share a file or rank  each pair
//   diag_X_Y          X and Y share a diagonal      each pair
//   edge_X_le_t       X within t of an edge line    each piece, t = 0..2
//   corner_X_le_t     d(X, nearest corner) <= t     each piece, t = 0..2
//   box_le_t          the black king's box, the rectangle the rook's file and rank confine it
//                     to, has at most t squares (n^2 when it shares a line with the rook:
//                     unconfined)                   t = 2, 4, 6, 9, 12, 16, 20, 25, 36
//   box_side_le_t     its shorter side is at most t t = 1..3
//   opposition        the kings on a file or rank, two apart
//   diag_opposition   the kings on a diagonal, two apart
//   wk_in_box         the white king stands in the black king's box
//   wk_nearer_rook    d(WK, WR) < d(BK, WR)
//
// 64 predicates. Some coincide with relations (d_wr_bk_le_1 is rook_attacked); a learner that
// takes the relations and the pool as candidates sees both.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "board/position.hpp"
#include "board/sized.hpp"

namespace rookie::krk {

enum class Piece : std::uint8_t { WhiteKing, WhiteRook, BlackKing };

enum class PoolKind : std::uint8_t {
    Distance,
    Manhattan,
    SameLine,
    SameDiagonal,
    EdgeWithin,
    CornerWithin,
    BoxArea,
    BoxSide,
    Opposition,
    DiagonalOpposition,
    WkInBox,
    WkNearerRook
};

struct PoolPredicate {
    PoolKind kind = PoolKind::Distance;
    Piece a = Piece::WhiteKing, b = Piece::BlackKing;  // the pieces it reads (b: pairs only)
    int t = 0;                                         // its threshold, where it has one

    /// Its name in the grammar's form, e.g. "d_wk_bk_le_2".
    [[nodiscard]] std::string name() const;
    /// One line, e.g. "the kings are at most 2 king's moves apart".
    [[nodiscard]] std::string meaning() const;
    bool operator==(const PoolPredicate&) const = default;
};

/// The 64 predicates, in the grammar's order above.
[[nodiscard]] const std::vector<PoolPredicate>& predicate_pool();

/// Whether the predicate holds in p (8x8 or n x n).
[[nodiscard]] bool holds(const PoolPredicate& c, const Position& p);
[[nodiscard]] bool holds(const PoolPredicate& c, const sized::Position& p);

}  // namespace rookie::krk
