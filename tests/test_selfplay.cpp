// Self-play (issue 28): the exact evaluator against a fixed defender, the defender that learns
// over its own relations, the defender that plans on its model of white, and the self-play
// service (experiments/self_play.hpp) with its stored pair.

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <set>

#include "domains/krk/defender.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/planning_defender.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/self_play.hpp"
#include "learner/train.hpp"
#include "store/defender_table.hpp"
#include "store/rookie_db.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_graph.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;
using namespace rookie::krk;

namespace {

struct Fixture {
    Tablebase tb = build_tablebase();
    PositionGraph graph{tb};
    KrkTables tables{graph, tb};
    DefenderTables view = defender_tables(graph);
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

// Every move of every black position: the random defender as a fixed one.
template <class Graph>
DefenderChoice every_move(const Graph& g) {
    DefenderChoice c;
    c.chosen.assign(g.black_count(), 0);
    for (std::uint32_t b = 0; b < g.black_count(); ++b) {
        c.chosen[b] = std::uint16_t((1u << g.black_targets(b).size()) - 1);
        if (g.black_can_take_rook(b)) c.chosen[b] |= DefenderChoice::Capture;
    }
    return c;
}

// The king steps to the starts of greatest DTM: the tablebase's longest resistance.
DefenderChoice longest_resistance(const PositionGraph& g, const Tablebase& tb) {
    DefenderChoice c;
    c.chosen.assign(g.black_count(), 0);
    for (std::uint32_t b = 0; b < g.black_count(); ++b) {
        const auto next = g.black_targets(b);
        int best = -1;
        for (const std::uint32_t w : next)
            best = std::max(best, *tb.probe(g.white_position(w)).dtm);
        for (std::size_t j = 0; j < next.size(); ++j)
            if (*tb.probe(g.white_position(next[j])).dtm == best)
                c.chosen[b] |= std::uint16_t(1u << j);
    }
    return c;
}

// A bare policy learned for `games` games against the random king (the default learner).
learn::QTable learned_white(const KrkTables& tables, long games, std::uint64_t seed) {
    KrkTableDomain domain(Defender::Random, tables);
    const learn::LearnerSettings set = learn::model_settings();
    learn::QTable q(set.q0, learn::ActionOrder(set.order));
    learn::Rng rng(seed);
    (void)learn::train(domain, q, set, rng, 0, games);
    return q;
}

}  // namespace

TEST_CASE(
    "against a fixed defender playing every move, a policy that never draws scores as "
    "against the random king",
    "[selfplay][evaluate]") {
    auto& f = fixture();
    const auto policy = tablebase_policy(f.tb);
    const auto random = evaluate_exact(f.graph, policy, Defender::Random);
    const auto fixed = evaluate_exact(f.graph, policy, every_move(f.graph));
    REQUIRE(fixed.converged);
    CHECK(fixed.defender == Defender::Policy);
    CHECK(fixed.forced_draw_starts == 0);
    CHECK(fixed.mean_white_moves == Approx(random.mean_white_moves).margin(1e-9));
    for (std::uint32_t w = 0; w < f.graph.white_count(); w += 97)
        REQUIRE(fixed.expected_moves[w] == Approx(random.expected_moves[w]).margin(1e-9));
}

TEST_CASE(
    "against the longest resistance as a fixed defender, DTM-optimal play takes each "
    "start's DTM",
    "[selfplay][evaluate]") {
    auto& f = fixture();
    const auto e =
        evaluate_exact(f.graph, tablebase_policy(f.tb), longest_resistance(f.graph, f.tb));
    REQUIRE(e.converged);
    CHECK(e.forced_draw_starts == 0);
    CHECK(e.mean_white_moves == Approx(9.8648).margin(5e-5));  // as against the optimal defender
    for (std::uint32_t w = 0; w < f.graph.white_count(); w += 101)
        REQUIRE(e.expected_moves[w] ==
                Approx(*f.tb.probe(f.graph.white_position(w)).dtm).margin(1e-9));
}

TEST_CASE(
    "a fixed defender that may take the rook holds the starts that can lose it, and choices "
    "of another board are refused",
    "[selfplay][evaluate]") {
    // On 5x5 (the random policy is one large component): it can hang the rook almost anywhere,
    // and a defender that plays every move, the capture included, holds every start the
    // random king can draw from, and never more than the optimal one.
    const sized::SizedTablebase tb = sized::build_sized_tablebase(5);
    const sized::SizedGraph g(tb);
    const auto random_white = sized_random_policy();
    const auto fixed = evaluate_exact(g, random_white, every_move(g), PolicySymmetry::None, 1);
    const auto optimal =
        evaluate_exact(g, random_white, Defender::Optimal, PolicySymmetry::None, 1);
    const auto random = evaluate_exact(g, random_white, Defender::Random, PolicySymmetry::None, 1);
    std::size_t drawable = 0;
    for (const double p : random.draw_probability) drawable += p > 1e-12;
    CHECK(drawable > 0);
    CHECK(fixed.forced_draw_starts == drawable);
    CHECK(fixed.forced_draw_starts <= optimal.forced_draw_starts);
    DefenderChoice wrong;
    wrong.chosen.assign(7, 1);
    CHECK_THROWS_AS(evaluate_exact(g, random_white, wrong, PolicySymmetry::None, 1),
                    std::invalid_argument);
}

TEST_CASE(
    "black's view is ten pool predicates, the learned defender's values stay in [0, 100] "
    "and its greedy choice is the replies of greatest value",
    "[selfplay][defender]") {
    auto& f = fixture();
    CHECK(black_relations().size() == 10);
    CHECK(black_view_hash().size() == 16);
    const learn::QTable white = learned_white(f.tables, 2000, 3);
    KrkTableDomain domain(Defender::Random, f.tables);
    LearnedDefender black(f.view, {});
    domain.set_learned_defender(&black);
    learn::Rng rng(7);
    for (int g = 0; g < 3000; ++g) {
        KrkTableState s = domain.start(rng);
        for (;;) {
            const auto step = domain.step(s, learned_choice(white, f.tables, s.w), rng);
            if (step.done) break;
            s = step.next;
        }
    }
    const auto values = black.values();
    REQUIRE(!values.empty());
    for (const auto& [k, v] : values) {
        REQUIRE(k < black.table_size());
        REQUIRE(v >= 0);
        REQUIRE(v <= DefenderDrawValue);
    }
    const DefenderChoice greedy = black.greedy(f.graph);
    for (std::uint32_t b = 0; b < f.graph.black_count(); b += 53) {
        if (f.graph.black_mated(b) || f.graph.black_stalemated(b)) continue;
        const auto next = f.graph.black_targets(b);
        double best = f.graph.black_can_take_rook(b) ? DefenderDrawValue : -1;
        for (const std::uint32_t w : next) best = std::max(best, black.value(b, w));
        for (std::size_t j = 0; j < next.size(); ++j)
            REQUIRE(((greedy.chosen[b] >> j & 1) != 0) == (black.value(b, next[j]) > best - 1e-12));
        REQUIRE(((greedy.chosen[b] & DefenderChoice::Capture) != 0) ==
                f.graph.black_can_take_rook(b));
    }
    // The values round-trip, and damaged ones are refused.
    LearnedDefender copy(f.view, {});
    copy.set_values(values);
    CHECK(copy.values() == values);
    CHECK_THROWS_AS(copy.set_values({{std::uint32_t(copy.table_size()), 1.0}}),
                    std::invalid_argument);
    CHECK_THROWS_AS(copy.set_values({{0, 100.5}}), std::invalid_argument);
    // The hand-made strategy mates against every defender: this one holds nothing.
    CHECK(evaluate_exact(f.graph, manual_policy(), greedy).forced_draw_starts == 0);
    // And no defender holds more than the optimal one.
    const auto bare = learned_policy(white, f.tables);
    CHECK(evaluate_exact(f.graph, bare, greedy).forced_draw_starts <=
          evaluate_exact(f.graph, bare, Defender::Optimal).forced_draw_starts);
}

TEST_CASE(
    "the planning defender, shown every move of a policy, holds what the optimal "
    "defender holds",
    "[selfplay][defender]") {
    // On 6x6 (fast): a bare learned policy's moves from every start, fed as if seen in games.
    const sized::SizedTablebase tb = sized::build_sized_tablebase(6);
    const sized::SizedGraph g(tb);
    const SizedKrkTables tables(g, tb);
    SizedKrkTableDomain domain(Defender::Random, tables);
    const learn::LearnerSettings set = learn::model_settings();
    learn::QTable q(set.q0, learn::ActionOrder(set.order));
    learn::Rng rng(5);
    (void)learn::train(domain, q, set, rng, 0, 2000);
    const auto white = learned_policy(q, tables);
    PlanningDefender<sized::Position> planner(tables, 0.0);
    std::vector<std::uint32_t> replies{0};
    for (std::uint32_t w = 0; w < g.white_count(); ++w) {
        const auto targets = tables.white_targets(w);
        for (std::uint64_t bits = tables.moves(w, learned_choice(q, tables, w)); bits;
             bits &= bits - 1) {
            const std::uint32_t b = targets[std::size_t(std::countr_zero(bits))];
            if (g.black_mated(b) || g.black_stalemated(b))
                planner.white_ended(w, b, g.black_mated(b));
            else
                (void)planner.reply(w, b, replies, rng);
        }
    }
    REQUIRE(planner.starts_seen() == g.white_count());
    planner.plan();
    const auto optimal = evaluate_exact(g, white, Defender::Optimal, PolicySymmetry::None, 1);
    const auto planned = evaluate_exact(g, white, planner.greedy(), PolicySymmetry::None, 1);
    INFO("optimal holds " << optimal.forced_draw_starts);
    CHECK(optimal.forced_draw_starts > 0);
    CHECK(planned.forced_draw_starts == optimal.forced_draw_starts);
}

TEST_CASE(
    "self-play runs are fixed by their seed, checkpoints change nothing, and the stored "
    "pair plays as it learned",
    "[selfplay][service]") {
    const rookie::testing::TempDir dir;
    SelfPlayOptions o;
    o.database = dir / "r.db";
    o.size = 6;
    o.seeds = {1, 2};
    o.games = {2000, 6000};
    o.schedule = SelfPlaySchedule::Repair;
    o.white_games = 2000;
    o.block = 1000;
    o.threads = 2;
    o.quiet = true;
    SelfPlayReport a, b;
    REQUIRE(!self_play(o, a));
    o.games = {6000};
    o.threads = 1;
    o.name = "pair";
    REQUIRE(!self_play(o, b));
    for (std::size_t i = 0; i < 2; ++i) {
        const SelfPlayPoint& x = a.runs[i].points.back();
        const SelfPlayPoint& y = b.runs[i].points.back();
        CHECK(x.white_random == y.white_random);
        CHECK(x.optimal_holds == y.optimal_holds);
        CHECK(x.black_holds == y.black_holds);
        CHECK(x.reverted == y.reverted);
        // A defender never holds more than the optimal one; repair sends r-states back.
        CHECK(x.black_holds <= x.optimal_holds);
        CHECK(x.planner_holds <= x.optimal_holds);
        CHECK(x.reverted >= a.runs[i].points.front().reverted);
    }
    CHECK(a.runs[0].points.front().reverted == 0);  // repair starts after white_games

    // The pair as stored: the defender's greedy choice is the one the run evaluated.
    const StoredDefender d = load_defender(o.database, "pair-black");
    CHECK(d.size == 6);
    CHECK(d.view == DefenderView::Relations);
    CHECK(d.holds == b.runs[0].points.back().black_holds);
    CHECK(d.optimal_holds == b.runs[0].points.back().optimal_holds);
    const sized::SizedTablebase tb = sized::build_sized_tablebase(6);
    const sized::SizedGraph g(tb);
    const SizedKrkTables tables(g, tb);
    const auto white = learned_policy(b.first_white, tables);
    CHECK(evaluate_exact(g, white, defender_choice(g, d), PolicySymmetry::None, 1)
              .forced_draw_starts == std::size_t(d.holds));
    const sized::SizedTablebase tb5 = sized::build_sized_tablebase(5);
    CHECK_THROWS_AS(defender_choice(sized::SizedGraph(tb5), d), std::runtime_error);
    // A taken name is refused before anything is learned; --force replaces it.
    SelfPlayReport c;
    const auto refused = self_play(o, c);
    REQUIRE(refused);
    CHECK(refused->message.find("'pair' exists") != std::string::npos);
    CHECK(c.runs.empty());
    CHECK_THROWS_WITH(load_defender(o.database, "nobody"), Catch::Contains("no defender 'nobody'"));
}

TEST_CASE("stored defender values parse back, and damaged ones are refused",
          "[selfplay][service]") {
    const std::vector<std::pair<std::uint32_t, double>> v = {{0, 1.5}, {1023, 100}, {70000, 0.25}};
    CHECK(parse_defender_values(defender_values_text(v)) == v);
    for (const char* bad : {"", "{}", "[[1]]", "[[1, 2, 3]]", "[[-1, 2]]", "[[1, 100.5]]",
                            "[[1, -0.1]]", "[[1, \"x\"]]", "[[4294967296, 1]]", "[1, 2]"})
        CHECK_FALSE(parse_defender_values(bad));
    SelfPlayOptions o;
    o.seeds = {};
    o.games = {10};
    SelfPlayReport r;
    CHECK(self_play(o, r)->message == "no seeds to learn on");
    o.seeds = {1};
    o.games = {10, 5};
    CHECK(self_play(o, r)->message == "the game counts must be positive and strictly ascending");
    o.games = {10};
    o.black.epsilon = 2;
    CHECK(self_play(o, r)->message == "--black-epsilon must be in [0, 1]");
    o.black.epsilon = 0.1;
    o.schedule = SelfPlaySchedule::Repair;
    o.white_games = 100;
    o.block = 50;
    o.games = {100, 175};
    CHECK(self_play(o, r)->message ==
          "--games: with --schedule repair, a count past 100 must end a round of 50 games (175 "
          "does not)");
}
