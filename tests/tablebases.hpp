#pragma once
// The two tablebases as the generic tests see them (TEMPLATE_TEST_CASE over Tablebase and
// sized::SizedTablebase): each size's table solved once per process, its position graph and
// policy types, the random policy, random legal positions of its board, a copy with one value
// changed, and the sizes the generic tests look at. Probe, best moves, the consistency check and
// the exact evaluator are then called the same way on both.

#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "board/index.hpp"
#include "board/sized.hpp"
#include "tablebase/board_types.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/policy.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_graph.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tests/random_positions.hpp"

namespace rookie::testing {

template <class Table>
struct Tables;

template <>
struct Tables<Tablebase> : BoardTypes<rookie::Position> {
    using Position = rookie::Position;
    static constexpr std::array<int, 1> CheckedSizes = {8};    // by check_consistency
    static constexpr std::array<int, 1> PlayedSizes = {8};     // by best moves to mate
    static constexpr std::array<int, 1> EvaluatedSizes = {8};  // by the exact evaluator
    static constexpr int QuickSize = 8;  // for the tests that play or evaluate on one board

    [[nodiscard]] static const Tablebase& solved(int) {
        static const Tablebase tb = build_tablebase();
        return tb;
    }
    [[nodiscard]] static Policy random_policy() { return rookie::random_policy(); }
    /// Random legal positions, alternating white and black to move.
    [[nodiscard]] static std::vector<Position> random(int, std::uint64_t seed, int count) {
        return random_positions(seed, count);
    }
    [[nodiscard]] static Tablebase with_value(const Tablebase& tb, const Position& p,
                                              std::uint8_t v) {
        std::vector<std::uint8_t> values(tb.values().begin(), tb.values().end());
        values[position_index(p)] = v;
        return Tablebase(std::move(values));
    }
};

template <>
struct Tables<sized::SizedTablebase> : BoardTypes<sized::Position> {
    using Position = sized::Position;
    static constexpr std::array<int, 3> CheckedSizes = {3, 5, 9};
    static constexpr std::array<int, 2> PlayedSizes = {10, 12};
    static constexpr std::array<int, 4> EvaluatedSizes = {4, 5, 6, 7};
    static constexpr int QuickSize = 5;  // every start evaluated in well under a second

    [[nodiscard]] static const sized::SizedTablebase& solved(int n) {
        static std::map<int, sized::SizedTablebase> built;
        auto it = built.find(n);
        if (it == built.end()) it = built.emplace(n, sized::build_sized_tablebase(n)).first;
        return it->second;
    }
    [[nodiscard]] static Policy random_policy() { return sized_random_policy(); }
    /// Random legal positions of the n x n board, alternating white and black to move.
    [[nodiscard]] static std::vector<Position> random(int n, std::uint64_t seed, int count) {
        std::mt19937_64 rng(seed);
        std::vector<Position> out;
        for (int i = 0; i < count; ++i)
            out.push_back(sized::random_position(rng, n, i % 2 ? Color::Black : Color::White));
        return out;
    }
    [[nodiscard]] static sized::SizedTablebase with_value(const sized::SizedTablebase& tb,
                                                          const Position& p, std::uint8_t v) {
        auto white = tb.values(Color::White);
        auto black = tb.values(Color::Black);
        (p.side_to_move == Color::White ? white : black)[tb.placement_index(p)] = v;
        return sized::SizedTablebase(tb.size(), std::move(white), std::move(black));
    }
};

}  // namespace rookie::testing
