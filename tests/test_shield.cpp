#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/policies.hpp"
#include "domains/krk/shield.hpp"
#include "learner/train.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_graph.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tests/krk_world.hpp"

using namespace rookie;

namespace {

using rookie::testing::world;

// A policy as `rookie train --episodes N --seed S` learns it (Q(lambda), 1/n step sizes,
// against the random king), from a board's tables.
template <class P>
learn::QTable trained_on(const krk::BasicKrkTables<P>& tables, long games, std::uint64_t seed) {
    krk::BasicKrkTableDomain<P> domain(Defender::Random, tables);
    learn::QTable q;
    learn::LearnerSettings set;
    set.schedule = learn::AlphaSchedule::Visits;
    learn::Rng rng(seed);
    learn::train(domain, q, set, rng, 0, games);
    return q;
}
// The same on the 8x8 board.
learn::QTable trained(long episodes, std::uint64_t seed) {
    return trained_on(world().tables, episodes, seed);
}

// Every start gets the same r-action, whatever it does: the least helpful policy there is.
krk::Choices everywhere(int action) {
    return krk::Choices(world().graph.white_count(),
                        {std::uint8_t(action), krk::NoChoice, krk::NoChoice});
}

// Plays `games` games from start s under the budget shield against the random king: the
// budget starts at the bound and falls by one each move, every game ends in mate (never
// stalemate, never the rook lost) within the bound, and the mean length is the exact value
// within 4.5 standard errors.
template <class P>
void check_budget_games(const krk::BasicShield<P>& shield, const krk::Certificate& certificate,
                        const ExactEvaluation& exact, std::uint32_t s, int games, learn::Rng& rng) {
    const auto& g = shield.tables().graph();
    typename BoardTypes<P>::Distribution dist;
    const int bound = certificate.bound(s);
    double sum = 0, sum_sq = 0;
    for (int k = 0; k < games; ++k) {
        krk::BasicShieldedGame<P> game(shield, krk::ShieldMemory::Budget);
        P p = g.white_position(s);
        int moves = 0;
        for (;;) {
            game.moves(p, dist);
            REQUIRE(game.budget() == bound - moves);
            p = make_move(p, dist.sample(rng));
            ++moves;
            const auto replies = legal_moves(p);
            if (replies.empty()) {
                REQUIRE(in_check(p));
                break;
            }
            p = make_move(
                p, replies[std::uniform_int_distribution<std::size_t>(0, replies.size() - 1)(rng)]);
            REQUIRE(p.has_rook());
        }
        REQUIRE(moves <= bound);
        sum += moves;
        sum_sq += double(moves) * moves;
    }
    const double mean = sum / games;
    const double se = std::sqrt(std::max(1e-12, sum_sq / games - mean * mean) / games);
    INFO("start " << s << ": played " << mean << ", exact " << exact.expected_moves[s]);
    REQUIRE(std::abs(mean - exact.expected_moves[s]) < 4.5 * se + 1e-9);
}

}  // namespace

TEST_CASE("the hand-made proof: a bound for every start, consistent, never below the DTM",
          "[shield]") {
    const auto& w = world();
    const auto& g = w.graph;
    int longest = 0;
    for (std::uint32_t s = 0; s < g.white_count(); ++s) {
        const int bound = w.certificate.bound(s);
        REQUIRE(bound >= 1);
        // No strategy mates faster than perfect play: the tablebase is the independent check.
        REQUIRE(bound >= *w.tb.probe(g.white_position(s)).dtm);
        // The fixpoint equation: one of the hand-made r-action's moves realises the bound.
        const int manual = std::countr_zero(w.tables.applicable(s));
        int best = krk::Certificate::Unproven;
        for (std::uint64_t bits = w.tables.moves(s, manual); bits; bits &= bits - 1)
            best = std::min(best, w.certificate.after(w.tables.white_targets(
                                      s)[std::size_t(std::countr_zero(bits))]));
        REQUIRE(bound == best + 1);
        longest = std::max(longest, bound);
    }
    for (std::uint32_t b = 0; b < g.black_count(); ++b) {
        if (g.black_mated(b)) REQUIRE(w.certificate.after(b) == 0);
        if (g.black_stalemated(b) || g.black_can_take_rook(b))
            REQUIRE(w.certificate.after(b) == krk::Certificate::Unproven);
    }
    REQUIRE(longest == w.certificate.max_bound());
    // The proof is never longer than the hand-made strategy's own worst case.
    const auto manual = evaluate_exact(g, krk::manual_policy(), Defender::Optimal);
    REQUIRE(w.certificate.max_bound() <= manual.max_white_moves + 1e-9);
}

TEST_CASE(
    "a policy trained 5,000 games under the shield: no looping start, no draw, against "
    "any defender",
    "[shield]") {
    const auto& w = world();
    const learn::QTable q = trained(5000, 11);
    const auto bare = evaluate_exact(w.graph, krk::learned_policy(q), Defender::Optimal);
    REQUIRE(bare.forced_draw_starts > 0);  // the problem the shield solves
    const auto manual_random = evaluate_exact(w.graph, krk::manual_policy(), Defender::Random);
    const auto manual_optimal = evaluate_exact(w.graph, krk::manual_policy(), Defender::Optimal);
    const krk::Shield shield(w.tables, w.certificate, krk::learned_choices(q, w.tables));
    for (const auto memory : {krk::ShieldMemory::None, krk::ShieldMemory::Budget}) {
        INFO((memory == krk::ShieldMemory::None ? "progress" : "budget"));
        const auto optimal = krk::evaluate_shielded(shield, Defender::Optimal, memory);
        REQUIRE(optimal.starts == w.graph.white_count());
        REQUIRE(optimal.forced_draw_starts == 0);
        REQUIRE(optimal.mates == optimal.starts);
        REQUIRE(optimal.draw_probability_mean == 0.0);
        REQUIRE(optimal.max_white_moves <= w.certificate.max_bound() + 1e-9);
        REQUIRE(optimal.mean_white_moves < manual_optimal.mean_white_moves);
        const auto random = krk::evaluate_shielded(shield, Defender::Random, memory);
        REQUIRE(random.draw_probability_mean == 0.0);
        REQUIRE(random.mean_white_moves <= manual_random.mean_white_moves);
        // Every start's value is within the proof's bound for it.
        for (std::uint32_t s = 0; s < w.graph.white_count(); ++s)
            REQUIRE(optimal.expected_moves[s] <= w.certificate.bound(s) + 1e-9);
    }
}

TEST_CASE("the shield holds even for a policy that would hang the rook everywhere", "[shield]") {
    const auto& w = world();
    const krk::Shield shield(w.tables, w.certificate, everywhere(krk::RActionCount - 1));
    for (const auto memory : {krk::ShieldMemory::None, krk::ShieldMemory::Budget}) {
        const auto e = krk::evaluate_shielded(shield, Defender::Optimal, memory);
        REQUIRE(e.forced_draw_starts == 0);
        REQUIRE(e.draw_probability_mean == 0.0);
        REQUIRE(e.max_white_moves <= w.certificate.max_bound() + 1e-9);
    }
}

TEST_CASE("the memoryless shield evaluated on its own equals the general exact evaluator",
          "[shield]") {
    const auto& w = world();
    const learn::QTable q = trained(2000, 12);
    const krk::Shield shield(w.tables, w.certificate, krk::learned_choices(q, w.tables));
    krk::ShieldedGame game(shield, krk::ShieldMemory::None);
    const MovePolicy policy = [&](const Position& p, MoveDistribution& out) { game.moves(p, out); };
    for (const Defender d : {Defender::Random, Defender::Optimal}) {
        const auto general = evaluate_exact(w.graph, policy, d);
        const auto own = krk::evaluate_shielded(shield, d, krk::ShieldMemory::None);
        REQUIRE(general.forced_draw_starts == 0);
        REQUIRE(own.mean_white_moves == Approx(general.mean_white_moves).margin(1e-8));
        for (std::uint32_t s = 0; s < w.graph.white_count(); s += 97)
            REQUIRE(own.expected_moves[s] == Approx(general.expected_moves[s]).margin(1e-8));
    }
}

TEST_CASE("the budget shield in played games: its memory, within the bound, as evaluated",
          "[shield]") {
    const auto& w = world();
    const auto& g = w.graph;
    const learn::QTable q = trained(2000, 13);
    const krk::Shield shield(w.tables, w.certificate, krk::learned_choices(q, w.tables));
    const auto exact = krk::evaluate_shielded(shield, Defender::Random, krk::ShieldMemory::Budget);
    learn::Rng rng(5);
    for (const std::uint32_t s : {std::uint32_t(0), g.white_count() / 3, g.white_count() - 1})
        check_budget_games(shield, w.certificate, exact, s, 3000, rng);
}

namespace {

struct SizedWorld {
    sized::SizedTablebase tb;
    sized::SizedGraph graph{tb};
    krk::SizedProgressShield shield{graph};
    explicit SizedWorld(int n) : tb(sized::build_sized_tablebase(n)) {}
};

}  // namespace

TEST_CASE("the hand-made proof on the n x n graph is the 8x8 one at n = 8", "[shield]") {
    const SizedWorld eight(8);
    const krk::Certificate& c = eight.shield.certificate();
    REQUIRE(eight.graph.white_count() == world().graph.white_count());
    REQUIRE(c.max_bound() == world().certificate.max_bound());
    REQUIRE(c.mean_bound() == world().certificate.mean_bound());
}

TEST_CASE("a policy learned on 8x8 under the n x n shield: no looping start, no draw", "[shield]") {
    const learn::QTable q = trained(5000, 11);
    for (const int n : {5, 7}) {
        INFO(n << "x" << n);
        const SizedWorld w(n);
        const krk::Certificate& c = w.shield.certificate();
        const auto bare = evaluate_exact(w.graph, krk::sized_learned_policy(q), Defender::Optimal);
        REQUIRE(bare.forced_draw_starts > 0);  // the problem the shield solves on this board
        const SizedMovePolicy shielded = w.shield.policy(q);
        for (const Defender d : {Defender::Optimal, Defender::Random}) {
            const auto e = evaluate_exact(w.graph, shielded, d);
            REQUIRE(e.forced_draw_starts == 0);
            REQUIRE(e.mates == e.starts);
            // Exact up to value iteration's tolerance (the chain against the random king loops).
            REQUIRE(e.draw_probability_mean < 1e-9);
            REQUIRE(e.max_white_moves <= c.max_bound() + 1e-6);
            for (std::uint32_t s = 0; s < w.graph.white_count(); s += 13)
                REQUIRE(e.expected_moves[s] <= c.bound(s) + 1e-6);
        }
        // The proof's bounds are never below perfect play's distances (the tablebase checks it).
        for (std::uint32_t s = 0; s < w.graph.white_count(); s += 7)
            REQUIRE(c.bound(s) >= *w.tb.probe(w.graph.white_position(s)).dtm);
    }
}

namespace {

// The shield from the n x n tables, with the proof computed from them.
struct SizedTablesWorld {
    sized::SizedTablebase tb;
    sized::SizedGraph graph{tb};
    krk::SizedKrkTables tables{graph, tb};
    krk::Certificate certificate{tables};
    explicit SizedTablesWorld(int n) : tb(sized::build_sized_tablebase(n)) {}
};

// A distribution's moves as sorted UCI strings, to compare moves across boards and orders.
template <class Distribution>
std::vector<std::string> uci_of(const Distribution& d) {
    std::vector<std::string> out;
    for (const auto& m : d) {
        if constexpr (std::is_same_v<Distribution, MoveDistribution>)
            out.push_back(to_uci(m.move));
        else
            out.push_back(sized::to_uci(m.move));
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("the budget shield from the n x n tables: no looping start, no draw, within the bound",
          "[shield]") {
    for (const int n : {5, 6}) {
        INFO(n << "x" << n);
        const SizedTablesWorld w(n);
        const learn::QTable q = trained_on(w.tables, 300, 21);
        const auto bare = evaluate_exact(w.graph, krk::sized_learned_policy(q), Defender::Optimal);
        REQUIRE(bare.forced_draw_starts > 0);  // the problem the shield solves on this board
        const krk::Choices hang(w.graph.white_count(), {std::uint8_t(krk::RActionCount - 1),
                                                        krk::NoChoice, krk::NoChoice});
        for (const krk::Choices& choices : {krk::learned_choices(q, w.tables), hang}) {
            const krk::SizedShield shield(w.tables, w.certificate, choices);
            for (const Defender d : {Defender::Optimal, Defender::Random}) {
                const auto e = krk::evaluate_shielded(shield, d, krk::ShieldMemory::Budget);
                REQUIRE(e.starts == w.graph.white_count());
                REQUIRE(e.forced_draw_starts == 0);
                REQUIRE(e.mates == e.starts);
                REQUIRE(e.draw_probability_mean == 0.0);
                REQUIRE(e.max_white_moves <= w.certificate.max_bound() + 1e-9);
                REQUIRE(e.mean_white_moves <= w.certificate.mean_bound() + 1e-9);
                for (std::uint32_t s = 0; s < w.graph.white_count(); ++s)
                    REQUIRE(e.expected_moves[s] <= w.certificate.bound(s) + 1e-9);
            }
        }
    }
}

TEST_CASE("the memoryless shield from the n x n tables plays the progress shield's moves",
          "[shield]") {
    for (const int n : {5, 6}) {
        INFO(n << "x" << n);
        const SizedTablesWorld w(n);
        const krk::SizedProgressShield progress(w.graph);
        const learn::QTable q = trained_on(w.tables, 300, 22);
        const krk::SizedShield shield(w.tables, w.certificate, krk::learned_choices(q, w.tables));
        const SizedMovePolicy analysed = progress.policy(q);
        SizedMoveDistribution mine, theirs;
        long differ = 0;
        for (std::uint32_t s = 0; s < w.graph.white_count(); ++s) {
            REQUIRE(w.certificate.bound(s) == progress.certificate().bound(s));
            (void)shield.moves(s, w.certificate.bound(s), mine);
            theirs.clear();
            analysed(w.graph.white_position(s), theirs);
            differ += uci_of(mine) != uci_of(theirs);
        }
        REQUIRE(differ == 0);
    }
}

TEST_CASE("the n x n shield at n = 8 makes the 8x8 shield's choice in every start", "[shield]") {
    const auto& w = world();
    const SizedTablesWorld eight(8);
    const learn::QTable q = trained(2000, 12);
    const krk::Shield shield(w.tables, w.certificate, krk::learned_choices(q, w.tables));
    const krk::SizedShield sized(eight.tables, eight.certificate,
                                 krk::learned_choices(q, eight.tables));
    REQUIRE(eight.certificate.max_bound() == w.certificate.max_bound());
    MoveDistribution mine;
    SizedMoveDistribution theirs;
    long differ = 0;
    for (std::uint32_t s8 = 0; s8 < eight.graph.white_count(); ++s8) {
        const std::uint32_t s = w.graph.id(sized::to_8x8(eight.graph.white_position(s8)));
        REQUIRE(eight.certificate.bound(s8) == w.certificate.bound(s));
        // At the start's own bound (progress) and with budget to spare (the budget's slack).
        for (const int spare : {0, 2}) {
            const int budget = w.certificate.bound(s) + spare;
            const krk::ShieldChoice a = shield.moves(s, budget, mine);
            const krk::ShieldChoice b = sized.moves(s8, budget, theirs);
            differ += a.action != b.action || a.overridden != b.overridden ||
                      uci_of(mine) != uci_of(theirs);
        }
    }
    REQUIRE(differ == 0);
    const auto own = krk::evaluate_shielded(shield, Defender::Optimal, krk::ShieldMemory::Budget);
    const auto from_sized =
        krk::evaluate_shielded(sized, Defender::Optimal, krk::ShieldMemory::Budget);
    REQUIRE(from_sized.mean_white_moves == Approx(own.mean_white_moves).margin(1e-12));
    REQUIRE(from_sized.max_white_moves == Approx(own.max_white_moves).margin(1e-12));
}

TEST_CASE("the n x n budget shield in played games: its memory, within the bound", "[shield]") {
    const SizedTablesWorld w(5);
    const learn::QTable q = trained_on(w.tables, 300, 23);
    const krk::SizedShield shield(w.tables, w.certificate, krk::learned_choices(q, w.tables));
    const auto exact = krk::evaluate_shielded(shield, Defender::Random, krk::ShieldMemory::Budget);
    learn::Rng rng(7);
    for (const std::uint32_t s : {std::uint32_t(0), w.graph.white_count() / 2})
        check_budget_games(shield, w.certificate, exact, s, 2000, rng);
}
