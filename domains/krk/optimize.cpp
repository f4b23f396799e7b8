#include "domains/krk/optimize.hpp"

#include "domains/krk/policy_iteration.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace rookie::krk {

namespace {

using chain::AnyMove;
using chain::black_values;
using chain::choice;
using chain::LoopCost;
using chain::occupancy;
using chain::q_value;

// The exact expected moves of a policy, loops capped at LoopCost.
template <class Tables>
std::vector<double> values_of(const Tables& t, const RSpacePolicy& policy, Defender defender,
                              ExactEvaluation* evaluation = nullptr) {
    const auto eval = evaluate_exact(t.graph(), rspace_move_policy(t, policy), defender);
    std::vector<double> e(eval.expected_moves.size());
    for (std::size_t w = 0; w < e.size(); ++w)
        e[w] = std::isfinite(eval.expected_moves[w]) ? eval.expected_moves[w] : LoopCost;
    if (evaluation) *evaluation = eval;
    return e;
}

// The move policy of an r-space policy on either board: the chosen r-action's moves, read from
// the tables, uniformly.
template <class Tables, class P, class Distribution>
void add_rspace_moves(const Tables& t, const RSpacePolicy& policy, const P& p, Distribution& out) {
    const std::uint32_t w = t.graph().id(p);
    const auto moves = t.white_moves(w);
    for (std::uint64_t bits = t.moves(w, choice(t, policy, w)); bits; bits &= bits - 1)
        out.add(moves[std::size_t(std::countr_zero(bits))]);
}

}  // namespace

MovePolicy rspace_move_policy(const KrkTables& tables, const RSpacePolicy& policy) {
    return [&tables, policy](const Position& p, MoveDistribution& out) {
        add_rspace_moves(tables, policy, p, out);
    };
}

SizedMovePolicy rspace_move_policy(const SizedKrkTables& tables, const RSpacePolicy& policy) {
    return [&tables, policy](const sized::Position& p, SizedMoveDistribution& out) {
        add_rspace_moves(tables, policy, p, out);
    };
}

template <class Tables>
RSpacePolicy random_rspace_policy(const Tables& t, std::uint64_t seed) {
    std::map<RState, learn::ActionMask> candidates;  // ordered: the same policy for a seed
    for (std::uint32_t w = 0; w < t.graph().white_count(); ++w)
        candidates[t.rstate(w)] |= t.applicable(w) & ~(learn::ActionMask{1} << AnyMove);
    learn::Rng rng(seed);
    RSpacePolicy out;
    for (const auto& [s, mask] : candidates)
        if (mask) {
            const int k = std::uniform_int_distribution<int>(0, std::popcount(mask) - 1)(rng);
            learn::ActionMask m = mask;
            for (int i = 0; i < k; ++i) m &= m - 1;
            out[s] = std::countr_zero(m);
        }
    return out;
}

template <class Tables>
OptimizeResult optimize_rspace(const Tables& t, Defender defender, const RSpacePolicy& start,
                               int max_iterations,
                               const std::function<void(const OptimizeStep&)>& progress) {
    // The objective is the mean with loops costing LoopCost each: finite, so that a start that
    // loops (a random policy's) improves measurably; the true mean once nothing loops.
    const auto judge = [&](const RSpacePolicy& policy) {
        ExactEvaluation eval;
        std::vector<double> e = values_of(t, policy, defender, &eval);
        double objective = 0;
        for (double v : e) objective += v;
        objective /= double(e.size());
        const OptimizeStep step{0, eval.mean_white_moves, eval.forced_draw_starts, 0};
        return std::pair{iteration::Judgement{0, objective, step}, std::move(e)};
    };
    const auto propose = [&](const RSpacePolicy& best, const std::vector<double>& e) {
        iteration::Scores scores;
        iteration::add_scores(t, best, e, defender, 1.0, scores);
        return iteration::switches_from(scores, best);
    };
    return iteration::damped_iteration(start, max_iterations, judge, propose, progress);
}

template <class Tables>
std::vector<RStateDifference> compare_to_reference(const Tables& t,
                                                   const std::function<int(std::uint32_t)>& choose,
                                                   const RSpacePolicy& reference,
                                                   Defender defender) {
    const std::uint32_t nw = t.graph().white_count();
    const std::vector<double> eb = black_values(t, values_of(t, reference, defender), defender);
    const std::vector<double> d = occupancy(t, choose, defender);
    double total = 0;
    for (double x : d) total += x;
    std::unordered_map<RState, RStateDifference> by_state;
    std::unordered_map<RState, double> best_visits;
    for (std::uint32_t w = 0; w < nw; ++w) {
        const int mine = choose(w), theirs = choice(t, reference, w);
        if (mine == theirs) continue;
        RStateDifference& diff = by_state[t.rstate(w)];
        diff.rstate = t.rstate(w);
        diff.visit_share += d[w] / total;
        diff.cost += d[w] * (q_value(t, eb, w, mine) - q_value(t, eb, w, theirs));
        if (d[w] > best_visits[diff.rstate]) {
            best_visits[diff.rstate] = d[w];
            diff.chosen = mine;
            diff.reference = theirs;
            diff.example = w;
        }
    }
    std::vector<RStateDifference> out;
    for (const auto& [s, diff] : by_state) out.push_back(diff);
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.cost > b.cost; });
    return out;
}

template <class Tables>
int rspace_choice(const Tables& tables, const RSpacePolicy& policy, std::uint32_t w) {
    return choice(tables, policy, w);
}

// The explicit instantiations: both boards' tables.
template RSpacePolicy random_rspace_policy(const KrkTables&, std::uint64_t);
template OptimizeResult optimize_rspace(const KrkTables&, Defender, const RSpacePolicy&, int,
                                        const std::function<void(const OptimizeStep&)>&);
template std::vector<RStateDifference> compare_to_reference(
    const KrkTables&, const std::function<int(std::uint32_t)>&, const RSpacePolicy&, Defender);
template int rspace_choice(const KrkTables&, const RSpacePolicy&, std::uint32_t);
template RSpacePolicy random_rspace_policy(const SizedKrkTables&, std::uint64_t);
template OptimizeResult optimize_rspace(const SizedKrkTables&, Defender, const RSpacePolicy&, int,
                                        const std::function<void(const OptimizeStep&)>&);
template std::vector<RStateDifference> compare_to_reference(
    const SizedKrkTables&, const std::function<int(std::uint32_t)>&, const RSpacePolicy&, Defender);
template int rspace_choice(const SizedKrkTables&, const RSpacePolicy&, std::uint32_t);

}  // namespace rookie::krk
