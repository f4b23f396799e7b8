// The exact evaluator: the 8x8 figures of docs/reference.md, hand-checked cases, what holds on
// both boards (template tests over the 8x8 and n x n tablebases), and on n x n the reference's
// figures for every size, plain value iteration on small boards and equality with 8x8 at n = 8.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/policies.hpp"
#include "ractions/ractions.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/play.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_reference.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tests/boards.hpp"
#include "tests/plain_evaluation.hpp"
#include "tests/sanitized.hpp"
#include "tests/tablebases.hpp"

using namespace rookie;
using namespace rookie::krk;

namespace {

struct Fixture {
    Tablebase tb = build_tablebase();
    PositionGraph graph{tb};
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

}  // namespace

TEST_CASE("DTM-optimal play: 6.8948 against the random king, 9.8648 against the best defence",
          "[evaluate]") {
    auto& f = fixture();
    const auto random = evaluate_exact(f.graph, tablebase_policy(f.tb), Defender::Random);
    REQUIRE(random.converged);
    CHECK(random.starts == 175'168);
    CHECK(random.mates == 175'168);
    CHECK(random.forced_draw_starts == 0);
    CHECK(random.draw_probability_mean == Approx(0).margin(1e-9));
    CHECK(random.mean_white_moves == Approx(6.8948).margin(5e-5));

    const auto optimal = evaluate_exact(f.graph, tablebase_policy(f.tb), Defender::Optimal);
    REQUIRE(optimal.converged);
    CHECK(optimal.mean_white_moves == Approx(9.8648).margin(5e-5));
    CHECK(optimal.max_white_moves == Approx(16));
    // Against the best defence every start takes exactly its DTM.
    for (std::uint32_t w = 0; w < f.graph.white_count(); w += 101)
        REQUIRE(optimal.expected_moves[w] ==
                Approx(*f.tb.probe(f.graph.white_position(w)).dtm).margin(1e-9));
}

TEST_CASE("expectimax reaches the optimum 5.7080 against the random king", "[evaluate]") {
    auto& f = fixture();
    const Expectimax best(f.graph);
    const auto e = evaluate_exact(f.graph, best.policy(), Defender::Random);
    REQUIRE(e.converged);
    CHECK(e.mates == 175'168);
    CHECK(e.mean_white_moves == Approx(5.7080).margin(5e-5));
    // The evaluation of its policy reproduces the values it optimised.
    for (std::uint32_t w = 0; w < f.graph.white_count(); w += 101)
        REQUIRE(e.expected_moves[w] == Approx(best.values()[w]).margin(1e-8));
    // No policy does better anywhere: it is at most the DTM-optimal policy's value.
    const auto dtm = evaluate_exact(f.graph, tablebase_policy(f.tb), Defender::Random);
    for (std::uint32_t w = 0; w < f.graph.white_count(); ++w)
        REQUIRE(e.expected_moves[w] <= dtm.expected_moves[w] + 1e-9);
}

TEST_CASE("a hand-checked mixture: half mate now, half a move that allows mate next",
          "[evaluate]") {
    auto& f = fixture();
    // Ka6 Rh1 vs ka8, white to move: Rh8 mates. Find a move after which every black reply
    // leaves a mate in one: then E = 1 + w * 1, where w is that move's probability.
    const Position p = parse_fen("k7/8/K7/8/8/8/8/7R w - - 0 1").value();
    const Move mate(Square::H1, Square::H8);
    REQUIRE(is_checkmate(make_move(p, mate)));
    Move quiet;
    for (Move m : legal_moves(p)) {
        const Position q = make_move(p, m);
        const MoveList replies = legal_moves(q);
        if (replies.empty()) continue;
        bool all_mate_in_one = true;
        for (Move r : replies)
            all_mate_in_one &=
                q.has_rook() && r.to() != q.white_rook && f.tb.probe(make_move(q, r)).dtm == 1;
        if (all_mate_in_one) quiet = m;
    }
    REQUIRE_FALSE(quiet.is_null());
    const Tablebase& tb = f.tb;
    for (double w : {0.5, 2.0 / 3.0}) {
        const MovePolicy mixture = [&, w](const Position& pos, MoveDistribution& out) {
            if (pos == p) {
                out.add(mate, 1 - w);
                out.add(quiet, w);
                return;
            }
            for (Move m : tb.best_moves(pos)) out.add(m);
        };
        for (Defender d : {Defender::Random, Defender::Optimal}) {
            const auto e = evaluate_exact(f.graph, mixture, d);
            REQUIRE(e.expected_moves[f.graph.id(p)] == Approx(1 + w).margin(1e-12));
        }
    }
}

TEMPLATE_TEST_CASE("hanging the rook is a forced draw against the optimal defender", "[evaluate]",
                   Tablebase, sized::SizedTablebase) {
    using T = testing::Tables<TestType>;
    const typename T::Graph g(T::solved(T::QuickSize));
    // The random policy lets black take the rook from every start, sooner or later.
    const auto e = evaluate_exact(g, T::random_policy(), Defender::Optimal);
    REQUIRE(e.converged);
    CHECK(e.forced_draw_starts == g.white_count());
    CHECK(e.mates == 0);
    CHECK(e.draw_probability_mean > 0.99);
    CHECK(e.draw_probability_mean < 1.0);  // some random moves mate at once
}

TEMPLATE_TEST_CASE("a policy that never mates loops forever", "[evaluate]", Tablebase,
                   sized::SizedTablebase) {
    using T = testing::Tables<TestType>;
    using P = typename T::Position;
    const typename T::Graph g(T::solved(T::QuickSize));
    // Only king moves that keep the rook defended, never a rook move: black is never mated.
    const typename T::Policy shuffle = [](const P& p, typename T::Distribution& out) {
        for (auto m : legal_moves(p))
            if (m.from() == p.white_king && distance(m.to(), p.white_rook) == 1) out.add(m);
        if (out.empty())
            for (auto m : legal_moves(p)) out.add(m);
    };
    const auto e = evaluate_exact(g, shuffle, Defender::Optimal);
    CHECK(e.forced_draw_starts > e.starts / 2);
    CHECK(e.mates + e.forced_draw_starts == e.starts);
}

TEMPLATE_TEST_CASE("a policy choosing an illegal move is refused", "[evaluate]", Tablebase,
                   sized::SizedTablebase) {
    using T = testing::Tables<TestType>;
    using P = typename T::Position;
    using M = typename testing::Board<P>::Move;
    const typename T::Graph g(T::solved(T::QuickSize));
    const typename T::Policy bad = [](const P& p, typename T::Distribution& out) {
        out.add(M(square_on(p, 0, 0), square_on(p, last_line(p), last_line(p))));
    };
    REQUIRE_THROWS_AS(evaluate_exact(g, bad, Defender::Random), std::invalid_argument);
    const typename T::Policy none = [](const P&, typename T::Distribution&) {};
    REQUIRE_THROWS_AS(evaluate_exact(g, none, Defender::Random), std::invalid_argument);
}

TEST_CASE("the paper's protocol is reproducible and mates with optimal play", "[evaluate]") {
    auto& f = fixture();
    const auto a = play_protocol(tablebase_policy(f.tb), Defender::Random, f.tb, 100, 3, 42);
    const auto b = play_protocol(tablebase_policy(f.tb), Defender::Random, f.tb, 100, 3, 42);
    REQUIRE(a.games == 300);
    REQUIRE(a.lengths == b.lengths);
    REQUIRE(a.mates == 300);
    const auto optimal = play_protocol(tablebase_policy(f.tb), Defender::Optimal, f.tb, 50, 1, 7);
    REQUIRE(optimal.mates == 50);
    REQUIRE(optimal.max_white_moves <= 16);
    // A random white loses the rook or runs into the fifty-move rule in most games.
    const auto random = play_protocol(random_policy(), Defender::Random, f.tb, 50, 2, 3);
    REQUIRE(random.draw_fraction > 0.5);
    REQUIRE(random.max_white_moves <= FiftyMoveLimit);
}

namespace {

// FNV-1a over a recorded protocol: every game's length, start squares and moves, in play order.
template <class Games>
std::uint64_t digest(const Games& g) {
    std::uint64_t h = 14695981039346656037ull;
    const auto mix = [&h](std::uint64_t x) { h = (h ^ x) * 1099511628211ull; };
    for (std::size_t i = 0; i < g.games; ++i) {
        mix(std::uint64_t(g.lengths[i]));
        mix(std::uint64_t(index(g.starts[i].white_king)));
        mix(std::uint64_t(index(g.starts[i].white_rook)));
        mix(std::uint64_t(index(g.starts[i].black_king)));
        for (const auto m : g.moves[i]) mix(m.raw());
        mix(g.mated[i]);
    }
    return h;
}

}  // namespace

TEST_CASE("the 8x8 protocol plays the games it played before it served every board", "[evaluate]") {
    // Figures recorded from main before play_protocol became a template over the position: the
    // same seed draws the same starts, moves and replies.
    auto& f = fixture();
    const auto optimal =
        play_protocol(tablebase_policy(f.tb), Defender::Optimal, f.tb, 40, 2, 42, true);
    const auto random = play_protocol(random_policy(), Defender::Random, f.tb, 40, 2, 5, true);
    REQUIRE(optimal.games == 80);
    CHECK(optimal.mates == 80);
    CHECK(optimal.mean_white_moves == Approx(9.6).margin(1e-12));
    CHECK(digest(optimal) == 5478593216720720214ull);
    REQUIRE(random.games == 80);
    CHECK(random.mates == 0);
    CHECK(random.mean_white_moves == Approx(32.4875).margin(1e-12));
    CHECK(digest(random) == 16027134451817370898ull);
}

TEST_CASE("on 5x5 and 6x6 DTM-optimal play mates the best defence in each start's DTM",
          "[evaluate][sized]") {
    for (int n : {5, 6}) {
        const sized::SizedTablebase tb = sized::build_sized_tablebase(n);
        const auto g =
            play_protocol(sized_tablebase_policy(tb), Defender::Optimal, tb, 60, 2, 11, true);
        INFO(n);
        REQUIRE(g.games == 120);
        REQUIRE(g.starts.size() == 120);
        CHECK(g.mates == 120);
        CHECK(g.draw_fraction == 0);
        for (std::size_t i = 0; i < g.games; ++i) {
            REQUIRE(int(g.starts[i].size) == n);
            REQUIRE(g.starts[i].side_to_move == Color::White);
            const Probe probe = tb.probe(g.starts[i]);
            REQUIRE(probe.dtm.has_value());
            CHECK(g.lengths[i] == *probe.dtm);
            CHECK(g.moves[i].size() == std::size_t(2 * *probe.dtm - 1));  // mate ends on white's
        }
        // Two rounds over the same starts: each start's game lasts its DTM both times.
        for (std::size_t i = 0; i < 60; ++i) CHECK(g.lengths[i] == g.lengths[i + 60]);
    }
}

TEST_CASE("random play on 5x5 records legal games that end as the protocol says",
          "[evaluate][sized]") {
    const sized::SizedTablebase tb = sized::build_sized_tablebase(5);
    const auto g = play_protocol(sized_random_policy(), Defender::Random, tb, 40, 3, 4, true);
    REQUIRE(g.games == 120);
    std::size_t mates = 0;
    for (std::size_t i = 0; i < g.games; ++i) {
        sized::Position p = g.starts[i];
        int white_moves = 0;
        for (const sized::Move m : g.moves[i]) {
            REQUIRE(sized::legal_moves(p).contains(m));
            white_moves += p.side_to_move == Color::White;
            p = make_move(p, m);
        }
        CHECK(white_moves == g.lengths[i]);
        CHECK(bool(g.mated[i]) == sized::is_checkmate(p));
        mates += g.mated[i];
        // Every game that is not mate is drawn: stalemate, the rook taken, or the fifty moves.
        if (!g.mated[i])
            CHECK((sized::is_stalemate(p) || !p.has_rook() || g.lengths[i] == FiftyMoveLimit));
    }
    CHECK(mates == g.mates);
    CHECK(g.draw_fraction == Approx(double(g.games - mates) / double(g.games)));
    // The same seed plays the same games.
    const auto again = play_protocol(sized_random_policy(), Defender::Random, tb, 40, 3, 4);
    CHECK(again.lengths == g.lengths);
}

TEST_CASE("the evaluation by components equals plain value iteration on 4x4 and 5x5",
          "[evaluate][sized]") {
    // 4x4 only under the sanitizers: the same code paths on the smaller graph.
    for (int n : testing::Sanitized ? std::vector{4} : std::vector{4, 5}) {
        const sized::SizedTablebase tb = sized::build_sized_tablebase(n);
        const sized::SizedGraph g(tb);
        // Policies with no cycle (DTM-optimal), one cycle through everything (random), and
        // cycles that are left or not: the DTM-optimal moves or a king step by the rook, half
        // and half; king steps beside the rook only, which never mate.
        const SizedMovePolicy half = [&tb](const sized::Position& p, SizedMoveDistribution& out) {
            for (sized::Move m : tb.best_moves(p)) out.add(m);
            const double optimal = out.total_weight();
            SizedMoveDistribution steps;
            for (sized::Move m : legal_moves(p))
                if (m.from() == p.white_king && distance(m.to(), p.white_rook) == 1) steps.add(m);
            for (const auto& m : steps) out.add(m.move, optimal / double(steps.size()));
        };
        const SizedMovePolicy shuffle = [](const sized::Position& p, SizedMoveDistribution& out) {
            for (sized::Move m : legal_moves(p))
                if (m.from() == p.white_king && distance(m.to(), p.white_rook) == 1) out.add(m);
            if (out.empty())
                for (sized::Move m : legal_moves(p)) out.add(m);
        };
        const std::pair<const char*, SizedMovePolicy> policies[] = {
            {"tablebase", sized_tablebase_policy(tb)},
            {"random", sized_random_policy()},
            {"half", half},
            {"shuffle", shuffle}};
        for (const auto& [name, policy] : policies)
            for (Defender d : {Defender::Random, Defender::Optimal}) {
                INFO("n = " << n << ", " << name << " against the " << to_string(d) << " defender");
                const ExactEvaluation ours = evaluate_exact(g, policy, d);
                const testing::PlainEvaluation plain = testing::plain_evaluation(g, policy, d);
                REQUIRE(ours.converged);
                CHECK(ours.forced_draw_starts == plain.forced_draw_starts);
                double e_gap = 0, draw_gap = 0;
                for (std::uint32_t w = 0; w < g.white_count(); ++w) {
                    REQUIRE(std::isinf(ours.expected_moves[w]) ==
                            std::isinf(plain.expected_moves[w]));
                    if (!std::isinf(plain.expected_moves[w]))
                        e_gap = std::max(
                            e_gap, std::abs(ours.expected_moves[w] - plain.expected_moves[w]));
                    draw_gap = std::max(
                        draw_gap, std::abs(ours.draw_probability[w] - plain.draw_probability[w]));
                }
                CHECK(e_gap < 1e-9);
                CHECK(draw_gap < 1e-9);
                // The cases do what they are here for: cycles to iterate, draws to find.
                if (name != std::string("tablebase")) CHECK(ours.sweeps > 1);
                if (name == std::string("shuffle")) CHECK(ours.forced_draw_starts > 0);
            }
    }
}

TEST_CASE("on n x n up to 8x8 DTM-optimal play against the best defence takes the mean DTM",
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

TEST_CASE("at n = 8 the n x n evaluator's figures are the 8x8 evaluator's", "[evaluate][sized]") {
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

namespace {

// The hand-made strategy of the graph's board.
MovePolicy manual_policy_for(const PositionGraph&) {
    return krk::manual_policy();
}
SizedMovePolicy manual_policy_for(const sized::SizedGraph&) {
    return krk::sized_manual_policy();
}

// The largest difference between two evaluations of the same starts: in the expected moves
// where they are finite, and in the draw probability.
double max_gap(const ExactEvaluation& a, const ExactEvaluation& b, std::uint32_t starts) {
    double gap = 0;
    for (std::uint32_t w = 0; w < starts; ++w) {
        if (!std::isinf(a.expected_moves[w]) && !std::isinf(b.expected_moves[w]))
            gap = std::max(gap, std::abs(a.expected_moves[w] - b.expected_moves[w]));
        gap = std::max(gap, std::abs(a.draw_probability[w] - b.draw_probability[w]));
    }
    return gap;
}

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

TEST_CASE("the n x n hand-made strategy commutes with the 8 symmetries", "[evaluate][sized]") {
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

TEMPLATE_TEST_CASE("asking the hand-made strategy once per class gives the same values",
                   "[evaluate]", Tablebase, sized::SizedTablebase) {
    using T = testing::Tables<TestType>;
    const typename T::Graph g(T::solved(T::QuickSize));
    for (Defender d : {Defender::Random, Defender::Optimal}) {
        INFO("against the " << to_string(d) << " defender");
        const ExactEvaluation every = evaluate_exact(g, manual_policy_for(g), d);
        const ExactEvaluation once =
            evaluate_exact(g, manual_policy_for(g), d, PolicySymmetry::Symmetric);
        REQUIRE(once.mates == every.mates);
        REQUIRE(once.forced_draw_starts == every.forced_draw_starts);
        REQUIRE(max_gap(once, every, g.white_count()) < 1e-9);
    }
}

TEST_CASE("asking a learned, the tablebase or the random policy once per class changes no value",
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
        {"learned, bare", sized_learned_policy(q)},
        {"tablebase", sized_tablebase_policy(tb)},
        {"random", sized_random_policy()}};
    for (const auto& [name, policy] : policies)
        for (Defender d : {Defender::Random, Defender::Optimal}) {
            INFO(name << " against the " << to_string(d) << " defender");
            const ExactEvaluation every = evaluate_exact(g, policy, d);
            const ExactEvaluation once = evaluate_exact(g, policy, d, PolicySymmetry::Symmetric);
            REQUIRE(once.forced_draw_starts == every.forced_draw_starts);
            for (std::uint32_t w = 0; w < g.white_count(); ++w)
                REQUIRE(std::isinf(once.expected_moves[w]) == std::isinf(every.expected_moves[w]));
            CHECK(max_gap(once, every, g.white_count()) < 1e-9);
        }
}
