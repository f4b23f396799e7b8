#pragma once
// Moves in UCI (long algebraic: "e1e2", null move "0000") and SAN ("Kd2", "Ra8+", "Ra8#",
// "Kxa1" when the black king takes the rook). KRK never needs SAN disambiguation: each side
// has at most one piece of each kind.

#include <string>
#include <string_view>

#include "base/result.hpp"
#include "board/fen.hpp"
#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie {

[[nodiscard]] std::string to_uci(Move m);

/// The SAN of a legal move of `p`, with "+" or "#" when it checks or mates.
[[nodiscard]] std::string to_san(const Position& p, Move m);

/// The SAN of a legal move of `o.position`, written for the original (possibly colour-flipped)
/// position.
[[nodiscard]] std::string to_san(const OrientedPosition& o, Move m);

/// Parses a move in UCI notation and checks that it is legal in `p`.
[[nodiscard]] Result<Move> parse_uci_move(const Position& p, std::string_view text);

/// Parses a move in SAN and checks that it is legal in `p`. A trailing "+", "#", "!" or "?" is
/// accepted and not checked; "x" is accepted only on a capture.
[[nodiscard]] Result<Move> parse_san_move(const Position& p, std::string_view text);

/// Either notation: UCI when the text looks like two squares, SAN otherwise.
[[nodiscard]] Result<Move> parse_move(const Position& p, std::string_view text);

}  // namespace rookie
