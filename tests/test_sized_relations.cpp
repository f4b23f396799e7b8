// The relations, r-actions and the learning domain on n x n boards: equal to the 8x8 code at
// n = 8 on every position, the hand-made strategy mating from every start on small boards,
// and the exact evaluator on n x n against the tablebase's own figures.

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "board/index.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/policies.hpp"
#include "ractions/ractions.hpp"
#include "relations/geometry.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_graph.hpp"
#include "tablebase/sized_reference.hpp"
#include "tablebase/sized_tablebase.hpp"

using namespace rookie;
using namespace rookie::krk;

TEST_CASE("sized relations: at n = 8 every r-state, offer and move is the 8x8 code's",
          "[relations][sized]") {
    const auto& table = raction_table();
    long compared = 0, differences = 0;
    std::string first;  // the first position that differs
    for (std::uint32_t i = 0; i < IndexSize / 2; ++i) {
        const Position p = position_from_index(i);
        if (!is_legal(p)) continue;
        const sized::Position q = sized::from_8x8(p);
        const Analysis a = analyse(p);
        const SizedAnalysis b = analyse(q);
        const RState s = rstate(p, a);
        bool same = rstate(q, b) == s && manual_choice(q, b, s) == manual_choice(p, a, s);
        for (const auto& r : table) {
            const MoveList ours = r.moves_of(p, a);
            const sized::MoveList theirs = r.moves_of(q, b);
            same &= ours.size() == theirs.size();
            for (std::size_t k = 0; same && k < ours.size(); ++k)
                same &= sized::to_8x8(theirs[k].from()) == ours[k].from() &&
                        sized::to_8x8(theirs[k].to()) == ours[k].to();
        }
        if (!same && differences++ == 0) first = sized::to_fen(q);
        ++compared;
    }
    INFO("first difference: " << first);
    REQUIRE(differences == 0);
    REQUIRE(compared == 175'168);
}

TEST_CASE("sized relations: the board's edges, corners and room follow n", "[relations][sized]") {
    const auto p =
        sized::parse_fen("12/12/12/12/12/12/12/4k7/12/12/1K10/R11 w - - 0 1", 12).value();
    const RState s = rstate(p);
    CHECK_FALSE(holds(s, Relation::BkOnEdge));
    CHECK(holds(s, Relation::WkOnEdge) == false);
    const auto corner = sized::parse_fen("11k/12/12/12/12/12/12/12/12/9K2/12/R11 w - - 0 1", 12);
    REQUIRE(corner.ok());
    CHECK(holds(rstate(*corner), Relation::BkInCorner));
    CHECK(holds(rstate(*corner), Relation::BkOnEdge));
    // The rook on a1 confines the king on l12 to the whole board less the rook's lines: a
    // room of 11 + 11, where 8x8's formula with 7 would give 14.
    CHECK(room(*corner) == 22);
    CHECK(unconfined_room(*corner) == 23);
}

TEST_CASE("sized relations: the hand-made strategy mates from every start on 4x4 to 7x7",
          "[relations][sized]") {
    for (int n = 4; n <= 7; ++n) {
        INFO("n = " << n);
        const sized::SizedTablebase tb = sized::build_sized_tablebase(n);
        const sized::SizedGraph graph(tb);
        for (Defender d : {Defender::Random, Defender::Optimal}) {
            const ExactEvaluation e = evaluate_exact(graph, sized_manual_policy(), d);
            REQUIRE(e.converged);
            REQUIRE(e.forced_draw_starts == 0);
            REQUIRE(e.mates == e.starts);
            REQUIRE(e.draw_probability_mean < 1e-12);
        }
    }
}

TEST_CASE("sized evaluation: DTM-optimal play against the best defence is the mean DTM",
          "[evaluate][sized]") {
    for (const auto& ref : sized::reference::IndependentCounts) {
        if (ref.size > 8) continue;
        INFO("n = " << ref.size);
        const sized::SizedTablebase tb = sized::build_sized_tablebase(ref.size);
        const sized::SizedGraph graph(tb);
        REQUIRE(graph.white_count() == std::uint32_t(ref.legal_white));
        const ExactEvaluation e =
            evaluate_exact(graph, sized_tablebase_policy(tb), Defender::Optimal);
        REQUIRE(e.mates == e.starts);
        REQUIRE(e.mean_white_moves == Approx(ref.mean_white_dtm).margin(5e-5));
        REQUIRE(e.max_white_moves == Approx(ref.longest));
    }
}

TEST_CASE("sized evaluation: at n = 8 the figures are the 8x8 evaluator's", "[evaluate][sized]") {
    const Tablebase tb8 = build_tablebase();
    const PositionGraph g8(tb8);
    const sized::SizedTablebase tb = sized::build_sized_tablebase(8);
    const sized::SizedGraph g(tb);
    for (Defender d : {Defender::Random, Defender::Optimal}) {
        const ExactEvaluation ours = evaluate_exact(g, sized_manual_policy(), d);
        const ExactEvaluation theirs = evaluate_exact(g8, manual_policy(), d);
        REQUIRE(ours.mean_white_moves == Approx(theirs.mean_white_moves).epsilon(1e-12));
        REQUIRE(ours.max_white_moves == Approx(theirs.max_white_moves).epsilon(1e-12));
        REQUIRE(ours.mates == theirs.mates);
    }
    // DTM-optimal play against the random king: docs/reference.md's 6.8948.
    const ExactEvaluation dtm = evaluate_exact(g, sized_tablebase_policy(tb), Defender::Random);
    REQUIRE(dtm.mean_white_moves == Approx(6.8948).margin(5e-5));
}

TEST_CASE("sized domain: episodes on 5x5 play legal moves and end as the rules say",
          "[learner][sized]") {
    const sized::SizedTablebase tb = sized::build_sized_tablebase(5);
    for (Defender d : {Defender::Random, Defender::Optimal}) {
        SizedKrkDomain domain(d, tb);
        learn::Rng rng(7);
        for (int game = 0; game < 200; ++game) {
            SizedKrkState s = domain.start(rng);
            REQUIRE(s.position.size == 5);
            for (;;) {
                REQUIRE(sized::is_legal(s.position));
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

namespace {

// The policy's distribution at p as a map from move to weight.
std::map<std::uint16_t, double> distribution(const SizedMovePolicy& policy,
                                             const sized::Position& p) {
    SizedMoveDistribution d;
    policy(p, d);
    std::map<std::uint16_t, double> out;
    for (const auto& wm : d) out[wm.move.raw()] += wm.weight;
    return out;
}

}  // namespace

TEST_CASE("sized evaluation: the hand-made strategy commutes with the 8 symmetries",
          "[evaluate][sized]") {
    // What PolicySymmetry::Symmetric assumes of it: its moves at the image of a start are the
    // images of its moves there, with the same weights. Every start of 6x6, a sample of 9x9.
    const SizedMovePolicy manual = sized_manual_policy();
    for (int n : {6, 9}) {
        const sized::SizedTablebase tb = sized::build_sized_tablebase(n);
        const sized::SizedGraph g(tb);
        long compared = 0, differences = 0;
        for (std::uint32_t w = 0; w < g.white_count(); w += n == 6 ? 1 : 97) {
            const sized::Position p = g.white_position(w);
            SizedMoveDistribution here;
            manual(p, here);
            for (Symmetry sym : AllSymmetries) {
                std::map<std::uint16_t, double> mapped;
                for (const auto& wm : here)
                    mapped[sized::Move(sized::transform(sym, wm.move.from(), n),
                                       sized::transform(sym, wm.move.to(), n))
                               .raw()] += wm.weight;
                ++compared;
                if (distribution(manual, transform(sym, p)) != mapped) {
                    if (differences++ == 0) UNSCOPED_INFO("first: " << sized::to_fen(p));
                }
            }
        }
        INFO(n << "x" << n << ": " << compared << " images compared");
        CHECK(compared > 30'000);
        CHECK(differences == 0);
    }
}

TEST_CASE("sized evaluation: asking a symmetric policy once per class changes no value",
          "[evaluate][sized]") {
    // On 5x5, where a random learned policy's cycles are small enough to solve in a second.
    const sized::SizedTablebase tb = sized::build_sized_tablebase(5);
    const sized::SizedGraph g(tb);
    // A learned policy: random Q-values on the r-states of half the starts (the others
    // unvisited, so the hand-made order decides there), played bare.
    learn::QTable q;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> value(-1, 1);
    for (std::uint32_t w = 0; w < g.white_count(); w += 2)
        for (int a = 0; a < RActionCount; ++a)
            q.set(rstate(g.white_position(w)), a, {value(rng), 1});
    const std::pair<const char*, SizedMovePolicy> policies[] = {
        {"manual", sized_manual_policy()},
        {"learned, bare", sized_learned_policy(q)},
        {"tablebase", sized_tablebase_policy(tb)},
        {"random", sized_random_policy()}};
    for (const auto& [name, policy] : policies)
        for (Defender d : {Defender::Random, Defender::Optimal}) {
            INFO(name << " against the " << to_string(d) << " defender");
            const ExactEvaluation every = evaluate_exact(g, policy, d);
            const ExactEvaluation once = evaluate_exact(g, policy, d, PolicySymmetry::Symmetric);
            REQUIRE(once.forced_draw_starts == every.forced_draw_starts);
            double gap = 0;
            for (std::uint32_t w = 0; w < g.white_count(); ++w) {
                REQUIRE(std::isinf(once.expected_moves[w]) == std::isinf(every.expected_moves[w]));
                if (!std::isinf(every.expected_moves[w]))
                    gap = std::max(gap, std::abs(once.expected_moves[w] - every.expected_moves[w]));
                gap = std::max(gap, std::abs(once.draw_probability[w] - every.draw_probability[w]));
            }
            CHECK(gap < 1e-9);
        }
}

TEST_CASE("evaluation: the 8x8 hand-made strategy asked once per class gives the same values",
          "[evaluate]") {
    const Tablebase tb = build_tablebase();
    const PositionGraph g(tb);
    for (Defender d : {Defender::Random, Defender::Optimal}) {
        INFO("against the " << to_string(d) << " defender");
        const ExactEvaluation every = evaluate_exact(g, manual_policy(), d);
        const ExactEvaluation once =
            evaluate_exact(g, manual_policy(), d, PolicySymmetry::Symmetric);
        REQUIRE(once.mates == every.mates);
        double gap = 0;
        for (std::uint32_t w = 0; w < g.white_count(); ++w)
            gap = std::max(gap, std::abs(once.expected_moves[w] - every.expected_moves[w]));
        CHECK(gap < 1e-9);
    }
}
