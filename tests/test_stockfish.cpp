#include <catch2/catch.hpp>

#include "bench/stockfish.hpp"
#include "board/fen.hpp"
#include "board/perft.hpp"
#include "tests/random_positions.hpp"
#include "tests/skip.hpp"

using namespace rookie;
using rookie::testing::skip_test;

TEST_CASE("perft agrees with Stockfish on 200 random positions at depth 3", "[oracle]") {
    if (!stockfish_available())
        skip_test(std::string(StockfishPath) + " is not installed (make deps installs it)");
    // Both sides to move, and positions where black can take the rook, so that the K vs K
    // continuation is compared too.
    const auto positions = testing::random_positions(15168, 200);
    std::vector<std::string> fens;
    for (const Position& p : positions) fens.push_back(to_fen(p));
    const auto results = stockfish_perft(fens, 3);
    REQUIRE(results.size() == fens.size());
    for (std::size_t i = 0; i < fens.size(); ++i) {
        INFO(fens[i]);
        REQUIRE(perft(positions[i], 3) == results[i].nodes);
    }
}

TEST_CASE("perft agrees with Stockfish when black owns the rook", "[oracle]") {
    if (!stockfish_available())
        skip_test(std::string(StockfishPath) + " is not installed (make deps installs it)");
    const auto positions = testing::random_positions(4242, 40);
    std::vector<std::string> fens;
    for (const Position& p : positions) fens.push_back(to_fen(p, true));
    const auto results = stockfish_perft(fens, 4);
    for (std::size_t i = 0; i < fens.size(); ++i) {
        INFO(fens[i]);
        REQUIRE(perft(parse_fen_oriented(fens[i])->position, 4) == results[i].nodes);
    }
}
