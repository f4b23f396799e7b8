#include <catch2/catch.hpp>

#include "board/index.hpp"
#include "board/movegen.hpp"
#include "tests/random_positions.hpp"

using namespace rookie;

TEST_CASE("the position index is a bijection on legal positions", "[board]") {
    long white = 0, black = 0, mated = 0, stalemated = 0;
    for (std::uint32_t i = 0; i < IndexSize; ++i) {
        const Position p = position_from_index(i);
        if (!is_legal(p)) continue;
        REQUIRE(position_index(p) == i);
        (p.side_to_move == Color::White ? white : black) += 1;
        mated += is_checkmate(p);
        stalemated += is_stalemate(p);
    }
    // docs/reference.md: legal placements, mates and stalemates.
    REQUIRE(white == 175'168);
    REQUIRE(black == 223'944);
    REQUIRE(mated == 216);
    REQUIRE(stalemated == 68);

    // Every legal position maps to an index that decodes back to it (clocks aside).
    for (Position p : testing::random_positions(99, 2000)) {
        const std::uint32_t i = position_index(p);
        REQUIRE(i < IndexSize);
        p.halfmove_clock = 0;
        p.fullmove_number = 1;
        REQUIRE(position_from_index(i) == p);
    }
    REQUIRE(position_index(position_from_index(594)) == 594);
    REQUIRE(position_from_index(594).white_rook == Square::B2);
}
