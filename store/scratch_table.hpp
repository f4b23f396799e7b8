#pragma once
// Representations learned from scratch (`rookie rspace scratch --name`, docs/schema.md's
// `scratch_policy`, version 10): one row per policy, its tree of pool predicates and its
// leaves' values as JSON text, with how and where it learned and its exact figure there. Plain
// rows: store/ knows nothing of the learner's types.

#include <optional>
#include <string>
#include <vector>

#include "store/database.hpp"

namespace rookie::store {

struct ScratchPolicyRow {
    std::string name;       // unique; a policy of the same name is replaced
    int size = 8;           // the board it learned on
    std::string pool_hash;  // the candidate pool's fingerprint: another means another pool
    long long seed = 0;
    long long games = 0;          // games learned from
    std::string settings;         // JSON: the learner's settings
    std::string representation;   // JSON: {"nodes": [[node, predicate], ...], "values": ...}
    double mean_white_moves = 0;  // exact, against the random king on its board; NaN: loops
    double draw_probability = 0;
    double learning_seconds = 0;  // CPU, evaluations left out
    std::string created_at;
};

/// Writes (or replaces) a policy in one transaction.
void save_scratch_policy(Database& db, const ScratchPolicyRow& row);
/// The named policy (the newest when `name` is empty); nullopt when there is none, as in files
/// older than version 10.
[[nodiscard]] std::optional<ScratchPolicyRow> load_scratch_policy(Database& db,
                                                                  const std::string& name);
/// Every stored one, newest first, without its representation.
[[nodiscard]] std::vector<ScratchPolicyRow> list_scratch_policies(Database& db);

}  // namespace rookie::store
