#pragma once
// FEN and move notation on the n x n board (board/sized.hpp).
//
// FEN as Fairy-Stockfish writes larger boards: ranks n..1 separated by '/', runs of empty
// squares as decimal numbers (10 and more allowed, no leading zero), files a.., ranks 1..n. The
// board is square, so the number of ranks gives n, and every rank must have n files. The other
// fields are those of 8x8 FEN (board/fen.hpp): side to move, "-" "-", and the optional clocks.
// The rook must be white's (the 8x8 parser also accepts black's, by the colour flip).
//
// Moves: UCI-style coordinates ("a10b10", "p16p1") and SAN ("Kd2", "Ra10+", "Rb12#", "Kxa1").

#include <string>
#include <string_view>

#include "base/result.hpp"
#include "board/sized.hpp"

namespace rookie::sized {

/// Parses a legal position of any size MinSize..MaxSize; with `size` > 0 the FEN must be of
/// that size ("placement: 8 ranks; expected 12 (--size 12)").
[[nodiscard]] Result<Position> parse_fen(std::string_view fen, int size = 0);

[[nodiscard]] std::string to_fen(const Position& p);

[[nodiscard]] std::string to_uci(Move m);

/// The SAN of a legal move of p, with "+" or "#".
[[nodiscard]] std::string to_san(const Position& p, Move m);

/// Coordinates ("a10b10") or SAN ("Ra10+"), checked to be legal in p.
[[nodiscard]] Result<Move> parse_move(const Position& p, std::string_view text);

}  // namespace rookie::sized
