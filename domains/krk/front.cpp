#include "domains/krk/front.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <utility>

#include "domains/krk/policy_iteration.hpp"

namespace rookie::krk {

namespace {

// A policy's values against one defender, loops at LoopCost, and its exact evaluation.
struct Judged {
    std::vector<double> values;
    ExactEvaluation eval;
};

template <class Tables>
Judged judged(const Tables& t, const RSpacePolicy& policy, Defender defender) {
    Judged out{{}, evaluate_exact(t.graph(), rspace_move_policy(t, policy), defender)};
    out.values.resize(out.eval.expected_moves.size());
    for (std::size_t w = 0; w < out.values.size(); ++w)
        out.values[w] = std::isfinite(out.eval.expected_moves[w]) ? out.eval.expected_moves[w]
                                                                  : chain::LoopCost;
    return out;
}

double mean_of(const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return sum / double(v.size());
}

// The r-actions the learned strategy chooses among at w.
template <class Tables>
learn::ActionMask offered_at(const Tables& t, std::uint32_t w) {
    learn::ActionMask offered = t.applicable(w);
    const learn::ActionMask any = learn::ActionMask{1} << chain::AnyMove;
    return offered & ~any ? offered & ~any : offered;
}

template <class Tables, class P, class Distribution>
void add_stochastic_moves(const Tables& t, const StochasticChoice& choice, const P& p,
                          Distribution& out) {
    const std::uint32_t w = t.graph().id(p);
    RActionWeights weights{};
    choice(w, weights);
    // A move of several chosen r-actions gets each one's share, and appears once.
    std::array<double, 64> by_move{};
    std::uint64_t any = 0;
    for (int a = 0; a < RActionCount; ++a) {
        const double weight = weights[std::size_t(a)];
        if (weight <= 0) continue;
        const std::uint64_t bits = t.moves(w, a);
        any |= bits;
        for (std::uint64_t m = bits; m; m &= m - 1)
            by_move[std::size_t(std::countr_zero(m))] += weight / std::popcount(bits);
    }
    const auto moves = t.white_moves(w);
    for (std::uint64_t m = any; m; m &= m - 1) {
        const auto k = std::size_t(std::countr_zero(m));
        out.add(moves[k], by_move[k]);
    }
}

}  // namespace

template <class Tables>
FrontRun front_iteration(const Tables& t, const RSpacePolicy& start, double weight,
                         int max_iterations, int patience,
                         const std::function<void(const OptimizeStep&)>& progress) {
    FrontRun out;
    out.weight = weight;
    struct State {
        std::vector<double> random, optimal;
    };
    std::vector<iteration::Judgement> judgements;  // the visited points
    const auto judge = [&](const RSpacePolicy& policy) {
        Judged r = judged(t, policy, Defender::Random), o = judged(t, policy, Defender::Optimal);
        const FrontPoint point{r.eval.mean_white_moves, o.eval.mean_white_moves,
                               o.eval.forced_draw_starts};
        out.visited.push_back(point);
        const double objective = (1 - weight) * mean_of(r.values) + weight * mean_of(o.values);
        const iteration::Judgement j{point.held, objective, {0, objective, point.held, 0}};
        judgements.push_back(j);
        return std::pair{j, State{std::move(r.values), std::move(o.values)}};
    };
    const auto propose = [&](const RSpacePolicy& best, const State& s) {
        iteration::Scores scores;
        if (weight < 1)
            iteration::add_scores(t, best, s.random, Defender::Random, 1 - weight, scores);
        if (weight > 0)
            iteration::add_scores(t, best, s.optimal, Defender::Optimal, weight, scores);
        return iteration::switches_from(scores, best);
    };
    out.result =
        iteration::damped_iteration(start, max_iterations, judge, propose, progress, patience);
    // The point of the policy kept: the first visited, then each that beat the best so far, as
    // the iteration keeps its best.
    std::size_t best = 0;
    for (std::size_t i = 1; i < judgements.size(); ++i)
        if (judgements[i].better_than(judgements[best])) best = i;
    out.best = out.visited[best];
    return out;
}

std::vector<std::size_t> pareto_front(const std::vector<FrontPoint>& points) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (points[i].held == 0) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const FrontPoint &p = points[a], &q = points[b];
        return p.random_mean != q.random_mean ? p.random_mean < q.random_mean
                                              : p.optimal_mean < q.optimal_mean;
    });
    // By ascending random mean, a point is on the front when its optimal mean is below every
    // earlier one's.
    std::vector<std::size_t> out;
    for (std::size_t i : order)
        if (out.empty() || points[i].optimal_mean < points[out.back()].optimal_mean - 1e-9)
            out.push_back(i);
    return out;
}

template <class Tables>
StochasticChoice boltzmann_choice(const Tables& t, const learn::QTable& q, double temperature,
                                  QRows rows) {
    return [&t, &q, temperature, rows](std::uint32_t w, RActionWeights& out) {
        out.fill(0);
        const learn::RStateKey s = rows == QRows::RStates ? t.rstate(w) : w;
        const learn::ActionMask offered = offered_at(t, w);
        if (!q.seen(s)) {
            out[std::size_t(learned_choice(q, t, w, rows))] = 1;
            return;
        }
        const double top = q.best_value(s, offered);
        for (learn::ActionMask m = offered; m; m &= m - 1) {
            const int a = std::countr_zero(m);
            out[std::size_t(a)] = std::exp((q.value(s, a) - top) / temperature);
        }
    };
}

StochasticChoice mixture_choice(RSpaceChoice first, RSpaceChoice second, double epsilon) {
    return [first = std::move(first), second = std::move(second), epsilon](std::uint32_t w,
                                                                           RActionWeights& out) {
        out.fill(0);
        out[std::size_t(first(w))] += 1 - epsilon;
        out[std::size_t(second(w))] += epsilon;
    };
}

MovePolicy stochastic_move_policy(const KrkTables& tables, StochasticChoice choice) {
    return [&tables, choice = std::move(choice)](const Position& p, MoveDistribution& out) {
        add_stochastic_moves(tables, choice, p, out);
    };
}

SizedMovePolicy stochastic_move_policy(const SizedKrkTables& tables, StochasticChoice choice) {
    return [&tables, choice = std::move(choice)](const sized::Position& p,
                                                 SizedMoveDistribution& out) {
        add_stochastic_moves(tables, choice, p, out);
    };
}

// The explicit instantiations: both boards' tables.
template FrontRun front_iteration(const KrkTables&, const RSpacePolicy&, double, int, int,
                                  const std::function<void(const OptimizeStep&)>&);
template FrontRun front_iteration(const SizedKrkTables&, const RSpacePolicy&, double, int, int,
                                  const std::function<void(const OptimizeStep&)>&);
template StochasticChoice boltzmann_choice(const KrkTables&, const learn::QTable&, double, QRows);
template StochasticChoice boltzmann_choice(const SizedKrkTables&, const learn::QTable&, double,
                                           QRows);

}  // namespace rookie::krk
