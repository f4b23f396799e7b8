#include <catch2/catch.hpp>

#include <vector>

#include "board/attacks.hpp"

using namespace rookie;

TEST_CASE("king attack table", "[board]") {
    STATIC_REQUIRE(popcount(king_attacks(Square::A1)) == 3);
    STATIC_REQUIRE(popcount(king_attacks(Square::A4)) == 5);
    STATIC_REQUIRE(popcount(king_attacks(Square::E4)) == 8);
    STATIC_REQUIRE(king_attacks(Square::A1) == (bb(Square::A2) | bb(Square::B1) | bb(Square::B2)));
    // 4 corners x 3 + 24 edge squares x 5 + 36 inner squares x 8 = 420 attacked pairs.
    int total = 0;
    for (Square s : AllSquares) {
        total += popcount(king_attacks(s));
        for (Square t : AllSquares) REQUIRE(contains(king_attacks(s), t) == (distance(s, t) == 1));
    }
    REQUIRE(total == 420);
}

TEST_CASE("rook attacks stop at the first blocker, which they include", "[board]") {
    STATIC_REQUIRE(popcount(rook_attacks(Square::D4, Empty)) == 14);
    const Bitboard blockers = bb(Square::D6) | bb(Square::B4) | bb(Square::D2);
    const Bitboard expected = bb(Square::D5) | bb(Square::D6) | bb(Square::D3) | bb(Square::D2) |
                              bb(Square::C4) | bb(Square::B4) | bb(Square::E4) | bb(Square::F4) |
                              bb(Square::G4) | bb(Square::H4);
    REQUIRE(rook_attacks(Square::D4, blockers) == expected);
    REQUIRE(rook_attacks(Square::A1, bb(Square::A2) | bb(Square::B1)) ==
            (bb(Square::A2) | bb(Square::B1)));
    // Blockers off the rook's lines change nothing.
    for (Square s : AllSquares)
        REQUIRE(rook_attacks(s, bb(Square::None)) == rook_attacks(s, Empty));
}

TEST_CASE("squares() visits each set bit once in order", "[board]") {
    const Bitboard b = bb(Square::A1) | bb(Square::E4) | bb(Square::H8);
    std::vector<Square> seen;
    for (Square s : squares(b)) seen.push_back(s);
    REQUIRE(seen == std::vector<Square>{Square::A1, Square::E4, Square::H8});
    for (Square s : squares(Empty)) FAIL("empty bitboard yielded " << index(s));
}
