#pragma once
// PGN for KRK games, on the 8x8 board and on an n x n one: written by `play` and `eval --pgn`,
// read back by the tests.
//
// The Seven Tag Roster in its order (Event, Site, Date, Round, White, Black, Result), then SetUp
// "1" and the start FEN; movetext in SAN with + and #, "N..." when black moves first, the result
// at the end, lines shorter than 80 columns.
//
// A board other than 8x8 has no standard PGN. rookie writes what XBoard and Fairy-Stockfish
// read: a Variant tag before the SetUp and FEN tags (XBoard needs it before the FEN), naming the
// board in XBoard's board-size override syntax FILESxRANKS+HOLDINGS_PARENT, "10x10+0_fairy"
// (ten files, ten ranks, no holdings, the generic fairy parent), and the FEN as Fairy-Stockfish
// writes larger boards (board/sized_notation.hpp: decimal runs, ranks 1..n). Squares in the
// movetext run a1 .. p16. An 8x8 game of the n x n board is written as an 8x8 game.

#include <string>
#include <vector>

#include "base/result.hpp"
#include "board/move.hpp"
#include "board/position.hpp"
#include "board/sized.hpp"

namespace rookie {

template <class P, class M>
struct BasicPgnGame {
    std::string event = "rookie";
    std::string site = "?";
    std::string date;  // YYYY.MM.DD; today when empty
    std::string round = "-";
    std::string white = "?";
    std::string black = "?";
    std::string result = "*";  // 1-0, 1/2-1/2, *
    P start;
    std::vector<M> moves;
};

using PgnGame = BasicPgnGame<Position, Move>;
using SizedPgnGame = BasicPgnGame<sized::Position, sized::Move>;

[[nodiscard]] std::string to_pgn(const PgnGame& game);
[[nodiscard]] std::string to_pgn(const SizedPgnGame& game);

/// The Variant tag's value for an n x n board: "10x10+0_fairy"; empty for 8x8 (no tag).
[[nodiscard]] std::string pgn_variant(int size);

/// Reads one game written by to_pgn (tags, SetUp/FEN, SAN movetext); the moves are replayed
/// and checked for legality.
[[nodiscard]] Result<PgnGame> parse_pgn(const std::string& text);

/// The same on the n x n board: the FEN tag gives the size, and a Variant tag, when there is
/// one, must name that board.
[[nodiscard]] Result<SizedPgnGame> parse_sized_pgn(const std::string& text);

}  // namespace rookie
