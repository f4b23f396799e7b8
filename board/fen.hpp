#pragma once
// FEN parsing and formatting for KRK and K vs K positions.
//
// Accepted: the six standard fields, or the first four (clocks default to 0 and 1). The
// castling and en passant fields must be "-". Errors name the field and the reason, e.g.
// "placement: rank 3 has 9 files", "castling rights 'Q' are not supported in KRK",
// "black king missing", "side not to move is in check", "not a KRK position: 'p' on e2".

#include <string>
#include <string_view>

#include "base/result.hpp"
#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie {

/// A position as rookie sees it (the rook on white's side) and whether the original had the
/// colours the other way round. When `flipped`, the original position is the colour-flipped
/// image: ranks mirrored, colours swapped, the other side to move.
struct OrientedPosition {
    Position position;
    bool flipped = false;

    /// A move of `position` written as the move of the original position, and back (the two
    /// maps are the same: mirror the ranks when flipped).
    [[nodiscard]] Move to_original(Move m) const;
    [[nodiscard]] Move from_original(Move m) const { return to_original(m); }
    /// FEN of the original position.
    [[nodiscard]] std::string original_fen() const;
};

/// Parses a legal position where white owns the rook (or neither side has one).
[[nodiscard]] Result<Position> parse_fen(std::string_view fen);

/// Parses a legal position where either side owns the rook, colour-flipping it if black does.
[[nodiscard]] Result<OrientedPosition> parse_fen_oriented(std::string_view fen);

/// The FEN of a position, all six fields.
[[nodiscard]] std::string to_fen(const Position& p);

/// The colour-flipped image of a position with white and black swapped: as an operation on
/// (white king, rook, black king) it maps the kings to each other, so the result's rook
/// belongs to the other side; `to_fen(p, true)` writes it that way.
[[nodiscard]] std::string to_fen(const Position& p, bool colours_flipped);

}  // namespace rookie
