#pragma once
// Learned defenders (`rookie train --self-play --name P` stores P-black; `rookie selfplay
// --name P`; docs/schema.md's `defender_policy`, version 11): one row per defender, its values
// as JSON text, with how and where it learned. Plain rows: store/ knows nothing of the
// learner's types.

#include <optional>
#include <string>
#include <vector>

#include "store/database.hpp"

namespace rookie::store {

struct DefenderPolicyRow {
    std::string name;       // unique; --force replaces a defender of the same name
    int size = 8;           // the board it learned on
    std::string view;       // "relations" | "positions"
    std::string view_hash;  // black's relations' fingerprint: another means another view
    long long seed = 0;
    long long games = 0;          // games it learned from
    std::string opponent;         // the white it learned against, e.g. "self-play with P"
    std::string settings;         // JSON: alpha, epsilon, discount, schedule
    std::string values;           // JSON: [[key, value], ...], the values that are not 0
    long long holds = 0;          // starts it holds against that white, exactly
    long long optimal_holds = 0;  // starts the optimal defender holds against the same
    double learning_seconds = 0;  // CPU, both sides' learning, evaluations left out
    std::string created_at;
};

/// Writes (or replaces) a defender in one transaction.
void save_defender_policy(Database& db, const DefenderPolicyRow& row);
/// The named defender (the newest when `name` is empty); nullopt when there is none, as in
/// files older than version 11.
[[nodiscard]] std::optional<DefenderPolicyRow> load_defender_policy(Database& db,
                                                                    const std::string& name);
/// Every stored one, newest first, without its values.
[[nodiscard]] std::vector<DefenderPolicyRow> list_defender_policies(Database& db);

}  // namespace rookie::store
