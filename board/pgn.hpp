#pragma once
// PGN for KRK games: written by `play` and `eval --pgn`, read back by the tests.
//
// The Seven Tag Roster in its order (Event, Site, Date, Round, White, Black, Result), then SetUp
// "1" and the start FEN; movetext in SAN with + and #, "N..." when black moves first, the result
// at the end, lines shorter than 80 columns.

#include <string>
#include <vector>

#include "base/result.hpp"
#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie {

struct PgnGame {
    std::string event = "rookie";
    std::string site = "?";
    std::string date;  // YYYY.MM.DD; today when empty
    std::string round = "-";
    std::string white = "?";
    std::string black = "?";
    std::string result = "*";  // 1-0, 1/2-1/2, *
    Position start;
    std::vector<Move> moves;
};

[[nodiscard]] std::string to_pgn(const PgnGame& game);

/// Reads one game written by to_pgn (tags, SetUp/FEN, SAN movetext); the moves are replayed
/// and checked for legality.
[[nodiscard]] Result<PgnGame> parse_pgn(const std::string& text);

}  // namespace rookie
