#pragma once
// Learned policies between the database and the learner: Q-tables to rows and back, with the
// r-space check that refuses a policy learned over other relations or r-actions.

#include <filesystem>
#include <optional>
#include <string>

#include <unordered_map>

#include "domains/krk/optimize.hpp"
#include "learner/qtable.hpp"
#include "learner/rq_learning.hpp"
#include "store/policy_table.hpp"

namespace rookie {

/// Q-values as rows, in key order.
[[nodiscard]] std::vector<store::QRow> to_rows(const learn::QTable& q);

/// A Q-table from rows.
[[nodiscard]] learn::QTable from_rows(const std::vector<store::QRow>& rows, double q0);

/// A KRK policy row over the current r-space, with the learner's settings.
[[nodiscard]] store::PolicyRow krk_policy_row(const std::string& name,
                                              const learn::LearnerSettings& set,
                                              const std::string& defender, std::uint64_t seed,
                                              std::int64_t episodes);

/// A policy row of any domain: `environment` goes to the `defender` column (KRK's defender,
/// the grid's size, the taxi's variant).
[[nodiscard]] store::PolicyRow policy_row(const std::string& name, const std::string& domain,
                                          const std::string& rspace, const std::string& rspace_hash,
                                          const learn::LearnerSettings& set,
                                          const std::string& environment, std::uint64_t seed,
                                          std::int64_t episodes);

/// Was the stored policy learned by the flat baseline (primitive states and actions)?
[[nodiscard]] bool is_flat(const store::PolicyRow& row);

/// The r-space hash the running rookie has for the row's domain (and environment, for a flat
/// policy); empty when rookie knows no such domain or environment.
[[nodiscard]] std::string current_rspace_hash(const store::PolicyRow& row);

/// The named grid or taxi policy (or the newest of `domain` when `name` is empty), refused
/// with a one-line std::runtime_error as load_krk_policy does.
[[nodiscard]] store::StoredPolicy load_small_policy(const std::filesystem::path& path,
                                                    const std::string& name,
                                                    const std::string& domain);

/// The learner's settings stored in a policy row (the inverse of krk_policy_row).
[[nodiscard]] learn::LearnerSettings settings_of(const store::PolicyRow& row);

/// An r-space policy (one r-action per r-state) as the Q-table the learned strategy plays:
/// Q = 1 for the chosen r-action; elsewhere the hand-made choice, as the optimiser assumed.
[[nodiscard]] learn::QTable rspace_policy_table(const krk::RSpacePolicy& policy);

/// The named KRK policy (or the newest when `name` is empty) from the database at `path`.
/// Throws std::runtime_error with a one-line reason when there is none or it was learned over
/// another r-space; store::StoreError when the file is refused.
[[nodiscard]] store::StoredPolicy load_krk_policy(const std::filesystem::path& path,
                                                  const std::string& name);

}  // namespace rookie
