#pragma once
// The diagnosis of an r-space: where a policy over it loses against the optimum, r-state by
// r-state, and how much of that loss the r-space itself imposes (issue 27). The tablebase's
// optimal values are the referee; nothing here is learned.
//
// For a policy pi that mates from every start, the performance-difference identity splits its
// distance from the optimum against the random king exactly:
//
//     mean(pi) - mean* = sum over starts w of d(w) (Q*(w, pi(w)) - V*(w))
//
// where d(w) is how often pi visits w from a uniformly random start (expected visits over the
// number of starts), V*(w) the optimal expected white moves from w (expectimax), and Q*(w, a)
// = 1 + the optimal expected moves after one of r-action a's moves, at random. Each start's
// term splits in three, and each is summed over the r-state S that w belongs to:
//
//   vocabulary  Q*(w, b(w)) - V*(w), b(w) the best r-action offered in w: no r-action offered
//               there has only optimal moves. A finer r-space does not help; other r-actions
//               would. It splits in two: *coverage*, the best move of any offered r-action
//               against V*(w) (no offered r-action has an optimal move), and *instantiation*,
//               Q*(w, b(w)) against that move (b(w)'s moves are played at random, and some
//               are worse than its best).
//   aliasing    Q*(w, a_S) - Q*(w, b(w)), a_S the one r-action that loses least over S's
//               positions (the d-weighted sum of Q*(w, a_S)): what one r-action for all of S
//               costs against the best choice in each position, at pi's visits and with the
//               optimal continuation; splitting S can remove it.
//   choice      Q*(w, pi(w)) - Q*(w, a_S): the policy's choice against a_S. Summed over S it
//               is >= 0 for an r-space policy (one r-action per r-state); a learned policy may
//               choose by what each position offers.
//
// Where an r-action has no move in w, w counts its fallback (the hand-made choice), as every
// policy over the r-space plays it; any_move is an r-action only where nothing else is
// offered. A policy that may lose the rook or stalemate has no finite mean against the random
// king: its terms count such an end at chain::LoopCost and do not add up to anything measured.
//
// One algorithm on every board: diagnose_rspace is instantiated for KrkTables (8x8) and
// SizedKrkTables (n x n).

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "domains/krk/tables.hpp"
#include "ractions/ractions.hpp"

namespace rookie::krk {

/// One r-state's share of a policy's loss against the optimum.
struct RStateDiagnosis {
    RState rstate = 0;
    long positions = 0;      // starts in the r-state
    double visit_share = 0;  // of the policy's visits
    int raction = 0;         // the policy's r-action in its most visited position
    int best_single = 0;     // a_S (any_move where nothing else is ever offered)
    // Expected white moves per start lost here: cost = vocabulary + aliasing + choice.
    double cost = 0, vocabulary = 0, aliasing = 0, choice = 0;
    double coverage = 0, instantiation = 0;  // vocabulary = coverage + instantiation
    /// Per r-action: the starts of S where it is among the best offered (within 1e-9).
    std::array<long, RActionCount> needed_by{};
    long unserved = 0;          // starts where a_S (or its fallback) is not among the best offered
    double unserved_share = 0;  // their share of the policy's visits to S
    /// Two starts of S that need different r-actions: `unserved`, the start that loses most by
    /// playing a_S, whose best r-action is `needed`, and `served`, the most visited start that
    /// `needed` does not serve and a_S does (where there is none: the most visited start that
    /// `needed` does not serve, which a_S does not serve either). NoStart where S is not aliased.
    std::uint32_t served_example = NoStart, unserved_example = NoStart;
    int needed = 0;
    bool served_by_single = false;  // whether a_S serves `served` (else a_S serves no start
                                    // that `needed` misses: `served` needs a third r-action)
    static constexpr std::uint32_t NoStart = 0xffffffffU;
};

struct RSpaceDiagnosis {
    /// The policy's exact mean (the diagnosis's own chain) and the optimum's, over all starts.
    double policy_mean = 0, optimum_mean = 0;
    /// The sums over r-states; cost = policy_mean - optimum_mean when the policy mates from
    /// every start, up to the occupancy's convergence (about 1e-9).
    double cost = 0, vocabulary = 0, aliasing = 0, choice = 0;
    double coverage = 0, instantiation = 0;
    long rstates_aliased = 0;  // r-states where a_S fails some start: where no one r-action
                               // is among the best in every start
    long unserved_starts = 0;  // starts where their r-state's a_S is not among the best
    std::vector<RStateDiagnosis> rstates;  // every visited r-state, costliest first

    /// Q*(w, a) as the diagnosis computed it (an r-action with no move in w: its fallback's).
    std::function<double(std::uint32_t w, int a)> q;
};

/// Diagnoses the r-space under the policy `choose` (its r-action in each start) against the
/// optimal values `optimum` (per start, e.g. Expectimax::values()). The Q-function it returns
/// reads the tables: they must outlive it.
template <class Tables>
[[nodiscard]] RSpaceDiagnosis diagnose_rspace(const Tables& tables,
                                              const std::function<int(std::uint32_t w)>& choose,
                                              const std::vector<double>& optimum);

}  // namespace rookie::krk
