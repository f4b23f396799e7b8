// Moves and legality on both boards: template tests over the 8x8 Position and sized::Position
// against a naive generator written from the rules (tests/naive_movegen.hpp,
// tests/sized_naive_movegen.hpp), then the n x n board held equal to the 8x8 code at n = 8.

#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "tests/boards.hpp"
#include "tests/naive_movegen.hpp"
#include "tests/random_positions.hpp"
#include "tests/sanitized.hpp"
#include "tests/sized_naive_movegen.hpp"

using namespace rookie;
using testing::Board;

namespace {

template <class List>
auto sorted(const List& list) {
    std::vector v(list.begin(), list.end());
    std::sort(v.begin(), v.end());
    return v;
}

// Visits every node of the legal move tree down to `depth` plies (leaves included).
template <class P>
void walk(const P& p, int depth, const std::function<void(const P&)>& visit) {
    visit(p);
    if (depth == 0) return;
    for (auto m : legal_moves(p)) walk(make_move(p, m), depth - 1, visit);
}

}  // namespace

// Walks from random starts: all 300 on 8x8 (some 2.9 million nodes), until a million nodes on
// n x n, where the starts cycle through every size 3..16 (about 45 starts, three or four of
// each size, both sides to move) and a node costs about 1.6 times as much. Under the
// sanitizers 60 starts on 8x8 (some 580,000 nodes), and 400,000 nodes on n x n (still every
// size at least once).
TEMPLATE_TEST_CASE("legal moves equal the naive generator's at every node of depth-4 walks",
                   "[board]", Position, sized::Position) {
    constexpr bool Bitboard = std::is_same_v<TestType, Position>;
    constexpr long Enough = Bitboard ? 10'000'000 : testing::Sanitized ? 400'000 : 1'000'000;
    constexpr int Starts = int(300 / testing::SanitizedStride);
    long nodes = 0, mates = 0, stalemates = 0, kvk = 0, walked = 0;
    for (const TestType& start : Board<TestType>::random(20261212, Starts)) {
        if (nodes >= Enough) break;
        ++walked;
        walk<TestType>(start, 4, [&](const TestType& p) {
            ++nodes;
            const auto naive = testing::naive_moves(p);
            const bool check = testing::naive_in_check(p);
            const std::string fen = to_fen(p);
            INFO(fen);
            REQUIRE(sorted(legal_moves(p)) == naive);
            REQUIRE(count_moves(p) == static_cast<int>(naive.size()));
            REQUIRE(in_check(p) == check);
            // No legal moves exactly when the side to move is mated or stalemated.
            REQUIRE(is_checkmate(p) == (naive.empty() && check));
            REQUIRE(is_stalemate(p) == (naive.empty() && !check));
            REQUIRE(is_legal(p));
            mates += is_checkmate(p);
            stalemates += is_stalemate(p);
            kvk += !p.has_rook();
            // FEN format then parse is the identity, clocks included.
            const auto back = Board<TestType>::parse(fen);
            REQUIRE(back.ok());
            REQUIRE(*back == p);
        });
    }
    // The walks must reach the interesting cases, or the checks above prove little.
    CHECK(nodes >= (testing::Sanitized ? 200'000 : 1'000'000));
    if constexpr (!Bitboard) CHECK(walked >= sized::MaxSize - sized::MinSize + 1);
    CHECK(mates > 0);
    CHECK(stalemates > 0);
    CHECK(kvk > 0);
}

TEMPLATE_TEST_CASE("make_move updates pieces, clocks and captures", "[board]", Position,
                   sized::Position) {
    using M = typename Board<TestType>::Move;
    // The white king on e3 is too far to defend the rook on a1: black takes it.
    const TestType p = Board<TestType>::parse("8/8/8/8/8/4K3/1k6/R7 b - - 7 30").value();
    auto sq = [&](int file, int rank) { return square_on(p, file, rank); };
    const TestType q = make_move(p, M(sq(1, 1), sq(0, 0)));
    REQUIRE_FALSE(q.has_rook());
    REQUIRE(q.black_king == sq(0, 0));
    REQUIRE(q.halfmove_clock == 0);
    REQUIRE(q.fullmove_number == 31);
    REQUIRE(q.side_to_move == Color::White);
    const TestType r = make_move(q, M(sq(4, 2), sq(3, 2)));
    REQUIRE(r.halfmove_clock == 1);
    REQUIRE(r.fullmove_number == 31);
    REQUIRE(r.white_king == sq(3, 2));
    REQUIRE(make_move(Board<TestType>::parse("8/8/8/8/8/4K3/1k6/R7 w - - 7 30").value(),
                      M(sq(0, 0), sq(0, 7)))
                .white_rook == sq(0, 7));
}

TEMPLATE_TEST_CASE("checkmate and stalemate examples", "[board]", Position, sized::Position) {
    auto parse = [](const char* fen) { return Board<TestType>::parse(fen).value(); };
    REQUIRE(is_checkmate(parse("k6R/8/1K6/8/8/8/8/8 b - - 0 1")));
    REQUIRE_FALSE(is_checkmate(parse("k7/8/1K6/8/8/8/8/R7 b - - 0 1")));  // Kb8
    REQUIRE(is_stalemate(parse("k7/8/K7/8/8/8/8/1R6 b - - 0 1")));
    const TestType kvk = parse("k7/8/1K6/8/8/8/8/8 b - - 0 1");
    REQUIRE_FALSE(is_checkmate(kvk));
    REQUIRE(legal_moves(kvk).size() == 1);  // Kb8: a7 and b7 are guarded by the king on b6
}

TEST_CASE("at n = 8 the n x n moves, checks and legality are the 8x8 code's", "[board][sized]") {
    for (const Position& p : testing::random_positions(17, 20'000)) {
        const sized::Position q = sized::from_8x8(p);
        INFO(to_fen(p));
        REQUIRE(sized::is_legal(q));
        REQUIRE(sized::to_8x8(q) == p);
        REQUIRE(sized::in_check(q) == in_check(p));
        REQUIRE(sized::count_moves(q) == count_moves(p));
        const sized::MoveList ours = sized::legal_moves(q);
        const MoveList theirs = legal_moves(p);
        REQUIRE(ours.size() == theirs.size());
        for (std::size_t i = 0; i < ours.size(); ++i) {  // the same moves in the same order
            REQUIRE(sized::to_8x8(ours[i].from()) == theirs[i].from());
            REQUIRE(sized::to_8x8(ours[i].to()) == theirs[i].to());
        }
        REQUIRE(sized::to_fen(q) == to_fen(p));
    }
}
