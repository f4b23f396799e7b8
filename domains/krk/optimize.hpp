#pragma once
// The best r-space policy: policy iteration over the exact model (issue: representation loss
// against learning loss).
//
// An r-space policy chooses one r-action per r-state; in a position where that r-action has no
// move it falls back to the hand-made strategy's choice, and it plays any_move only when
// nothing else is offered (as the learned policies do). Each iteration:
//   1. evaluates the policy exactly: E(w), white's expected moves from every start;
//   2. computes how often the policy visits each position from a uniformly random start, d(w)
//      (d = mu + P^T d, iterated);
//   3. scores every r-action A in every r-state S by the d-weighted mean over S's positions of
//      1 + the expected moves after A's moves (at random) when the policy is followed
//      afterwards, positions where A has no move counting their fallback;
//   4. switches r-states to their best-scoring r-action (keeping the current one on ties),
//      those that gain most first, at most `budget` of them.
// Aggregation makes the problem non-Markovian: undamped, the iteration may cycle instead of
// converging (from the hand-made start it ends in a 2-cycle). The way out is damping: the
// budget is every r-state at first and halves whenever a step fails to improve on the best
// policy found or returns to a policy seen before, the next step improving the best one
// again. It stops when no r-state would change, when even a single switch fails, or after
// max_iterations, and returns the best policy seen: the best found, not a proven optimum.
//
// One algorithm on every board: each function below that takes `Tables` is instantiated for
// KrkTables (8x8) and SizedKrkTables (n x n), the two instantiations of tables.hpp's
// BasicKrkTables.

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "domains/krk/domain.hpp"
#include "domains/krk/rspace_chain.hpp"  // RSpacePolicy
#include "domains/krk/tables.hpp"

namespace rookie::krk {

/// The move policy of an r-space policy, read from the tables (which must outlive it).
[[nodiscard]] MovePolicy rspace_move_policy(const KrkTables& tables, const RSpacePolicy& policy);
[[nodiscard]] SizedMovePolicy rspace_move_policy(const SizedKrkTables& tables,
                                                 const RSpacePolicy& policy);

struct OptimizeStep {
    int iteration = 0;
    double mean_white_moves = 0;  // exact, of the policy evaluated in this iteration
    std::size_t forced_draw_starts = 0;
    int changed = 0;  // r-states switched by this iteration's improvement
};

struct OptimizeResult {
    RSpacePolicy best;
    double best_mean = 0;  // its mean, loops counted at 1,000 moves (none: the exact mean)
    std::vector<OptimizeStep> steps;
    int dampings = 0;               // times the budget was halved
    std::size_t last_switched = 0;  // r-states the last step switched
    enum class Ending { Converged, Cycle, IterationLimit } ending = Ending::Converged;
};

/// Where a policy's r-action choice differs from a reference r-space policy's (normally the
/// best one) and what it costs: for each such r-state, the share of the policy's visits that
/// fall in it and the expected white moves per start it loses there, judged by the reference
/// policy's exact values: the visit-weighted sum of Q_ref(w, chosen) - Q_ref(w, reference's).
/// By the performance-difference identity the costs add up to the policy's mean minus the
/// reference's (exactly, when neither loops).
struct RStateDifference {
    RState rstate = 0;
    int chosen = 0;     // the policy's r-action (in the r-state's most visited position)
    int reference = 0;  // the reference policy's
    double visit_share = 0;
    double cost = 0;            // expected white moves per start
    std::uint32_t example = 0;  // graph id of the most visited position where they differ
};

template <class Tables>
[[nodiscard]] std::vector<RStateDifference> compare_to_reference(
    const Tables& tables, const std::function<int(std::uint32_t w)>& choice,
    const RSpacePolicy& reference, Defender defender);

/// The r-action an r-space policy plays at start w (the hand-made choice where it names none).
template <class Tables>
[[nodiscard]] int rspace_choice(const Tables& tables, const RSpacePolicy& policy, std::uint32_t w);

/// Policy iteration from `start` (empty: the hand-made strategy).
template <class Tables>
[[nodiscard]] OptimizeResult optimize_rspace(
    const Tables& tables, Defender defender, const RSpacePolicy& start = {},
    int max_iterations = 40, const std::function<void(const OptimizeStep&)>& progress = {});

/// A uniformly random r-action (among those offered, any_move aside) for every r-state.
template <class Tables>
[[nodiscard]] RSpacePolicy random_rspace_policy(const Tables& tables, std::uint64_t seed);

}  // namespace rookie::krk
