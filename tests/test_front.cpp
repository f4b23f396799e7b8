// The front of r-space policies that no defender holds, and stochastic r-space policies
// (domains/krk/front.hpp), on the 5x5 board, where an exact evaluation takes milliseconds.

#include <catch2/catch.hpp>

#include "domains/krk/front.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/sized_graph.hpp"
#include "tablebase/sized_tablebase.hpp"

using namespace rookie;
using namespace rookie::krk;

namespace {

struct Small {
    sized::SizedTablebase tb = sized::build_sized_tablebase(5);
    sized::SizedGraph graph{tb};
    SizedKrkTables tables{graph, tb};
};

const Small& small() {
    static const Small s;
    return s;
}

FrontPoint point_of(const SizedMovePolicy& policy) {
    const auto& g = small().graph;
    const ExactEvaluation r = evaluate_exact(g, policy, Defender::Random);
    const ExactEvaluation o = evaluate_exact(g, policy, Defender::Optimal);
    return {r.mean_white_moves, o.mean_white_moves, o.forced_draw_starts};
}

}  // namespace

TEST_CASE("the front iteration at weight 1 is the optimiser's against the optimal defender",
          "[front]") {
    const auto& t = small().tables;
    const OptimizeResult robust = optimize_rspace(t, Defender::Optimal, {}, 40);
    const FrontRun run = front_iteration(t, {}, 1.0, 40, 0);
    CHECK(run.result.best == robust.best);
    CHECK(run.result.best_mean == Approx(robust.best_mean).margin(1e-9));
    CHECK(run.result.steps.size() == robust.steps.size());
    REQUIRE(run.visited.size() == robust.steps.size());
    // Every point is the policy's two exact means; the kept one's is its own.
    const FrontPoint kept = point_of(rspace_move_policy(t, run.result.best));
    CHECK(run.best.random_mean == Approx(kept.random_mean).margin(1e-9));
    CHECK(run.best.optimal_mean == Approx(kept.optimal_mean).margin(1e-9));
    CHECK(run.best.held == 0);
    CHECK(run.best.optimal_mean == Approx(robust.best_mean).margin(1e-9));
}

TEST_CASE("from a start no defender holds, every weight keeps a policy no defender holds",
          "[front]") {
    const auto& t = small().tables;
    RSpacePolicy from;  // the hand-made strategy, which the optimal defender holds nowhere
    REQUIRE(point_of(rspace_move_policy(t, from)).held == 0);
    std::vector<FrontPoint> all;
    double last_random = 1e9;
    for (const double weight : {1.0, 0.2, 0.0}) {
        const FrontRun run = front_iteration(t, from, weight, 15, 2);
        CHECK(run.best.held == 0);
        // The next weight starts where this one ended: the start is visited first, and at
        // weight 0 the kept policy is at least as good against the random king as its start.
        CHECK(run.visited.front().random_mean ==
              Approx(point_of(rspace_move_policy(t, from)).random_mean));
        if (weight == 0) CHECK(run.best.random_mean <= last_random + 1e-9);
        last_random = run.best.random_mean;
        from = run.result.best;
        all.insert(all.end(), run.visited.begin(), run.visited.end());
    }
    const std::vector<std::size_t> front = pareto_front(all);
    REQUIRE(!front.empty());
    for (std::size_t k = 0; k < front.size(); ++k) {
        const FrontPoint& p = all[front[k]];
        CHECK(p.held == 0);
        if (k) CHECK(p.random_mean >= all[front[k - 1]].random_mean);
        for (const FrontPoint& q : all)  // no point held nowhere beats it on both
            if (q.held == 0)
                CHECK_FALSE((q.random_mean <= p.random_mean - 1e-9 &&
                             q.optimal_mean <= p.optimal_mean - 1e-9));
    }
}

TEST_CASE("the front keeps the points no other beats on both, held ones left out", "[front]") {
    const std::vector<FrontPoint> points{{5, 10, 0}, {6, 9, 0}, {5.5, 11, 0}, {4, 8, 3},
                                         {7, 9, 0},  {6, 9, 0}, {8, 7, 0}};
    CHECK(pareto_front(points) == std::vector<std::size_t>{0, 1, 6});
    CHECK(pareto_front({}).empty());
    CHECK(pareto_front({{4, 8, 1}}).empty());
}

TEST_CASE("stochastic r-space policies: the mixtures' ends and the cold Boltzmann policy",
          "[front]") {
    const auto& t = small().tables;
    const RSpacePolicy robust = optimize_rspace(t, Defender::Optimal, {}, 5).best;
    const RSpacePolicy fast = optimize_rspace(t, Defender::Random, {}, 5).best;
    const RSpaceChoice first = [&](std::uint32_t w) { return rspace_choice(t, fast, w); };
    const RSpaceChoice second = [&](std::uint32_t w) { return rspace_choice(t, robust, w); };
    const FrontPoint a = point_of(rspace_move_policy(t, fast));
    const FrontPoint b = point_of(rspace_move_policy(t, robust));
    for (const auto& [epsilon, expected] : {std::pair{0.0, a}, std::pair{1.0, b}}) {
        const FrontPoint p =
            point_of(stochastic_move_policy(t, mixture_choice(first, second, epsilon)));
        CHECK(p.random_mean == Approx(expected.random_mean).margin(1e-9));
        CHECK(p.held == expected.held);
        if (!p.held) CHECK(p.optimal_mean == Approx(expected.optimal_mean).margin(1e-9));
    }
    // A mixture of a policy with itself is the policy.
    const FrontPoint same = point_of(stochastic_move_policy(t, mixture_choice(first, first, 0.3)));
    CHECK(same.random_mean == Approx(a.random_mean).margin(1e-9));
    // Strictly between, the mixture differs from both ends.
    const FrontPoint half = point_of(stochastic_move_policy(t, mixture_choice(first, second, 0.5)));
    CHECK(std::abs(half.random_mean - a.random_mean) > 1e-6);
    CHECK(std::abs(half.random_mean - b.random_mean) > 1e-6);

    // A Q-table with distinct values everywhere (no ties): cold, the Boltzmann policy is the
    // learned strategy; warm, it is not.
    learn::QTable q;
    for (std::uint32_t w = 0; w < t.graph().white_count(); ++w) {
        const RState s = t.rstate(w);
        const int chosen = robust.count(s) ? robust.at(s) : -1;
        for (int k = 0; k < RActionCount; ++k) {
            q.at(s, k).q = k == chosen ? 1.0 : -0.01 * (k + 1);
            q.visit(s, k);  // seen: the learned strategy reads it
        }
    }
    const FrontPoint learned = point_of(learned_policy(q, t));
    const FrontPoint cold = point_of(stochastic_move_policy(t, boltzmann_choice(t, q, 1e-4)));
    const FrontPoint warm = point_of(stochastic_move_policy(t, boltzmann_choice(t, q, 1.0)));
    CHECK(cold.random_mean == Approx(learned.random_mean).margin(1e-9));
    CHECK(cold.held == learned.held);
    CHECK(std::abs(warm.random_mean - learned.random_mean) > 1e-6);
}
