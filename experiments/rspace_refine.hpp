#pragma once
// A learner that corrects the r-space from played games (`rookie rspace refine`, issue 27's
// point 3): the default learner (model-based, 1/n, the hand-made order) over a refinement of
// the hand-made r-space (domains/krk/refine.hpp) that grows as it plays.
//
// Every `block` games it estimates, from all the games it has played so far and nothing else,
// what splitting each of its states by each pool predicate would save
// (domains/krk/aliasing_estimate.hpp: a certainty-equivalence model's targets, Welch's test of
// 3 standard errors per side). It splits the states whose best split saves at least
// `threshold` white moves per game, the most promising first, at most `max_splits` a round,
// in the manner of McCallum's U-Tree. Then it rebuilds its model from the recorded games
// under the new states (nothing is replayed or simulated: the same transitions, regrouped)
// and plays on. Its greedy policy is evaluated exactly at every checkpoint, the tablebase
// judging only afterwards; the same learner without splits on the same seeds is the baseline.
//
// With `best_found`, the best policy found over each final refined r-space by policy iteration
// (optimize.hpp, over the tables relabelled with the refined states): what the representation
// learned allows, judged exactly (design, not learning), beside the hand-made r-space's 7.8965.
//
// On the 8x8 board. The refined policy is not stored: this is the experiment, not yet a
// training mode (`train --rspace refine` is still to come).

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/statistics.hpp"
#include "domains/krk/tables.hpp"
#include "experiments/refusal.hpp"

namespace rookie {

struct RefineOptions {
    std::filesystem::path database;
    std::vector<std::uint64_t> seeds;  // the command's default: the evaluation seeds 101-110
    std::vector<long> games;           // checkpoints evaluated, ascending
    long block = 1000;                 // games between two rounds of splits
    double threshold = 0.002;          // estimated white moves per game a split must save
    int max_splits = 20;               // splits a round at most
    unsigned threads = 0;              // runs side by side (0: one per core)
    bool best_found = false;           // also the best policy found over each refined r-space
    bool quiet = false;                // no word of a tablebase built in memory
};

/// One run: its exact means at the checkpoints, its states and splits there.
struct RefineRun {
    std::uint64_t seed = 0;
    bool refined = false;
    std::vector<double> exact;  // per checkpoint; +inf where the policy draws from a start
    std::vector<long> states;   // states played in, per checkpoint
    std::vector<long> splits;   // per checkpoint
    double cpu_seconds = 0;     // learning, estimates and rebuilt models (not evaluation)
    /// With best_found: policy iteration over the final refined r-space, from the hand-made
    /// start and from the learned greedy policy, the better one's exact mean (NaN: not run).
    double best_found = std::numeric_limits<double>::quiet_NaN();
};

struct RefineReport {
    RefineOptions options;
    std::vector<RefineRun> refined, handmade;                    // seed by seed
    std::vector<SeedSummary> refined_summary, handmade_summary;  // per checkpoint
    double seconds = 0;
};

/// Each start's pool predicates as bits (krk::pool_mask over every start of the tables).
[[nodiscard]] std::vector<std::uint64_t> pool_masks(const krk::KrkTables& tables);

/// For `rookie bench train`: one refined run of o.games.back() games from `seed` on the 8x8
/// tables, without its evaluations, and what it cost.
struct RefinedLearning {
    double cpu_seconds = 0;  // learning, estimates and rebuilt models, this thread's
    long splits = 0;
};
[[nodiscard]] RefinedLearning time_refined_learning(const krk::KrkTables& tables,
                                                    const std::vector<std::uint64_t>& pool,
                                                    const RefineOptions& o, std::uint64_t seed);

/// Runs the experiment. Refused (Usage) for no seeds, no checkpoints (or not ascending), a
/// block below 1, a negative threshold or max_splits below 1; throws store::StoreError when the
/// database is refused.
[[nodiscard]] std::optional<Refusal> refine_rspace(const RefineOptions& o, RefineReport& out);

/// {"games", "seeds", "block", "threshold", "max_splits", "refined": [per checkpoint {"mean",
/// "lo", "hi", "seeds": [...], "splits": [...], "states": [...], "cpu_seconds": [each run's
/// whole learning CPU, the same at every checkpoint]}], "handmade": [...],
/// "best_found": [per seed] or null, "seconds"}; a run that draws is null.
[[nodiscard]] nlohmann::ordered_json refine_json(const RefineReport& r);

}  // namespace rookie
