// The n x n tablebase (tablebase/sized_tablebase.hpp) against the published sequences, the
// independent counts of REFERENCE.md, the 8x8 tablebase, and a naive solver. The consistency
// check and the best moves are tested on both boards at once in test_tablebase.cpp.

#include <catch2/catch.hpp>

#include "board/sized_notation.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_reference.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tests/tablebases.hpp"

using namespace rookie;
using sized::SizedTablebase;

namespace {

// Every size's table, built once for all the tests of this file.
const SizedTablebase& table(int n) {
    return testing::Tables<SizedTablebase>::solved(n);
}

// A solver written the plain way: values over explicit positions, one move at a time, level by
// level forwards (white wins in d when a move reaches a black loss in d - 1; black loses in d
// when every reply reaches a white win within d), no sets and no retrograde moves.
std::pair<std::vector<std::uint8_t>, std::vector<std::uint8_t>> naive_solve(int n) {
    const auto cells = static_cast<std::size_t>(n * n);
    const std::size_t total = cells * cells * cells;
    std::vector<std::uint8_t> white(total, IllegalValue), black(total, IllegalValue);
    const SizedTablebase shape(n, white, black);  // for its index only
    auto value = [&](const sized::Position& p) -> std::uint8_t& {
        return (p.side_to_move == Color::White ? white : black)[shape.placement_index(p)];
    };
    constexpr std::uint8_t Unknown = 0xFD;
    std::vector<sized::Position> open_white, open_black;
    for (Color side : {Color::White, Color::Black})
        for (std::size_t i = 0; i < total; ++i) {
            const sized::Position p = sized::placement_at(n, i, side);
            if (!sized::is_legal(p)) continue;
            const sized::MoveList moves = sized::legal_moves(p);
            std::uint8_t& v = value(p);
            v = Unknown;
            if (side == Color::White) {
                open_white.push_back(p);
                continue;
            }
            bool takes = false;
            for (sized::Move m : moves) takes |= m.to() == p.white_rook;
            if (moves.empty())
                v = sized::in_check(p) ? 0 : DrawValue;
            else if (takes)
                v = DrawValue;
            else
                open_black.push_back(p);
        }
    for (int d = 1;; ++d) {
        bool changed = false;
        for (const auto& p : open_white) {
            if (value(p) != Unknown) continue;
            for (sized::Move m : sized::legal_moves(p))
                if (value(sized::make_move(p, m)) == d - 1) {
                    value(p) = static_cast<std::uint8_t>(d);
                    changed = true;
                    break;
                }
        }
        for (const auto& p : open_black) {
            if (value(p) != Unknown) continue;
            bool all = true;
            for (sized::Move m : sized::legal_moves(p)) {
                const std::uint8_t after = value(sized::make_move(p, m));
                all &= after != Unknown && after <= d;
            }
            if (all) {
                value(p) = static_cast<std::uint8_t>(d);
                changed = true;
            }
        }
        if (!changed) break;
    }
    for (auto* side : {&white, &black})
        for (auto& v : *side)
            if (v == Unknown) v = DrawValue;
    return {white, black};
}

}  // namespace

TEST_CASE("sized tablebase: the longest mate of every size is OEIS A225552's",
          "[tablebase][sized]") {
    // n = 16 is built (once) by the counts test below, which holds its longest mate too.
    for (int n = sized::MinSize; n < sized::MaxSize; ++n) {
        INFO("n = " << n);
        const sized::SizedStats s = sized::compute_stats(table(n), false);
        REQUIRE(s.longest == sized::reference::longest_mate(n).value());
        REQUIRE(s.white_not_won == 0);
    }
}

TEST_CASE("sized tablebase: counts equal REFERENCE.md's independent solver", "[tablebase][sized]") {
    for (const auto& ref : sized::reference::IndependentCounts) {
        INFO("n = " << ref.size);
        const sized::SizedStats s = sized::compute_stats(table(ref.size), false);
        REQUIRE(s.legal[0] == ref.legal_white);
        REQUIRE(s.legal[1] == ref.legal_black);
        REQUIRE(s.mated == ref.mated);
        REQUIRE(s.stalemated == ref.stalemated);
        REQUIRE(s.draws == ref.draws);
        REQUIRE(s.longest == ref.longest);
        REQUIRE(s.longest == sized::reference::longest_mate(ref.size).value());
        REQUIRE(s.white_not_won == 0);
        REQUIRE(s.mean_white_dtm == Approx(ref.mean_white_dtm).margin(5e-5));
    }
}

TEST_CASE("sized tablebase: positions up to symmetry by plies follow OEIS A358339",
          "[tablebase][sized]") {
    for (int n = 3; n <= 11; ++n) {
        INFO("n = " << n);
        const auto row = sized::reference::ply_classes(n);
        const auto ours = sized::compute_stats(table(n), true).ply_classes;
        REQUIRE(ours.size() >= row.size());
        for (std::size_t k = 0; k < row.size(); ++k) REQUIRE(ours[k] == row[k]);
        if (n == 3) REQUIRE(ours.size() == row.size());  // the whole row
    }
}

TEST_CASE("sized tablebase: at n = 8 every value is the 8x8 tablebase's", "[tablebase][sized]") {
    const Tablebase tb8 = build_tablebase();
    const SizedTablebase& tb = table(8);
    long compared = 0;
    for (std::uint32_t i = 0; i < IndexSize; ++i) {
        const Position p = position_from_index(i);
        if (!is_legal(p)) continue;
        INFO(i);
        REQUIRE(tb.value(sized::from_8x8(p)) == tb8.value(i));
        ++compared;
    }
    REQUIRE(compared == 175'168 + 223'944);
}

TEST_CASE("sized tablebase: a naive solver gives every value on 4x4 to 6x6", "[tablebase][sized]") {
    for (int n = 4; n <= 6; ++n) {
        INFO("n = " << n);
        const auto [white, black] = naive_solve(n);
        REQUIRE(table(n).values(Color::White) == white);
        REQUIRE(table(n).values(Color::Black) == black);
    }
}
