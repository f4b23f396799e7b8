#pragma once
// Stored policies: a learned Q-table with everything needed to use, trust and resume it
// (see docs/schema.md). Plain rows: store/ knows nothing of the learner's types.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "store/database.hpp"

namespace rookie::store {

struct PolicyRow {
    std::int64_t id = 0;  // assigned by the database
    std::string name;
    std::string domain;       // "krk", "grid", "taxi"
    std::string rspace;       // the relation and r-action names it was learned over
    std::string rspace_hash;  // their version hash: another hash means another r-space
    double alpha = 0, alpha_min = 0, gamma = 0, epsilon = 0, lambda = 0, q0 = 0;
    bool traces = true;
    std::string schedule;  // "constant" | "visits"
    // Where it learned (schema 9): the domain's environment options, a JSON object of strings
    // ({"defender": "random", "size": "8"}); the registry (experiments/) reads and writes it.
    std::string environment = "{}";
    std::string experiment;  // the group of runs it belongs to (the report's unit)
    // How it learned (schema 5): "qlambda", "q", "model" (train --method) or "policy-iteration";
    // and its prior, the order ties follow: "handmade" (the r-actions' own order) or
    // "shuffled:<ids first to last>".
    std::string method, prior;
    // Seconds spent learning, the exact evaluations at checkpoints left out (schema 6; 0 for
    // older rows and for policies not learned by `train`).
    double learning_seconds = 0;
    std::uint64_t seed = 0;
    std::int64_t episodes = 0;  // episodes trained so far (the last checkpoint)
    std::string rng_state;      // the generator after `episodes`, to resume bit for bit
    std::string created_at, updated_at;
};

struct QRow {
    std::uint64_t rstate = 0;
    int raction = 0;
    double q = 0;
    std::uint64_t visits = 0;
};

struct CurveRow {
    std::int64_t episode = 0;
    double mean_steps = 0, sd_steps = 0;
    int min_steps = 0, max_steps = 0;
    double success_rate = 0;
    // The greedy policy's evaluation at this point, where it was made (schema version 3).
    std::optional<double> greedy_mean, greedy_success;
};

struct StoredPolicy {
    PolicyRow info;
    std::vector<QRow> q;
    std::vector<CurveRow> curve;
    // The model-based learner's model at this checkpoint (schema 8; learn::RModel's bytes),
    // nullopt for other learners and older rows.
    std::optional<std::string> model;
};

/// Writes a checkpoint in one transaction: creates or updates the policy row (by name), replaces
/// its Q-values and its model (removed when `model` is nullopt) and adds the new curve points.
/// Returns the policy id.
std::int64_t save_policy(Database& db, PolicyRow info, const std::vector<QRow>& q,
                         const std::vector<CurveRow>& new_curve,
                         const std::optional<std::string>& model = std::nullopt);

/// The named policy, or (name empty) the newest of the domain; nullopt when there is none.
[[nodiscard]] std::optional<StoredPolicy> load_policy(Database& db, const std::string& name,
                                                      const std::string& domain);

/// Every stored policy, newest first (Q-values and curves not loaded).
[[nodiscard]] std::vector<PolicyRow> list_policies(Database& db);

/// The current UTC time, ISO 8601.
[[nodiscard]] std::string utc_now();

}  // namespace rookie::store
