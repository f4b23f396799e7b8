#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "tests/naive_movegen.hpp"
#include "tests/random_positions.hpp"

using namespace rookie;

namespace {

std::vector<Move> sorted(const MoveList& list) {
    std::vector<Move> v(list.begin(), list.end());
    std::sort(v.begin(), v.end());
    return v;
}

// Visits every node of the legal move tree down to `depth` plies (leaves included).
void walk(const Position& p, int depth, const std::function<void(const Position&)>& visit) {
    visit(p);
    if (depth == 0) return;
    for (Move m : legal_moves(p)) walk(make_move(p, m), depth - 1, visit);
}

}  // namespace

TEST_CASE("bitboard generator equals the naive one at every node of depth-4 walks", "[board]") {
    const auto starts = testing::random_positions(20261212, 300);
    long nodes = 0, mates = 0, stalemates = 0, kvk = 0;
    for (const Position& start : starts) {
        walk(start, 4, [&](const Position& p) {
            ++nodes;
            const auto naive = testing::naive_moves(p);
            const MoveList fast = legal_moves(p);
            INFO(to_fen(p));
            REQUIRE(sorted(fast) == naive);
            REQUIRE(count_moves(p) == static_cast<int>(naive.size()));
            REQUIRE(in_check(p) == testing::naive_in_check(p));
            // No legal moves exactly when the side to move is mated or stalemated.
            REQUIRE(is_checkmate(p) == (naive.empty() && testing::naive_in_check(p)));
            REQUIRE(is_stalemate(p) == (naive.empty() && !testing::naive_in_check(p)));
            REQUIRE(is_legal(p));
            mates += is_checkmate(p);
            stalemates += is_stalemate(p);
            kvk += !p.has_rook();
            // FEN format then parse is the identity, clocks included.
            const auto back = parse_fen(to_fen(p));
            REQUIRE(back.ok());
            REQUIRE(*back == p);
        });
    }
    // The walks must reach the interesting cases, or the checks above prove little.
    CHECK(nodes > 1'000'000);
    CHECK(mates > 0);
    CHECK(stalemates > 0);
    CHECK(kvk > 0);
}

TEST_CASE("make_move updates pieces, clocks and captures", "[board]") {
    // The white king on e3 is too far to defend the rook on a1: black takes it.
    const Position p = parse_fen("8/8/8/8/8/4K3/1k6/R7 b - - 7 30").value();
    const Position q = make_move(p, Move(Square::B2, Square::A1));
    REQUIRE_FALSE(q.has_rook());
    REQUIRE(q.black_king == Square::A1);
    REQUIRE(q.halfmove_clock == 0);
    REQUIRE(q.fullmove_number == 31);
    REQUIRE(q.side_to_move == Color::White);
    const Position r = make_move(q, Move(Square::E3, Square::D3));
    REQUIRE(r.halfmove_clock == 1);
    REQUIRE(r.fullmove_number == 31);
    REQUIRE(r.white_king == Square::D3);
    REQUIRE(make_move(parse_fen("8/8/8/8/8/4K3/1k6/R7 w - - 7 30").value(),
                      Move(Square::A1, Square::A8))
                .white_rook == Square::A8);
}

TEST_CASE("checkmate and stalemate examples", "[board]") {
    REQUIRE(is_checkmate(parse_fen("k6R/8/1K6/8/8/8/8/8 b - - 0 1").value()));
    REQUIRE_FALSE(is_checkmate(parse_fen("k7/8/1K6/8/8/8/8/R7 b - - 0 1").value()));  // Kb8
    REQUIRE(is_stalemate(parse_fen("k7/8/K7/8/8/8/8/1R6 b - - 0 1").value()));
    const Position kvk = parse_fen("k7/8/1K6/8/8/8/8/8 b - - 0 1").value();
    REQUIRE_FALSE(is_checkmate(kvk));
    REQUIRE(legal_moves(kvk).size() == 1);  // Kb8: a7 and b7 are guarded by the king on b6
}
