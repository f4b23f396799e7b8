#pragma once
// The ablation of the KRK r-space (`rookie rspace ablate`, issue 27): each relation and each
// r-action left out in turn (krk::RSpaceView), with exact figures for what remains:
//
//   best found  the best r-space policy found by policy iteration from the hand-made start
//               (optimize.hpp), exact against the random king: what the representation
//               allows, design rather than learning;
//   learned     the default learner (model-based, 1/n step sizes, the hand-made order) after
//               each of `games` on every seed, evaluated exactly; the mean over seeds with its
//               95% bootstrap interval.
//
// Then the smallest set of relations found that stays within `tolerance` of the full set's best
// found, by greedy backward elimination: the relations left out in turn (all of them unless
// `parts` names some) in the order of what leaving each out alone costs (least first), each dropped
// for good when the best found without it (and without those dropped before) stays within the
// tolerance. A greedy search: the smallest set found, not a proven minimum. The set is chosen by
// exact evaluation, so it is design; its learned figures are measured afterwards on the same seeds,
// nothing tuned on them.
//
// On the 8x8 board. Every variant builds its own tables (about a second); the variants run on
// `threads` threads.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/statistics.hpp"
#include "domains/krk/tables.hpp"
#include "experiments/refusal.hpp"

namespace rookie {

struct AblationOptions {
    std::filesystem::path database;
    std::vector<std::uint64_t> seeds;        // the learner's seeds (the command's default: 101-110)
    std::vector<long> games;                 // the checkpoints evaluated, ascending
    bool relations = true, ractions = true;  // which parts are left out in turn
    std::vector<std::string> parts;          // or only these relations and r-actions, by name
    int max_iterations = 40;                 // of each policy iteration
    bool smallest = true;    // search for the smallest set of relations (the command: not with
                             // --parts or --only ractions)
    double tolerance = 0.1;  // of the full set's best found, in white moves
    unsigned threads = 0;    // 0: one per core
    bool quiet = false;      // no word of a tablebase built in memory
};

/// One variant of the r-space and its exact figures.
struct AblationRow {
    std::string kind;     // "full", "relation", "r-action" or "smallest set"
    std::string removed;  // what is left out (names, space-separated; "" for the full set)
    krk::RSpaceView view;
    long rstates = 0;                  // r-states over all starts
    double best_found = 0;             // exact mean of the best r-space policy found
    std::size_t best_found_draws = 0;  // its forced-draw starts (then best_found is over the rest)
    int iterations = 0;
    /// learned[c][s]: seed s's exact mean after games[c] (+inf where it draws from a start).
    std::vector<std::vector<double>> learned;
    std::vector<SeedSummary> summaries;  // per checkpoint, over the seeds
    double seconds = 0;  // the variant's wall time, tables to the last evaluation (variants
                         // run side by side on `threads` threads)
};

struct AblationReport {
    std::vector<long> games;
    std::vector<std::uint64_t> seeds;
    double tolerance = 0.1;
    std::vector<AblationRow> rows;     // the full set first, then the parts, then the set
    std::vector<std::string> kept;     // the smallest set's relations (empty: not searched)
    std::vector<std::string> dropped;  // the relations the search left out, in its order
    double seconds = 0;

    [[nodiscard]] const AblationRow& full() const { return rows.front(); }
};

/// Called as variants finish (from the worker threads, one call at a time).
using AblationProgress = std::function<void(const AblationRow&)>;

/// Runs the ablation. Refused (Usage) for no seeds, no checkpoints, a tolerance below 0 or a
/// part that names no relation or r-action (any_move cannot be left out);
/// throws store::StoreError when the database is refused.
[[nodiscard]] std::optional<Refusal> ablate_rspace(const AblationOptions& o,
                                                   const AblationProgress& progress,
                                                   AblationReport& out);

/// {"games", "seeds", "tolerance", "rows": [{"kind", "removed", "rstates", "best_found",
/// "best_found_draws", "iterations", "learned": [{"games", "mean", "lo", "hi", "worst",
/// "seeds": [...]}], "seconds"}], "smallest": {"kept", "dropped"}, "seconds"}; a seed
/// that draws is null.
[[nodiscard]] nlohmann::ordered_json ablation_json(const AblationReport& r);

}  // namespace rookie
