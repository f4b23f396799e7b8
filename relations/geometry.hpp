#pragma once
// The KRK geometry the relations and r-actions are written in (see docs/relations.md).
//
// Coordinates: files x = 0..n-1, ranks y = 0..n-1 on the n x n board (n = 8: the 8x8 board);
// WK = (wx, wy), WR = (rx, ry), BK = (bx, by); L = n - 1 is the last file and rank. All
// functions expect a position with the rook on the board and are invariant under the 8 board
// symmetries. They are templates over the position type: the 8x8 bitboard Position
// (board/position.hpp) and the n x n one (board/sized.hpp), which give the same answers at
// n = 8 (tests/test_relations.cpp).

#include <cstdlib>

#include "board/movegen.hpp"
#include "board/position.hpp"
#include "board/sized.hpp"

namespace rookie::krk {

namespace detail {
constexpr int side_extent(int rook, int king, int last) {
    return king < rook ? rook : last - rook;
}
}  // namespace detail

/// The distance at which the rook is out of the black king's reach for a while: 3, or half the
/// board on boards smaller than 6 x 6, where no square may be 3 away (min(3, n / 2); 3 on 8x8).
template <class P>
[[nodiscard]] int far_distance(const P& p) {
    return board_size(p) / 2 < 3 ? board_size(p) / 2 : 3;
}

/// The room's value when the black king shares a line with the rook (not confined): 2n - 1,
/// one more than any box's half-perimeter (15 on 8x8).
template <class P>
[[nodiscard]] int unconfined_room(const P& p) {
    return 2 * board_size(p) - 1;
}

/// The room (Janičić): the half-perimeter of the box the rook's lines confine the black king
/// to, (rx if bx < rx else L - rx) + (ry if by < ry else L - ry); 2n - 1 when the black king
/// shares a line with the rook (it is not confined).
template <class P>
[[nodiscard]] int room(const P& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    if (rx == bx || ry == by) return unconfined_room(p);
    return detail::side_extent(rx, bx, last_line(p)) + detail::side_extent(ry, by, last_line(p));
}

/// The critical square: next to the rook, diagonally on the black king's side (on the rook's
/// own file or rank when the black king shares it). The white king guards the rook from it and
/// supports the next squeeze.
template <class P>
[[nodiscard]] auto critical_square(const P& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const int cx = bx == rx ? rx : bx < rx ? rx - 1 : rx + 1;
    const int cy = by == ry ? ry : by < ry ? ry - 1 : ry + 1;
    return square_on(p, cx, cy);
}

/// The rook's file lies strictly between the kings' files, or its rank between their ranks.
template <class P>
[[nodiscard]] bool rook_divides(const P& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const bool files = (wx < rx && rx < bx) || (bx < rx && rx < wx);
    const bool ranks = (wy < ry && ry < by) || (by < ry && ry < wy);
    return files || ranks;
}

/// Bratko's test of whether the rook may be lost: with white to move d(WK, WR) > d(BK, WR) + 1,
/// with black to move d(WK, WR) > d(BK, WR). A rook that is not exposed cannot be taken.
template <class P>
[[nodiscard]] bool rook_exposed(const P& p) {
    const int guard = distance(p.white_king, p.white_rook);
    const int threat = distance(p.black_king, p.white_rook);
    return p.side_to_move == Color::White ? guard > threat + 1 : guard > threat;
}

/// The L pattern (Janičić): kings in opposition and the rook next to the white king on its
/// line, one step off: (wy = by, |wx - bx| = 2, rx = wx, |ry - wy| = 1) or the same with files
/// and ranks swapped.
template <class P>
[[nodiscard]] bool l_pattern(const P& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const bool along_rank =
        wy == by && std::abs(wx - bx) == 2 && rx == wx && std::abs(ry - wy) == 1;
    const bool along_file =
        wx == bx && std::abs(wy - by) == 2 && ry == wy && std::abs(rx - wx) == 1;
    return along_rank || along_file;
}

/// Kings on the same file or rank, two squares apart.
template <class P>
[[nodiscard]] bool kings_in_opposition(const P& p) {
    const bool same_line = file_of(p.white_king) == file_of(p.black_king) ||
                           rank_of(p.white_king) == rank_of(p.black_king);
    return same_line && distance(p.white_king, p.black_king) == 2;
}

/// A square on the edge of p's board; two squares on a common edge line.
template <class P, class S>
[[nodiscard]] bool on_edge(const P& p, S s) {
    const int last = last_line(p);
    return file_of(s) == 0 || file_of(s) == last || rank_of(s) == 0 || rank_of(s) == last;
}
template <class P, class S>
[[nodiscard]] bool on_common_edge(const P& p, S a, S b) {
    const int last = last_line(p);
    return (file_of(a) == 0 && file_of(b) == 0) || (file_of(a) == last && file_of(b) == last) ||
           (rank_of(a) == 0 && rank_of(b) == 0) || (rank_of(a) == last && rank_of(b) == last);
}

/// The black king stands on an edge line and the rook on the next line parallel to it, with
/// the white king not on the black king's side of it.
template <class P>
[[nodiscard]] bool bk_edge_confined(const P& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const int last = last_line(p);
    // Each edge e: the black king on it, the rook on the line next to it, the white king not
    // between them (on the edge line itself).
    return (bx == 0 && rx == 1 && wx >= 1) || (bx == last && rx == last - 1 && wx <= last - 1) ||
           (by == 0 && ry == 1 && wy >= 1) || (by == last && ry == last - 1 && wy <= last - 1);
}

/// Legal moves the black king would have in this placement with black to move.
template <class P>
[[nodiscard]] int black_mobility(const P& p) {
    P q = p;
    q.side_to_move = Color::Black;
    return count_moves(q);
}

}  // namespace rookie::krk
