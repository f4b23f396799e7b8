#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <limits>
#include <unordered_map>

#include "board/index.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/aliasing_estimate.hpp"
#include "domains/krk/diagnose.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/refine.hpp"
#include "domains/krk/scratch.hpp"
#include "learner/flat.hpp"
#include "learner/train.hpp"
#include "relations/pool.hpp"
#include "tablebase/play.hpp"
#include "tablebase/retrograde.hpp"
#include "tests/sanitized.hpp"

using namespace rookie;
using namespace rookie::learn;

namespace {

// Two states. State 0 offers only action 1 (reward 0, to state 1); state 1 offers only action 0
// (reward 2, the end). Every episode takes the same path, so the updates can be done by hand.
struct Chain {
    using State = int;
    int action_count() const { return 2; }
    State start(Rng&) const { return 0; }
    RStateKey rstate(State s) const { return RStateKey(s); }
    ActionMask applicable(State s) const { return s == 0 ? 0b10 : 0b01; }
    Step<State> step(State s, int, Rng&) const {
        if (s == 0) return {0.0, 1, false, false};
        return {2.0, 1, true, true};
    }
};
static_assert(Domain<Chain>);

// A W x H grid with the paper's relations and r-actions: r-state = in_corner (goal not on the
// agent's row or column); r-action 0 reduces the Manhattan distance, 1 increases it.
struct MiniGrid {
    struct State {
        int x, y, gx, gy;
    };
    int w = 5, h = 5;
    int action_count() const { return 2; }
    State start(Rng& rng) const {
        std::uniform_int_distribution<int> X(0, w - 1), Y(0, h - 1);
        for (;;) {
            State s{X(rng), Y(rng), X(rng), Y(rng)};
            if (s.x != s.gx || s.y != s.gy) return s;
        }
    }
    bool corner(const State& s) const {
        return (s.x == 0 || s.x == w - 1) && (s.y == 0 || s.y == h - 1) && s.x != s.gx &&
               s.y != s.gy;
    }
    RStateKey rstate(const State& s) const { return corner(s); }
    ActionMask applicable(const State& s) const { return corner(s) ? 0b01 : 0b11; }
    int dist(const State& s) const { return std::abs(s.x - s.gx) + std::abs(s.y - s.gy); }
    Step<State> step(const State& s, int a, Rng& rng) const {
        std::vector<State> next;
        const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
            State t = s;
            t.x += dx[k];
            t.y += dy[k];
            if (t.x < 0 || t.y < 0 || t.x >= w || t.y >= h) continue;
            if ((a == 0) == (dist(t) < dist(s))) next.push_back(t);
        }
        const State t = next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(rng)];
        const bool done = dist(t) == 0;
        return {done ? 1.0 : 0.0, t, done, done};
    }
    // The primitive view for flat Q-learning: state id and four moves.
    int primitive_count() const { return 4; }
    RStateKey state_id(const State& s) const {
        return RStateKey(((s.x * h + s.y) * w + s.gx) * h + s.gy);
    }
    ActionMask primitive_applicable(const State& s) const {
        ActionMask m = 0;
        if (s.x + 1 < w) m |= 1;
        if (s.x > 0) m |= 2;
        if (s.y + 1 < h) m |= 4;
        if (s.y > 0) m |= 8;
        return m;
    }
    Step<State> primitive_step(const State& s, int a, Rng&) const {
        State t = s;
        const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
        t.x += dx[a];
        t.y += dy[a];
        const bool done = dist(t) == 0;
        return {done ? 1.0 : 0.0, t, done, done};
    }
};
static_assert(Domain<MiniGrid>);
static_assert(PrimitiveDomain<MiniGrid>);

// The settings of the updates worked by hand below: alpha 0.1, gamma 0.9, greedy.
LearnerSettings by_hand_settings(learn::Method method) {
    LearnerSettings set;
    set.method = method;
    set.alpha = 0.1;
    set.gamma = 0.9;
    set.epsilon = 0;
    return set;
}

}  // namespace

TEST_CASE("one-step rQ-learning updates as Table 1, by hand", "[learner]") {
    Chain d;
    QTable q;
    const LearnerSettings set = by_hand_settings(learn::Method::OneStep);
    Rng rng(1);
    learn_episode(d, q, set, rng);
    CHECK(q.value(0, 1) == Approx(0.0));  // 0 + 0.1 (0 + 0.9 * 0 - 0)
    CHECK(q.value(1, 0) == Approx(0.2));  // 0 + 0.1 (2 - 0)
    learn_episode(d, q, set, rng);
    CHECK(q.value(0, 1) == Approx(0.018));  // 0 + 0.1 (0 + 0.9 * 0.2 - 0)
    CHECK(q.value(1, 0) == Approx(0.38));   // 0.2 + 0.1 (2 - 0.2)
    CHECK(q.entry(1, 0).visits == 2);
}

TEST_CASE("Watkins's Q(lambda) spreads the TD error along the trace, by hand", "[learner]") {
    Chain d;
    QTable q;
    LearnerSettings set = by_hand_settings(learn::Method::QLambda);
    set.lambda = 0.9;
    Rng rng(1);
    learn_episode(d, q, set, rng);
    // Step 2's error 2 reaches (0, 1) through its trace gamma * lambda = 0.81.
    CHECK(q.value(1, 0) == Approx(0.2));
    CHECK(q.value(0, 1) == Approx(0.1 * 2 * 0.81));
}

TEST_CASE("the visits schedule uses 1/n", "[learner]") {
    Chain d;
    QTable q;
    LearnerSettings set;
    set.method = learn::Method::OneStep;
    set.schedule = AlphaSchedule::Visits;
    set.epsilon = 0;
    Rng rng(1);
    learn_episode(d, q, set, rng);
    CHECK(q.value(1, 0) == Approx(2.0));  // alpha = 1/1
    learn_episode(d, q, set, rng);
    CHECK(q.value(1, 0) == Approx(2.0));              // the target is 2 again
    CHECK(q.value(0, 1) == Approx(0.5 * 0.9 * 2.0));  // alpha = 1/2 on the second visit
}

TEST_CASE("the grid's two r-actions are learned in a handful of episodes", "[learner]") {
    MiniGrid d;
    QTable q;
    LearnerSettings set;
    Rng rng(5);
    train(d, q, set, rng, 0, 30);
    // Reducing the distance is preferred where there is a choice: greedy play is optimal.
    REQUIRE(q.greedy(0, 0b11) == 0);
    Rng eval(9);
    double steps = 0, optimal = 0;
    for (int i = 0; i < 500; ++i) {
        Rng copy = eval;
        const auto s = d.start(copy);
        optimal += d.dist(s);
        steps += play_greedy(d, q, eval).steps;
    }
    REQUIRE(steps == optimal);
}

TEST_CASE("flat Q-learning on the primitive view learns the grid too", "[learner]") {
    MiniGrid d;
    FlatView flat(d);
    QTable q;
    LearnerSettings set;
    set.gamma = 0.9;
    Rng rng(3);
    TrainHooks hooks;
    hooks.curve_every = 500;
    const auto early = train(flat, q, set, rng, 0, 500, hooks);
    const auto late = train(flat, q, set, rng, 500, 8000, hooks);
    REQUIRE(q.rstates() > 300);  // primitive states, not two r-states
    REQUIRE(late.curve.back().mean_steps < early.curve.front().mean_steps);
}

namespace {

// A board's tablebase, graph and r-space tables, for the tests that run on both boards: the
// 8x8 one and 6x6 (small enough to build in a few milliseconds, large enough for every
// r-action to matter).
template <class P>
struct KrkWorld;

template <>
struct KrkWorld<Position> {
    Tablebase tb = build_tablebase();
    PositionGraph graph{tb};
    krk::KrkTables tables{graph, tb};
    using Distribution = MoveDistribution;
    static MovePolicy analysed(const QTable& q) { return krk::learned_policy(q); }
};

template <>
struct KrkWorld<sized::Position> {
    sized::SizedTablebase tb = sized::build_sized_tablebase(6);
    sized::SizedGraph graph{tb};
    krk::SizedKrkTables tables{graph, tb};
    using Distribution = SizedMoveDistribution;
    static SizedMovePolicy analysed(const QTable& q) { return krk::sized_learned_policy(q); }
};

}  // namespace

TEMPLATE_TEST_CASE("the same seed gives the same Q-table, bit for bit, with or without tables",
                   "[learner]", Position, sized::Position) {
    const KrkWorld<TestType> w;
    LearnerSettings set;
    set.schedule = AlphaSchedule::Visits;
    for (Defender defender : {Defender::Random, Defender::Optimal}) {
        krk::BasicKrkTableDomain<TestType> fast(defender, w.tables);
        krk::BasicKrkDomain<TestType> direct(defender, w.tb);
        QTable a, b, c;
        Rng ra(17), rb(17), rc(18);
        train(fast, a, set, ra, 0, 150);
        train(direct, b, set, rb, 0, 150);
        train(fast, c, set, rc, 0, 150);
        REQUIRE(a.pairs() > 100);
        REQUIRE(a == b);
        REQUIRE_FALSE(a == c);
    }
}

TEMPLATE_TEST_CASE("every offered r-action steps alike with or without tables", "[learner]",
                   Position, sized::Position) {
    // Start by start, each offered r-action (any_move too, whose moves the tables keep only
    // where nothing else is offered) from the same generator: the same position after the
    // defender's reply, the same reward, the same end, and the generators still in step.
    const KrkWorld<TestType> w;
    for (Defender defender : {Defender::Random, Defender::Optimal}) {
        krk::BasicKrkTableDomain<TestType> fast(defender, w.tables);
        krk::BasicKrkDomain<TestType> direct(defender, w.tb);
        Rng starts(5);
        long differ = 0, any_moves = 0, steps = 0;
        for (int game = 0; game < 300; ++game) {
            Rng rf = starts, rd = starts;
            const krk::KrkTableState sf = fast.start(rf);
            const krk::BasicKrkState<TestType> sd = direct.start(rd);
            starts = rf;
            differ += w.graph.id(sd.position) != sf.w || rf != rd;
            REQUIRE(fast.applicable(sf) == direct.applicable(sd));
            REQUIRE(fast.rstate(sf) == direct.rstate(sd));
            for (ActionMask m = fast.applicable(sf); m; m &= m - 1) {
                const int a = std::countr_zero(m);
                const auto f = fast.step(sf, a, rf);
                const auto d = direct.step(sd, a, rd);
                ++steps;
                any_moves +=
                    a == krk::RActionCount - 1 && (m & (m - 1)) == 0 && fast.applicable(sf) != m;
                differ += f.reward != d.reward || f.done != d.done || f.success != d.success ||
                          f.truncated != d.truncated || rf != rd;
                if (!f.done || f.truncated) differ += f.next.w != w.graph.id(d.next.position);
            }
        }
        CAPTURE(defender == Defender::Random);
        REQUIRE(steps > 1000);
        REQUIRE(any_moves > 200);  // any_move where something else is offered
        REQUIRE(differ == 0);
    }
}

TEST_CASE("a short KRK training run mates every game of a small evaluation", "[learner]") {
    const Tablebase tb = build_tablebase();
    const PositionGraph graph(tb);
    const krk::KrkTables tables(graph, tb);
    krk::KrkTableDomain domain(Defender::Random, tables);
    QTable q;
    LearnerSettings set;
    set.schedule = AlphaSchedule::Visits;
    Rng rng(1);
    TrainHooks hooks;
    hooks.curve_every = 100;
    const auto result = train(domain, q, set, rng, 0, 400, hooks);
    REQUIRE(result.curve.size() == 4);
    const auto games = play_protocol(krk::learned_policy(q), Defender::Random, tb, 30, 1, 2);
    REQUIRE(games.mates == 30);
}

TEST_CASE("the per-r-state costs of a learned policy add up to its gap to the reference",
          "[learner]") {
    const Tablebase tb = build_tablebase();
    const PositionGraph graph(tb);
    const krk::KrkTables tables(graph, tb);
    const int rounds = testing::Sanitized ? 1 : 2;  // of policy iteration
    const auto best = krk::optimize_rspace(tables, Defender::Random, {}, rounds);
    krk::KrkTableDomain domain(Defender::Random, tables);
    QTable q;
    LearnerSettings set;
    set.schedule = AlphaSchedule::Visits;
    Rng rng(8);
    train(domain, q, set, rng, 0, 1000);
    const double learned =
        evaluate_exact(graph, krk::learned_policy(q), Defender::Random).mean_white_moves;
    const double reference =
        evaluate_exact(graph, krk::rspace_move_policy(tables, best.best), Defender::Random)
            .mean_white_moves;
    const auto diffs = krk::compare_to_reference(
        tables, [&](std::uint32_t w) { return krk::learned_choice(q, tables, w); }, best.best,
        Defender::Random);
    double sum = 0;
    for (const auto& d : diffs) sum += d.cost;
    REQUIRE(diffs.size() > 10);
    // The performance-difference identity: exact, not an estimate.
    REQUIRE(sum == Approx(learned - reference).margin(1e-6));
    REQUIRE(best.steps.size() == std::size_t(rounds));
    REQUIRE(best.best_mean == Approx(reference).margin(1e-9));

    // A random start for the optimiser: fixed by its seed, one offered r-action (never
    // any_move) for every r-state that offers one.
    const auto r1 = krk::random_rspace_policy(tables, 1);
    REQUIRE(r1 == krk::random_rspace_policy(tables, 1));
    REQUIRE(r1 != krk::random_rspace_policy(tables, 2));
    std::unordered_map<krk::RState, ActionMask> offered;
    for (std::uint32_t w = 0; w < graph.white_count(); ++w)
        offered[tables.rstate(w)] |= tables.applicable(w);
    std::size_t with_choice = 0;
    for (const auto& [s, mask] : offered)
        with_choice += (mask & ~(ActionMask{1} << (krk::RActionCount - 1))) != 0;
    REQUIRE(r1.size() == with_choice);
    for (const auto& [s, a] : r1) {
        REQUIRE(a != krk::RActionCount - 1);
        REQUIRE((offered.at(s) >> a & 1));
    }
}

// The diagnosis of the r-space, on 6x6 (fast under the sanitizers too): its costs add up to
// the exact gap, and every part is what domains/krk/diagnose.hpp says it is.
TEST_CASE("the r-space diagnosis adds up to the gap and splits it into parts that hold",
          "[learner]") {
    const KrkWorld<sized::Position> world;
    const auto& tables = world.tables;
    const std::vector<double> optimum = sized_expectimax_values(world.graph);
    QTable q;
    LearnerSettings set;
    set.schedule = AlphaSchedule::Visits;
    Rng rng(5);
    krk::SizedKrkTableDomain domain(Defender::Random, tables);
    train(domain, q, set, rng, 0, 300);
    const std::function<int(std::uint32_t)> manual = [&](std::uint32_t w) {
        return krk::rspace_choice(tables, {}, w);
    };
    const std::function<int(std::uint32_t)> learned = [&](std::uint32_t w) {
        return krk::learned_choice(q, tables, w);
    };
    double optimum_mean = 0;
    for (double v : optimum) optimum_mean += v;
    optimum_mean /= double(optimum.size());
    for (const bool is_manual : {true, false}) {
        INFO((is_manual ? "the hand-made strategy" : "a policy learned in 300 games"));
        const auto d = krk::diagnose_rspace(tables, is_manual ? manual : learned, optimum);
        const auto policy =
            is_manual ? krk::rspace_move_policy(tables, {}) : krk::learned_policy(q, tables);
        const auto eval = evaluate_exact(world.graph, policy, Defender::Random);
        REQUIRE(eval.forced_draw_starts == 0);
        // The performance-difference identity: the costs are the exact gap.
        CHECK(d.policy_mean == Approx(eval.mean_white_moves).margin(1e-8));
        CHECK(d.optimum_mean == Approx(optimum_mean).margin(1e-12));
        CHECK(d.cost == Approx(eval.mean_white_moves - optimum_mean).margin(1e-8));
        CHECK(d.cost > 0.5);
        CHECK(d.vocabulary + d.aliasing + d.choice == Approx(d.cost).margin(1e-9));
        CHECK(d.coverage + d.instantiation == Approx(d.vocabulary).margin(1e-9));
        long aliased = 0, unserved = 0;
        double share = 0;
        for (const auto& r : d.rstates) {
            share += r.visit_share;
            CHECK(r.coverage >= -1e-12);
            CHECK(r.instantiation >= -1e-12);
            CHECK(r.aliasing >= -1e-12);
            if (is_manual) CHECK(r.choice >= -1e-9);  // one r-action per r-state
            CHECK((r.unserved > 0) == (r.aliasing > 1e-9));
            aliased += r.unserved > 0;
            unserved += r.unserved;
            long needed = 0;  // every start needs at least one r-action
            for (long n : r.needed_by) needed += n;
            CHECK(needed >= r.positions);
            CHECK(r.unserved <= r.positions - r.needed_by[std::size_t(r.best_single)]);
            if (!r.unserved) continue;
            // The two examples are of the r-state and want different r-actions: the unserved
            // one loses by playing a_S, the served one by playing the other.
            REQUIRE(r.unserved_example != krk::RStateDiagnosis::NoStart);
            REQUIRE(r.served_example != krk::RStateDiagnosis::NoStart);
            CHECK(tables.rstate(r.unserved_example) == r.rstate);
            CHECK(tables.rstate(r.served_example) == r.rstate);
            CHECK(d.q(r.unserved_example, r.needed) <
                  d.q(r.unserved_example, r.best_single) - 1e-9);
            // At the served one, `needed` is not among the best offered, and a_S is among them
            // exactly where the diagnosis says so.
            double best = std::numeric_limits<double>::infinity();
            for (ActionMask m = tables.applicable(r.served_example); m; m &= m - 1)
                best = std::min(best, d.q(r.served_example, std::countr_zero(m)));
            CHECK(d.q(r.served_example, r.needed) > best + 1e-9);
            CHECK((d.q(r.served_example, r.best_single) <= best + 1e-9) == r.served_by_single);
        }
        CHECK(share == Approx(1.0).margin(1e-9));
        CHECK(aliased == d.rstates_aliased);
        CHECK(unserved == d.unserved_starts);
        CHECK(aliased > 10);
        // Costliest first.
        for (std::size_t i = 1; i < d.rstates.size(); ++i)
            CHECK(d.rstates[i - 1].cost >= d.rstates[i].cost);
    }
}

// The ablation's view of the tables (6x6): a relation left out is out of every r-state and
// nothing else changes; an r-action left out is never offered, any_move taking its place where
// nothing else is.
TEST_CASE(
    "a view of the tables leaves a relation out of the r-state and an r-action out of "
    "the offers",
    "[learner]") {
    const KrkWorld<sized::Position> world;
    const auto& full = world.tables;
    int relation = 0, raction = 0;
    while (krk::relation_table()[std::size_t(relation)].name != "kings_close") ++relation;
    while (krk::raction_name(raction) != "take_opposition") ++raction;
    const krk::RSpaceView view{
        .relations = ~(krk::RState{1} << relation) & ((krk::RState{1} << krk::RelationCount) - 1),
        .ractions = ~(ActionMask{1} << raction)};
    const krk::SizedKrkTables part(world.graph, world.tb, view);
    const ActionMask any = ActionMask{1} << (krk::RActionCount - 1);
    long merged = 0;
    for (std::uint32_t w = 0; w < world.graph.white_count(); ++w) {
        REQUIRE(part.rstate(w) == (full.rstate(w) & view.relations));
        merged += part.rstate(w) != full.rstate(w);
        const ActionMask rest = full.applicable(w) & ~(ActionMask{1} << raction);
        if (rest & ~any) {
            REQUIRE(part.applicable(w) == rest);
        } else {  // only take_opposition was offered: any_move now, with every legal move
            REQUIRE(part.applicable(w) == any);
            REQUIRE(part.moves(w, krk::RActionCount - 1) != 0);
        }
        for (int a = 0; a + 1 < krk::RActionCount; ++a)
            if (part.applicable(w) >> a & 1) REQUIRE(part.moves(w, a) != 0);
    }
    CHECK(merged > 0);
    CHECK(part.view() == krk::RSpaceView{view.relations, view.ractions | any});
    // Relabelled tables: other r-states, the same offers and moves.
    const auto relabelled =
        full.relabelled([&](std::uint32_t, krk::RState s) { return s & view.relations; });
    for (std::uint32_t w = 0; w < world.graph.white_count(); ++w) {
        REQUIRE(relabelled.rstate(w) == (full.rstate(w) & view.relations));
        REQUIRE(relabelled.applicable(w) == full.applicable(w));
        REQUIRE(relabelled.white_moves(w).size() == full.white_moves(w).size());
    }
}

// The estimate from played games (6x6): the recorder sees every move the learner plays, and
// the estimate is made of those moves alone, the same for the same seed.
TEST_CASE("the aliasing estimate reads the recorded games and nothing else", "[learner]") {
    const KrkWorld<sized::Position> world;
    const auto& tables = world.tables;
    auto play = [&](std::uint64_t seed, long games) {
        krk::PlayedGames played;
        const krk::SizedKrkTableDomain inner(Defender::Random, tables);
        krk::RecordingDomain recording(inner, played);
        LearnerSettings set;
        set.method = Method::Model;
        set.schedule = AlphaSchedule::Visits;
        set.epsilon = ModelEpsilon;
        QTable q;
        Rng rng(seed);
        const auto result = train(recording, q, set, rng, 0, games);
        CHECK(result.episodes_done == games);
        return played;
    };
    const krk::PlayedGames g = play(7, 400);
    REQUIRE(g.games == 400);
    long ends = 0;
    for (const auto& m : g.moves) {
        ends += m.end != krk::PlayedMove::End::None;
        CHECK((tables.applicable(m.w) >> m.raction & 1));  // only offered r-actions are played
    }
    CHECK(ends == 400);  // every game ends once, in mate or a draw
    const auto e = krk::estimate_aliasing(tables, g);
    CHECK(e.games == 400);
    CHECK(e.moves == long(g.moves.size()));
    long moves = 0;
    double sum = 0;
    for (const auto& r : e.rstates) {
        moves += r.moves;
        sum += r.aliasing;
        CHECK(r.aliasing >= 0);
        CHECK((r.split >= 0) == (r.aliasing > 0));
        if (r.split >= 0) {
            CHECK(r.split < int(krk::predicate_pool().size()));
            CHECK(r.needed != r.best_single);
        }
    }
    CHECK(moves == e.moves);
    CHECK(sum == Approx(e.aliasing));
    for (std::size_t i = 1; i < e.rstates.size(); ++i)
        CHECK(e.rstates[i - 1].aliasing >= e.rstates[i].aliasing);
    // Deterministic: the same seed, the same games, the same estimate.
    const auto again = krk::estimate_aliasing(tables, play(7, 400));
    REQUIRE(again.rstates.size() == e.rstates.size());
    CHECK(again.aliasing == e.aliasing);
}

TEST_CASE("a refinement's keys follow its splits down each r-state's tree", "[learner]") {
    krk::Refinement r;
    const krk::RState s = 0x123, other = 0x456;
    const auto root = r.key(s, 0);
    CHECK(krk::Refinement::rstate_of(root) == s);
    CHECK(krk::Refinement::depth_of(root) == 0);
    CHECK(r.key(s, ~std::uint64_t{0}) == root);  // nothing split: every start at the root
    r.split(root, 3);                            // by pool predicate 3
    const auto fails = r.key(s, 0), holds = r.key(s, std::uint64_t{1} << 3);
    CHECK(fails != holds);
    CHECK(fails != root);
    CHECK(krk::Refinement::depth_of(fails) == 1);
    CHECK(krk::Refinement::rstate_of(holds) == s);
    CHECK(r.key(s, std::uint64_t{1} << 4) == fails);  // other predicates do not matter
    r.split(holds, 7);
    CHECK(krk::Refinement::depth_of(r.key(s, (std::uint64_t{1} << 3) | (1u << 7))) == 2);
    CHECK(r.key(s, (std::uint64_t{1} << 3) | (1u << 7)) != r.key(s, std::uint64_t{1} << 3));
    CHECK(r.key(other, std::uint64_t{1} << 3) == r.key(other, 0));  // another r-state: unsplit
    CHECK(r.splits() == 2);
}

TEST_CASE("the model-based learner's values are the recorded model's, by hand", "[learner]") {
    Chain d;
    LearnerSettings set;
    set.method = Method::Model;
    set.gamma = 0.9;
    set.epsilon = 0;
    QTable q;
    Rng rng(1);
    train(d, q, set, rng, 0, 3);
    // Every episode: (0, 1) -> 1 with reward 0, then (1, 0) ends with reward 2.
    REQUIRE(q.entry(1, 0).q == Approx(2.0));
    REQUIRE(q.entry(1, 0).visits == 3);
    REQUIRE(q.entry(0, 1).q == Approx(0.9 * 2.0));
    REQUIRE(q.entry(0, 1).visits == 3);
    REQUIRE(q.pairs() == 2);  // nothing it did not try
}

// The model-based learner as the grid tests run it.
LearnerSettings grid_model_settings() {
    LearnerSettings set;
    set.method = Method::Model;
    set.gamma = 0.9;
    set.epsilon = 0.5;
    return set;
}

TEMPLATE_TEST_CASE("the learned policy read from the tables plays the same moves in every start",
                   "[learner]", Position, sized::Position) {
    const KrkWorld<TestType> w;
    krk::BasicKrkTableDomain<TestType> domain(Defender::Random, w.tables);
    // A few hundred games leave many r-states unvisited, so both fallbacks are exercised: the
    // hand-made order, and a shuffled one.
    for (const bool shuffled : {false, true}) {
        LearnerSettings set = grid_model_settings();
        if (shuffled) set.order = {5, 3, 11, 0, 7};
        QTable q(0, ActionOrder(set.order));
        Rng rng(9);
        train(domain, q, set, rng, 0, 300);
        const auto analysed = KrkWorld<TestType>::analysed(q);
        const auto tabled = krk::learned_policy(q, w.tables);
        typename KrkWorld<TestType>::Distribution a, b;
        std::size_t differ = 0;
        for (std::uint32_t s = 0; s < w.graph.white_count(); ++s) {
            std::vector<std::uint16_t> ma, mb;
            a.clear();
            b.clear();
            analysed(w.graph.white_position(s), a);
            tabled(w.graph.white_position(s), b);
            for (const auto& m : a) ma.push_back(m.move.raw());
            for (const auto& m : b) mb.push_back(m.move.raw());
            std::sort(ma.begin(), ma.end());
            std::sort(mb.begin(), mb.end());
            differ += ma != mb || ma.empty();
        }
        CAPTURE(shuffled);
        REQUIRE(differ == 0);
    }
}

// Two model-based learners of the mini grid on one seed: `a` has learned 300 episodes in one
// go, `b` nothing yet; each test trains `b` another way and compares.
struct ModelRuns {
    MiniGrid g;
    const LearnerSettings set = grid_model_settings();
    QTable a, b;
    Rng ra{7}, rb{7};
    ModelRuns() { train(g, a, set, ra, 0, 300); }
};

TEST_CASE_METHOD(ModelRuns,
                 "the model-based learner learns the grid, the same however often it publishes",
                 "[learner]") {
    TrainHooks hooks;
    hooks.checkpoint_every = 7;
    int checkpoints = 0;
    hooks.on_checkpoint = [&](long) { ++checkpoints; };
    train(g, b, set, rb, 0, 300, hooks);
    REQUIRE(checkpoints == 300 / 7);
    REQUIRE(a == b);
    REQUIRE(a.greedy(0, 0b11) == 0);  // towards the goal
    REQUIRE(a.value(0, 0) > a.value(0, 1));
}

TEST_CASE_METHOD(
    ModelRuns,
    "the model-based learner resumed from its stored model goes on as if it never stopped",
    "[learner]") {
    std::optional<RModel> first;
    train(g, b, set, rb, 0, 120, {}, &first);
    REQUIRE(first.has_value());
    const std::string bytes = first->to_bytes();
    auto back = RModel::from_bytes(bytes, b.order());
    REQUIRE(back.has_value());
    REQUIRE(*back == *first);
    REQUIRE(back->to_bytes() == bytes);
    train(g, b, set, rb, 120, 300, {}, &back);
    REQUIRE(a == b);
    // Bytes that are not a model: cut short, with a byte more, or with another magic.
    for (std::size_t n : {std::size_t{0}, std::size_t{3}, bytes.size() / 2, bytes.size() - 1})
        REQUIRE_FALSE(RModel::from_bytes(bytes.substr(0, n), b.order()).has_value());
    REQUIRE_FALSE(RModel::from_bytes(bytes + "x", b.order()).has_value());
    REQUIRE_FALSE(RModel::from_bytes("RMD2" + bytes.substr(4), b.order()).has_value());
}

TEST_CASE("an action order decides ties and where nothing is known", "[learner]") {
    const ActionOrder order(std::vector<int>{2, 0});  // then 1, 3, 4, ...
    REQUIRE(order.rank(2) == 0);
    REQUIRE(order.rank(0) == 1);
    REQUIRE(order.rank(1) == 2);
    REQUIRE(order.rank(3) == 3);
    REQUIRE(order.first(0b0111) == 2);
    REQUIRE(order.first(0b0011) == 0);
    REQUIRE(order.first(0) == -1);
    REQUIRE(!order.identity());
    REQUIRE(ActionOrder().identity());
    REQUIRE(order.sequence(4) == std::vector<int>{2, 0, 1, 3});
    QTable q(0.0, order);
    REQUIRE(q.greedy(9, 0b0111) == 2);  // an r-state never touched
    q.set(9, 1, {0.5, 1});
    REQUIRE(q.greedy(9, 0b0111) == 1);
    q.set(9, 0, {0.5, 1});
    REQUIRE(q.greedy(9, 0b0011) == 0);  // a tie: 0 comes before 1
    REQUIRE(QTable().greedy(9, 0b0110) == 1);
}

TEST_CASE("the n x n r-space tables and optimiser at n = 8 are the 8x8 ones", "[learner]") {
    const Tablebase tb = build_tablebase();
    const PositionGraph graph(tb);
    const krk::KrkTables tables(graph, tb);
    const sized::SizedTablebase tb8 = sized::build_sized_tablebase(8);
    const sized::SizedGraph graph8(tb8);
    const krk::SizedKrkTables tables8(graph8, tb8);
    REQUIRE(graph8.white_count() == graph.white_count());
    // Start by start (the two graphs number them otherwise): the same r-state, the same offered
    // r-actions, each with the same moves (any_move's where nothing else is offered).
    const ActionMask any = ActionMask{1} << (krk::RActionCount - 1);
    long differ = 0;
    // Every start; one in SanitizedStride under the sanitizers.
    for (std::uint32_t w8 = 0; w8 < graph8.white_count();
         w8 += std::uint32_t(testing::SanitizedStride)) {
        const std::uint32_t w = graph.id(sized::to_8x8(graph8.white_position(w8)));
        differ += tables8.rstate(w8) != tables.rstate(w);
        differ += tables8.applicable(w8) != tables.applicable(w);
        for (int a = 0; a < krk::RActionCount; ++a) {
            if (a == krk::RActionCount - 1 && (tables.applicable(w) & ~any)) continue;
            std::vector<std::string> mine, theirs;
            for (std::uint64_t m = tables8.moves(w8, a); m; m &= m - 1)
                mine.push_back(
                    sized::to_uci(tables8.white_moves(w8)[std::size_t(std::countr_zero(m))]));
            for (std::uint64_t m = tables.moves(w, a); m; m &= m - 1)
                theirs.push_back(to_uci(tables.white_moves(w)[std::size_t(std::countr_zero(m))]));
            differ += mine != theirs;
        }
    }
    REQUIRE(differ == 0);
    // Two rounds of policy iteration from the hand-made start (one under the sanitizers, where
    // the best policy found is then the start itself; cli's rspace optimize test takes two
    // rounds through the binary): the same policies and means.
    const int rounds = testing::Sanitized ? 1 : 2;
    const auto eight = krk::optimize_rspace(tables, Defender::Random, {}, rounds);
    const auto sized8 = krk::optimize_rspace(tables8, Defender::Random, {}, rounds);
    REQUIRE(sized8.steps.size() == eight.steps.size());
    for (std::size_t i = 0; i < eight.steps.size(); ++i) {
        CHECK(sized8.steps[i].mean_white_moves ==
              Approx(eight.steps[i].mean_white_moves).margin(1e-9));
        CHECK(sized8.steps[i].changed == eight.steps[i].changed);
    }
    CHECK(sized8.best == eight.best);
    CHECK(sized8.best_mean == Approx(eight.best_mean).margin(1e-9));
}

TEST_CASE("a pool tree's keys follow its splits, and say their path", "[learner]") {
    krk::PoolTree t;
    CHECK(t.leaf(0) == 1);
    CHECK(t.leaf(~std::uint64_t{0}) == 1);
    CHECK(t.describe(1) == "any");
    t.split(1, 3);
    CHECK(t.leaf(0) == 2);
    CHECK(t.leaf(std::uint64_t{1} << 3) == 3);
    CHECK(t.leaf(std::uint64_t{1} << 4) == 2);  // other predicates do not matter
    t.split(3, 7);
    CHECK(t.leaf((std::uint64_t{1} << 3) | (std::uint64_t{1} << 7)) == 7);
    CHECK(krk::PoolTree::depth(7) == 2);
    const auto& pool = krk::predicate_pool();
    CHECK(t.describe(6) == pool[3].name() + " & !" + pool[7].name());
    CHECK(t.describe(2) == "!" + pool[3].name());
    CHECK(t.splits() == 2);
}

TEST_CASE("the scratch learner learns from its games, and its greedy policy is symmetric",
          "[learner]") {
    const sized::SizedTablebase tb = sized::build_sized_tablebase(5);
    const sized::SizedGraph graph(tb);
    const std::vector<std::uint64_t> pool = krk::black_pool_masks(graph);
    REQUIRE(pool.size() == graph.black_count());
    krk::ScratchSettings set;
    set.block = 200;
    set.max_splits = 10;
    krk::ScratchLearner<sized::Position> learner(graph, pool, set, 5);
    learner.play_until(300);
    learner.play_until(1000);
    CHECK(learner.games() == 1000);
    CHECK(learner.tree().splits() > 0);
    CHECK(learner.tree().splits() <= 40);  // rounds at 200, 400, 600 and 800, 10 splits each
    CHECK(learner.transitions() > 1000);
    // Checkpoints change nothing: the same seed in one go gives the same tree and values.
    krk::ScratchLearner<sized::Position> once(graph, pool, set, 5);
    once.play_until(1000);
    const krk::ScratchPolicy a = learner.policy(), b = once.policy();
    CHECK(a.tree.nodes() == b.tree.nodes());
    CHECK(a.value == b.value);
    for (const auto& [leaf, v] : a.value) {
        CHECK(v >= 0);
        CHECK(v <= krk::ScratchDrawMoves);
    }
    // Greedy: the moves into one leaf, the least valued; mate where there is one.
    std::vector<int> chosen;
    long mates = 0;
    for (std::uint32_t w = 0; w < graph.white_count(); w += 97) {
        const sized::Position p = graph.white_position(w);
        std::vector<std::uint32_t> targets;
        for (const auto m : sized::legal_moves(p)) targets.push_back(graph.target(w, m));
        a.greedy(graph, pool, targets, chosen);
        REQUIRE(!chosen.empty());
        const bool can_mate = std::any_of(targets.begin(), targets.end(),
                                          [&](std::uint32_t t) { return graph.black_mated(t); });
        mates += can_mate;
        for (const int k : chosen) {
            const std::uint32_t t = targets[std::size_t(k)];
            if (can_mate) CHECK(graph.black_mated(t));
            if (!graph.black_mated(t) && !graph.black_stalemated(t))
                CHECK(a.tree.leaf(pool[t]) == a.tree.leaf(pool[targets[std::size_t(chosen[0])]]));
        }
    }
    CHECK(mates > 0);
    // The policy reads symmetric predicates only: evaluated at one start of each class, it
    // gives what it gives asked at every start.
    const SizedMovePolicy policy = krk::scratch_move_policy(graph, pool, a);
    const ExactEvaluation all = evaluate_exact(graph, policy, Defender::Random);
    const ExactEvaluation classes =
        evaluate_exact(graph, policy, Defender::Random, PolicySymmetry::Symmetric);
    CHECK(all.forced_draw_starts == classes.forced_draw_starts);
    if (!all.forced_draw_starts) CHECK(all.mean_white_moves == Approx(classes.mean_white_moves));
    CHECK(all.draw_probability_mean == Approx(classes.draw_probability_mean).margin(1e-9));
}
