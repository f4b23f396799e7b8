// Perft: the 8x8 reference table, then what holds on both boards (template tests over the 8x8
// Position and sized::Position), then the n x n perft held equal to the 8x8 one at n = 8.

#include <catch2/catch.hpp>

#include <array>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/perft.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "tests/boards.hpp"
#include "tests/random_positions.hpp"

using namespace rookie;
using testing::Board;

namespace {

struct PerftCase {
    const char* fen;
    std::array<std::uint64_t, 8> counts;  // depths 1..8, from docs/reference.md (Stockfish 15.1)
};

constexpr std::array<PerftCase, 5> Reference = {{
    {"8/8/8/4k3/8/8/8/R3K3 w - - 0 1",
     {15, 109, 1971, 13224, 246330, 1596231, 30384735, 185692926}},
    {"8/8/8/8/8/2k5/1R6/K7 w - - 0 1", {16, 74, 1150, 6840, 111450, 636822, 10711490, 63105066}},
    {"8/8/8/8/8/8/1Rk5/K7 b - - 0 1", {4, 63, 248, 3869, 21301, 347903, 1973869, 33264752}},
    {"4k3/8/8/8/8/8/8/4K2R w - - 0 1", {14, 63, 1149, 6786, 129157, 738090, 14318160, 84437677}},
    {"8/8/3k4/8/8/3K4/8/7R w - - 0 1",
     {22, 155, 3215, 20849, 429075, 2607451, 53268397, 316104339}},
}};

}  // namespace

TEST_CASE("perft matches the docs/reference.md table at depths 1 to 7", "[board][perft]") {
    for (const auto& c : Reference) {
        const Position p = parse_fen(c.fen).value();
        for (int depth = 1; depth <= 7; ++depth) {
            INFO(c.fen << " depth " << depth);
            REQUIRE(perft(p, depth) == c.counts[static_cast<std::size_t>(depth - 1)]);
        }
    }
}

TEST_CASE("perft matches the docs/reference.md table at depth 8", "[board][perft][slow]") {
    for (const auto& c : Reference) {
        INFO(c.fen);
        REQUIRE(perft(parse_fen(c.fen).value(), 8) == c.counts[7]);
    }
}

TEST_CASE("perft divide sums to perft", "[board][perft]") {
    const Position p = parse_fen(Reference[0].fen).value();
    const auto rows = perft_divide(p, 5);
    std::uint64_t sum = 0;
    for (const auto& row : rows) sum += row.second;
    REQUIRE(rows.size() == 15);
    REQUIRE(sum == 246330);
    REQUIRE(perft(p, 0) == 1);
}

// On n x n the positions cycle through every size 3..16.
TEMPLATE_TEST_CASE("the 8 symmetries keep legality, move counts and perft", "[board][perft]",
                   Position, sized::Position) {
    for (const TestType& p : Board<TestType>::random(7, 200)) {
        const std::uint64_t expected = perft(p, 4);
        for (Symmetry sym : AllSymmetries) {
            INFO(to_fen(p) << " symmetry " << static_cast<int>(sym));
            const TestType q = transform(sym, p);
            REQUIRE(is_legal(q));
            REQUIRE(count_moves(q) == count_moves(p));
            REQUIRE(perft(q, 4) == expected);
        }
    }
}

TEST_CASE("at n = 8 the n x n perft equals the 8x8 perft", "[board][perft][sized]") {
    for (const Position& p : testing::random_positions(5, 40)) {
        INFO(to_fen(p));
        REQUIRE(sized::perft(sized::from_8x8(p), 4) == perft(p, 4));
    }
}
