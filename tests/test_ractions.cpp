#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <tuple>

#include "board/index.hpp"
#include "board/movegen.hpp"
#include "board/rules.hpp"
#include "domains/krk/policies.hpp"
#include "ractions/ractions.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/play.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_tablebase.hpp"

using namespace rookie;
using namespace rookie::krk;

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

TEST_CASE("r-actions stand for legal moves, any_move for all of them", "[ractions]") {
    for (std::uint32_t i = 0; i < IndexSize / 2; i += 53) {
        const Position p = position_from_index(i);
        if (!is_legal(p)) continue;
        const Analysis a = analyse(p);
        const RState s = rstate(p, a);
        const MoveList legal = legal_moves(p);
        for (const auto& r : raction_table()) {
            if (!applicable(r, s)) continue;
            for (Move m : r.instantiate(p, a)) REQUIRE(legal.contains(m));
        }
        REQUIRE(raction_table().back().instantiate(p, a).size() == legal.size());
        const int k = manual_choice(p, a, s);
        REQUIRE(applicable(raction_table()[static_cast<std::size_t>(k)], s));
        REQUIRE_FALSE(raction_table()[static_cast<std::size_t>(k)].instantiate(p, a).empty());
    }
}

TEST_CASE("the hand-made strategy mates from every start against both defenders", "[ractions]") {
    const Tablebase tb = build_tablebase();
    const PositionGraph graph(tb);
    const auto random = evaluate_exact(graph, manual_policy(), Defender::Random);
    REQUIRE(random.converged);
    CHECK(random.mates == 175'168);
    CHECK(random.forced_draw_starts == 0);
    CHECK(random.draw_probability_mean == Approx(0).margin(1e-9));
    CHECK(random.mean_white_moves <= 14.646);  // the paper's hand-made strategy
    const auto optimal = evaluate_exact(graph, manual_policy(), Defender::Optimal);
    REQUIRE(optimal.converged);
    CHECK(optimal.forced_draw_starts == 0);
    CHECK(optimal.mates == 175'168);
    CHECK(optimal.max_white_moves <=
          FiftyMoveLimit);  // within the fifty-move rule from every start
    // Played games agree: every game is a mate.
    const auto games = play_protocol(manual_policy(), Defender::Random, tb, 100, 3, 11);
    CHECK(games.mates == 300);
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
