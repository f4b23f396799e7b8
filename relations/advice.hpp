#pragma once
// Classical KRK advice (Bratko; Janičić, Marić and Maliković) as conditions on white's moves.
// Each function returns the legal white moves of a white-to-move position P that qualify,
// judging each by P and by P', the position after it (black to move). The relations ask
// whether such moves exist; the r-actions stand for them.

#include <type_traits>
#include <utility>

#include "board/move.hpp"
#include "board/movegen.hpp"
#include "board/position.hpp"
#include "board/sized.hpp"

namespace rookie::krk {

/// The move list type of a position type: rookie::MoveList on 8x8, sized::MoveList on n x n.
template <class P>
using MoveListOf = decltype(legal_moves(std::declval<const P&>()));
template <class P>
using MoveOf = std::remove_cvref_t<decltype(std::declval<MoveListOf<P>>()[0])>;

// Each function is a template over the two position types, instantiated for both in
// advice.cpp.

/// Moves that checkmate.
template <class P>
[[nodiscard]] MoveListOf<P> mating_moves(const P& p);

/// Moves after which the rook is safe, black is not stalemated, and every black reply allows a
/// mate in one.
template <class P>
[[nodiscard]] MoveListOf<P> mate_in_two_moves(const P& p);

/// Maximal squeeze: rook moves that shrink the room, keep the rook safe and dividing and do not
/// stalemate; only those reaching the smallest room.
template <class P>
[[nodiscard]] MoveListOf<P> squeeze_moves(const P& p, bool maximal = true);

/// King moves towards the critical square (Manhattan distance shrinks) keeping the rook safe,
/// dividing or in the L pattern, no stalemate, and not crowding the black king on a small
/// room at the edge; diagonal moves when there are any, else orthogonal ones.
/// With `diagonal_first` false: every qualifying move.
template <class P>
[[nodiscard]] MoveListOf<P> approach_moves(const P& p, bool diagonal_first = true);

/// Waiting king moves that keep the room: the rook safe and dividing, king and rook not moving
/// apart, no stalemate, the same edge condition; diagonal moves first.
template <class P>
[[nodiscard]] MoveListOf<P> keep_room_moves(const P& p, bool diagonal_first = true);

/// Rook moves to the line next to the white king on the black king's side, safely.
template <class P>
[[nodiscard]] MoveListOf<P> rook_home_moves(const P& p);

/// Rook moves to an edge line the rook is not on, more than two squares from the black king.
template <class P>
[[nodiscard]] MoveListOf<P> rook_safe_moves(const P& p);

/// The moves of `squeeze` that reach its smallest room (squeeze_moves(p, true) from
/// squeeze_moves(p, false)); the diagonal moves of a list if there are any, else all of them
/// (the `diagonal_first` preference of approach_moves and keep_room_moves).
template <class P>
[[nodiscard]] MoveListOf<P> maximal_squeeze(const P& p, const MoveListOf<P>& squeeze);
template <class L>
[[nodiscard]] L diagonal_first(const L& moves) {
    L diagonal, other;
    for (auto m : moves)
        (file_of(m.from()) != file_of(m.to()) && rank_of(m.from()) != rank_of(m.to()) ? diagonal
                                                                                      : other)
            .push_back(m);
    return diagonal.empty() ? other : diagonal;
}

/// The moves of each kind of advice in one position, computed once and shared by the
/// relations and the r-actions (the conditions are above).
template <class P>
struct BasicAnalysis {
    MoveListOf<P> mates, mate_in_two, squeeze, squeeze_any, approach, approach_any, keep_room,
        keep_room_any, rook_home, rook_safe;
};
using Analysis = BasicAnalysis<Position>;              // 8x8
using SizedAnalysis = BasicAnalysis<sized::Position>;  // n x n

/// Every kind of advice of p at once, each move and its position judged once.
template <class P>
[[nodiscard]] BasicAnalysis<P> analyse(const P& p);

/// Shared post-conditions on P' (black to move).
template <class P>
[[nodiscard]] bool safe_after(const P& after);  // rook not exposed, no stalemate

}  // namespace rookie::krk
