// The r-actions: their table, what they stand for and the hand-made strategy on both boards
// (template tests over the 8x8 and n x n boards), the learning domain's episodes, and the
// r-space survey on 8x8 and n x n.

#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <tuple>

#include "board/fen.hpp"
#include "board/index.hpp"
#include "board/movegen.hpp"
#include "board/rules.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/policies.hpp"
#include "ractions/ractions.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/play.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tests/boards.hpp"
#include "tests/tablebases.hpp"

using namespace rookie;
using namespace rookie::krk;

namespace {

// The hand-made strategy of the graph's board.
MovePolicy manual_policy_for(const PositionGraph&) {
    return manual_policy();
}
SizedMovePolicy manual_policy_for(const sized::SizedGraph&) {
    return sized_manual_policy();
}

}  // namespace

TEST_CASE("there are 27 named r-actions and the last is any legal move", "[ractions]") {
    const auto& table = raction_table();
    REQUIRE(table.size() == 27);
    std::set<std::string_view> names;
    for (const auto& r : table) names.insert(r.name);
    REQUIRE(names.size() == 27);
    REQUIRE(table.back().name == "any_move");
    REQUIRE(table.back().required == 0);
    REQUIRE(table.back().excludes == 0);
}

// On n x n the positions cycle through every size 3..16.
TEMPLATE_TEST_CASE("r-actions stand for legal moves, any_move for all of them", "[ractions]",
                   Position, sized::Position) {
    long checked = 0;
    for (const TestType& p : testing::Board<TestType>::random(53, 4'000)) {
        if (p.side_to_move != Color::White) continue;  // r-actions are white's
        ++checked;
        INFO(to_fen(p));
        const auto a = analyse(p);
        const RState s = rstate(p, a);
        const auto legal = legal_moves(p);
        for (const auto& r : raction_table()) {
            if (!applicable(r, s)) continue;
            for (auto m : r.moves_of(p, a)) REQUIRE(legal.contains(m));
        }
        REQUIRE(raction_table().back().moves_of(p, a).size() == legal.size());
        const int k = manual_choice(p, a, s);
        REQUIRE(applicable(raction_table()[static_cast<std::size_t>(k)], s));
        REQUIRE_FALSE(raction_table()[static_cast<std::size_t>(k)].moves_of(p, a).empty());
    }
    REQUIRE(checked > 1'500);
}

// 8x8, and every n x n board from 4x4 to 7x7 (on 3x3 some r-states offer r-actions without a
// move: the r-space survey below counts them).
TEMPLATE_TEST_CASE("the hand-made strategy mates from every start against both defenders",
                   "[ractions]", Tablebase, sized::SizedTablebase) {
    using T = testing::Tables<TestType>;
    for (int n : T::EvaluatedSizes) {
        const typename T::Graph graph(T::solved(n));
        for (Defender d : {Defender::Random, Defender::Optimal}) {
            INFO("n = " << n << " against the " << to_string(d) << " defender");
            const ExactEvaluation e = evaluate_exact(graph, manual_policy_for(graph), d);
            REQUIRE(e.converged);
            CHECK(e.mates == e.starts);
            CHECK(e.mates == graph.white_count());
            CHECK(e.forced_draw_starts == 0);
            CHECK(e.draw_probability_mean == Approx(0).margin(1e-12));
            // Within the fifty-move rule from every start, against the best defence.
            if (d == Defender::Optimal) CHECK(e.max_white_moves <= FiftyMoveLimit);
        }
    }
}

TEST_CASE("the 8x8 hand-made strategy beats the paper's figure and mates in played games",
          "[ractions]") {
    const Tablebase& tb = testing::Tables<Tablebase>::solved(8);
    const PositionGraph graph(tb);
    const auto random = evaluate_exact(graph, manual_policy(), Defender::Random);
    CHECK(random.mates == 175'168);
    CHECK(random.mean_white_moves <= 14.646);  // the paper's hand-made strategy
    // Played games agree: every game is a mate.
    const auto games = play_protocol(manual_policy(), Defender::Random, tb, 100, 3, 11);
    CHECK(games.mates == 300);
}

TEMPLATE_TEST_CASE("learning episodes play legal moves and end as the rules say", "[ractions]",
                   Tablebase, sized::SizedTablebase) {
    using T = testing::Tables<TestType>;
    for (Defender d : {Defender::Random, Defender::Optimal}) {
        krk::BasicKrkDomain<typename T::Position> domain(d, T::solved(T::QuickSize));
        learn::Rng rng(7);
        for (int game = 0; game < 200; ++game) {
            auto s = domain.start(rng);
            REQUIRE(board_size(s.position) == T::QuickSize);
            for (;;) {
                REQUIRE(is_legal(s.position));
                const learn::ActionMask offered = domain.applicable(s);
                REQUIRE(offered != 0);
                int action = 0;
                while (!((offered >> action) & 1)) ++action;
                const auto step = domain.step(s, action, rng);
                if (step.done) {
                    REQUIRE((step.reward == MateReward) == step.success);
                    break;
                }
                REQUIRE(step.reward == 0);
                s = step.next;
            }
        }
    }
}

TEST_CASE("the r-space survey counts r-states and pairs consistently", "[ractions]") {
    const RSpaceSurvey s = survey_rspace();
    REQUIRE(s.positions == 175'168);
    long total = 0;
    for (const auto& [state, n] : s.rstates) total += n;
    REQUIRE(total == s.positions);
    long fired = 0;
    for (long n : s.manual_use) fired += n;
    REQUIRE(fired == s.positions);
    REQUIRE(s.manual_use.back() == 0);  // the proven steps always have a move
    // Every violation names an r-action applicable in its r-state, with an example position.
    for (const auto& v : s.violations) {
        REQUIRE(applicable(raction_table()[static_cast<std::size_t>(v.raction)], v.rstate));
        const Position p = position_from_index(v.example);
        const Analysis a = analyse(p);
        REQUIRE(rstate(p, a) == v.rstate);
        REQUIRE(raction_table()[static_cast<std::size_t>(v.raction)].instantiate(p, a).empty());
    }
}

TEST_CASE("the KRK r-space keeps its version hash, which stored policies carry", "[ractions]") {
    // A change to a relation's or r-action's definition changes the hash on purpose, and
    // makes rookie refuse the policies learned before it; a refactor must not.
    REQUIRE(krk::rspace_hash() == "8ce540a12caca482");
    // The definitions were rewritten for any n (L = n - 1 where they said 7, F = min(3, n / 2)
    // where they said 3) with the same meaning on 8x8: policies stored under the 8x8 text stay
    // usable.
    REQUIRE(krk::equivalent_rspace_hashes() == std::vector<std::string>{"ebf6b1904fb2dbd1"});
}

TEST_CASE("the n x n r-space survey agrees with a direct count on 3x3 and 5x5", "[ractions]") {
    const int n = GENERATE(3, 5);  // 3x3 has violations (24 positions), 5x5 none
    const RSpaceSurvey s = survey_rspace(n);
    REQUIRE(s.size == n);
    // The positions, r-states and violations counted directly over every placement of the
    // three pieces, and the legal positions against the tablebase's count.
    long positions = 0;
    std::map<RState, long> rstates;
    std::map<std::pair<RState, int>, long> empty;
    for (int wk = 0; wk < n * n; ++wk)
        for (int wr = 0; wr < n * n; ++wr)
            for (int bk = 0; bk < n * n; ++bk) {
                sized::Position p;
                p.size = std::uint8_t(n);
                p.white_king = sized::make_square(wk % n, wk / n);
                p.white_rook = sized::make_square(wr % n, wr / n);
                p.black_king = sized::make_square(bk % n, bk / n);
                if (!sized::is_legal(p)) continue;
                ++positions;
                const SizedAnalysis a = analyse(p);
                const RState st = rstate(p, a);
                ++rstates[st];
                for (int k = 0; k < RActionCount; ++k) {
                    const auto& r = raction_table()[static_cast<std::size_t>(k)];
                    if (applicable(r, st) && r.moves_of(p, a).empty()) ++empty[{st, k}];
                }
            }
    const auto stats = sized::compute_stats(sized::build_sized_tablebase(n), false);
    CHECK(positions == stats.legal[0]);
    CHECK(s.positions == positions);
    CHECK(s.rstates == rstates);
    long pairs = 0;
    for (const auto& [st, count] : rstates)
        for (const auto& r : raction_table()) pairs += applicable(r, st);
    CHECK(s.pairs == pairs);
    REQUIRE(s.violations.size() == empty.size());
    long violating = 0;
    for (const auto& v : s.violations) {
        CHECK(v.positions == empty.at({v.rstate, v.raction}));
        CHECK(v.of == rstates.at(v.rstate));
        violating += v.positions;
    }
    CHECK(violating == (n == 3 ? 24 : 0));
    long fired = 0;
    for (long k : s.manual_use) fired += k;
    CHECK(fired == positions);
}

TEST_CASE("the n x n r-space survey at n = 8 is the 8x8 survey", "[ractions]") {
    const RSpaceSurvey eight = survey_rspace(), sized8 = survey_rspace(8);
    CHECK(sized8.positions == eight.positions);
    CHECK(sized8.rstates == eight.rstates);
    CHECK(sized8.pairs == eight.pairs);
    CHECK(sized8.mean_applicable == eight.mean_applicable);
    CHECK(sized8.manual_use == eight.manual_use);
    REQUIRE(sized8.violations.size() == eight.violations.size());
    for (std::size_t i = 0; i < eight.violations.size(); ++i) {
        const auto &a = eight.violations[i], &b = sized8.violations[i];
        CHECK(std::tie(a.rstate, a.raction, a.positions, a.of) ==
              std::tie(b.rstate, b.raction, b.positions, b.of));
    }
}
