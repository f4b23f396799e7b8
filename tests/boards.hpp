#pragma once
// The two boards as the generic tests see them (TEMPLATE_TEST_CASE over Position and
// sized::Position): its move, move list and PGN game types, how to read a FEN and a PGN game, and
// how to draw random legal positions of each. Everything else the tests call (to_fen, legal_moves,
// make_move, perft, transform, to_uci, to_san, parse_move, square_on, rstate) is found for both by
// argument-dependent lookup.

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "base/result.hpp"
#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/pgn.hpp"
#include "board/position.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "tablebase/board_types.hpp"
#include "tests/random_positions.hpp"

namespace rookie::testing {

template <class P>
struct Board;

template <>
struct Board<Position> : BoardTypes<Position> {
    using Pgn = PgnGame;
    [[nodiscard]] static Result<Position> parse(std::string_view fen) { return parse_fen(fen); }
    [[nodiscard]] static Result<Pgn> parse_game(const std::string& pgn) { return parse_pgn(pgn); }
    /// Random legal positions, both sides to move.
    [[nodiscard]] static std::vector<Position> random(std::uint64_t seed, int count) {
        return random_positions(seed, count);
    }
};

template <>
struct Board<sized::Position> : BoardTypes<sized::Position> {
    using Pgn = SizedPgnGame;
    [[nodiscard]] static Result<sized::Position> parse(std::string_view fen) {
        return sized::parse_fen(fen);
    }
    [[nodiscard]] static Result<Pgn> parse_game(const std::string& pgn) {
        return parse_sized_pgn(pgn);
    }
    /// Random legal positions of every size MinSize..MaxSize in turn, both sides to move.
    [[nodiscard]] static std::vector<sized::Position> random(std::uint64_t seed, int count) {
        std::mt19937_64 rng(seed);
        std::vector<sized::Position> out;
        const int sizes = sized::MaxSize - sized::MinSize + 1;
        for (int i = 0; i < count; ++i) {
            const Color side = i / sizes % 2 ? Color::Black : Color::White;
            out.push_back(sized::random_position(rng, sized::MinSize + i % sizes, side));
        }
        return out;
    }
};

}  // namespace rookie::testing
