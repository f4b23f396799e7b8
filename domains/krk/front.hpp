#pragma once
// The trade between the two defenders made visible (issue 28): the front of r-space policies
// that no defender holds, and stochastic r-space policies.
//
// An r-space policy is judged twice, exactly: its mean against the random king and against
// the optimal defender (the worst for it), which holds the starts whose mate is not sure. The
// front iteration is the optimiser's damped policy iteration (optimize.hpp) on a weighted
// objective,
//     J = (1 - weight) * mean against the random king + weight * mean against the optimal one,
// loops counted at LoopCost in both, under a hard constraint: a policy that lets the optimal
// defender hold more starts is never better than one that holds fewer, whatever its J. From a
// start that no defender holds, every policy it keeps is one no defender holds; weight 0 is
// "policy iteration that keeps 0 held starts while it improves against the random king", and
// weight 1 the robust optimum's own iteration. The proposal's scores are the same weighted
// sum of the two defenders' scores. Every policy it evaluates is a point (its two means); the
// front is the points no other point beats on both.
//
// A stochastic r-space policy plays, in each position, a distribution over the r-actions it
// offers that depends only on the r-state and the r-actions offered there, and each chosen
// r-action's moves uniformly. The exact evaluator weighs every branch, so it is evaluated
// exactly against both defenders like any policy. Two are built here: a Boltzmann distribution
// over a learned Q-table, and a mixture of two deterministic r-space policies.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "domains/krk/learned.hpp"  // QRows
#include "domains/krk/optimize.hpp"
#include "rl/qtable.hpp"

namespace rookie::krk {

/// A policy's two exact means. held > 0: the optimal defender holds that many starts, and the
/// optimal mean is over the others only.
struct FrontPoint {
    double random_mean = 0;
    double optimal_mean = 0;
    std::size_t held = 0;
};

/// One front iteration and every policy it evaluated.
struct FrontRun {
    double weight = 0;
    OptimizeResult result;            // result.best is the policy kept, result.best_mean its J
    std::vector<FrontPoint> visited;  // in the order evaluated; the first is the start's
    FrontPoint best;                  // result.best's
};

/// The front iteration from `start` (a policy no defender holds, for a front of such policies;
/// empty: the hand-made strategy) at `weight` in [0, 1]. At a single switch it tries `patience`
/// more switches, in the proposal's order, before it gives up.
template <class Tables>
[[nodiscard]] FrontRun front_iteration(
    const Tables& tables, const RSpacePolicy& start, double weight, int max_iterations,
    int patience, const std::function<void(const OptimizeStep&)>& progress = {});

/// The indices of the points that no defender holds and that no other such point beats on both
/// means (at most on both, less on one), by ascending random mean; equal points once.
[[nodiscard]] std::vector<std::size_t> pareto_front(const std::vector<FrontPoint>& points);

// ---- stochastic r-space policies ----

using RActionWeights = std::array<double, RActionCount>;

/// For start w, a relative weight for each r-action; those with weight > 0 must have a move at
/// w. It must depend on w's r-state and on the r-actions offered at w only, to be an r-space
/// policy.
using StochasticChoice = std::function<void(std::uint32_t w, RActionWeights& out)>;

/// The move policy: each r-action with its weight, its moves uniformly (the tables, and what the
/// choice refers to, must outlive it).
[[nodiscard]] MovePolicy stochastic_move_policy(const KrkTables& tables, StochasticChoice choice);
[[nodiscard]] SizedMovePolicy stochastic_move_policy(const SizedKrkTables& tables,
                                                     StochasticChoice choice);

/// The Boltzmann distribution over a learned Q-table at `temperature` (in Q's units, > 0):
/// weight exp((Q(s, a) - max Q) / temperature) over the r-actions the learned strategy chooses
/// among at w (those offered; any_move only when nothing else is). Where the table has not seen
/// the r-state, the learned strategy's own choice. As the temperature goes to 0 its mean against
/// the random king goes to the learned strategy's (ties shared); every offered r-action keeps a
/// weight above 0 until exp underflows, so the starts a defender holds do not.
template <class Tables>
[[nodiscard]] StochasticChoice boltzmann_choice(const Tables& tables, const learn::QTable& q,
                                                double temperature, QRows rows = QRows::RStates);

/// The r-action a deterministic r-space policy plays at start w (rspace_choice, learned_choice).
using RSpaceChoice = std::function<int(std::uint32_t w)>;

/// first's r-action with weight 1 - epsilon and second's with epsilon (the same r-action: 1).
[[nodiscard]] StochasticChoice mixture_choice(RSpaceChoice first, RSpaceChoice second,
                                              double epsilon);

}  // namespace rookie::krk
