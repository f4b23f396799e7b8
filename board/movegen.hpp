#pragma once
// Legal move generation for KRK and K vs K positions, both sides to move.
//
// Black has no sliding piece, so no move can expose a king to a discovered attack, and
// legality reduces to where each king may step:
//  - the white king: not next to the black king, not onto its own rook;
//  - the rook: along its rays up to the first king, onto neither king (it never captures: the
//    black king is never en prise in a legal position with white to move);
//  - the black king: not next to the white king, and not on a square the rook attacks *through*
//    the black king (stepping back along the rook's line is still check). It may take the rook
//    when the white king does not defend it.
// The target sets are inline so that perft and the tablebase generator count moves with one
// popcount each. All functions expect a legal position (board/position.hpp).

#include "board/attacks.hpp"
#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie {

/// Squares the white king may move to.
[[nodiscard]] constexpr Bitboard white_king_targets(const Position& p) {
    return king_attacks(p.white_king) & ~king_attacks(p.black_king) & ~bb(p.white_rook);
}

/// Squares the rook may move to (empty without a rook).
[[nodiscard]] constexpr Bitboard rook_targets(const Position& p) {
    if (!p.has_rook()) return Empty;
    const Bitboard kings = bb(p.white_king) | bb(p.black_king);
    return rook_attacks(p.white_rook, kings) & ~kings;
}

/// Squares attacked by white with the black king removed from the board (so a black king move
/// away from the rook along its line is seen as attacked).
[[nodiscard]] constexpr Bitboard white_control(const Position& p) {
    Bitboard attacked = king_attacks(p.white_king);
    if (p.has_rook()) attacked |= rook_attacks(p.white_rook, bb(p.white_king));
    return attacked;
}

/// Squares the black king may move to, the rook's square included when it is undefended.
[[nodiscard]] constexpr Bitboard black_king_targets(const Position& p) {
    return king_attacks(p.black_king) & ~white_control(p);
}

/// The number of legal moves of the side to move.
[[nodiscard]] constexpr int count_moves(const Position& p) {
    if (p.side_to_move == Color::White)
        return popcount(white_king_targets(p)) + popcount(rook_targets(p));
    return popcount(black_king_targets(p));
}

/// The side to move has a legal move (count_moves(p) > 0).
[[nodiscard]] constexpr bool has_legal_move(const Position& p) {
    if (p.side_to_move == Color::White) return (white_king_targets(p) | rook_targets(p)) != 0;
    return black_king_targets(p) != 0;
}

/// All legal moves of the side to move: white king moves first, then rook moves, each in
/// square order.
[[nodiscard]] MoveList legal_moves(const Position& p);

// make_move(p, m), the position after a legal move, is board/position.hpp's (for every board).

/// The side to move has no legal move and is in check.
[[nodiscard]] inline bool is_checkmate(const Position& p) {
    return in_check(p) && !has_legal_move(p);
}

/// The side to move has no legal move and is not in check.
[[nodiscard]] inline bool is_stalemate(const Position& p) {
    return !has_legal_move(p) && !in_check(p);
}

}  // namespace rookie
