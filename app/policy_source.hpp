#pragma once
// Learned policies between the database and the learner: Q-tables to rows and back, with the
// r-space check that refuses a policy learned over other relations or r-actions.

#include <filesystem>
#include <optional>
#include <string>

#include "learner/qtable.hpp"
#include "store/policy_table.hpp"

namespace rookie {

/// Q-values as rows, in key order.
[[nodiscard]] std::vector<store::QRow> to_rows(const learn::QTable& q);

/// A Q-table from rows.
[[nodiscard]] learn::QTable from_rows(const std::vector<store::QRow>& rows, double q0);

/// The named KRK policy (or the newest when `name` is empty) from the database at `path`.
/// Throws std::runtime_error with a one-line reason when there is none or it was learned over
/// another r-space; store::StoreError when the file is refused.
[[nodiscard]] store::StoredPolicy load_krk_policy(const std::filesystem::path& path,
                                                  const std::string& name);

}  // namespace rookie
