#pragma once
// Learned policies between the database and the learner: Q-tables to rows and back, policy
// rows with their environment and settings, and loading with the r-space check that refuses a
// policy learned over other relations or r-actions.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "domains/krk/optimize.hpp"
#include "experiments/environment.hpp"
#include "learner/rq_learning.hpp"
#include "rl/qtable.hpp"
#include "store/policy_table.hpp"

namespace rookie {

struct DomainSpec;

/// Q-values as rows, in key order.
[[nodiscard]] std::vector<store::QRow> to_rows(const learn::QTable& q);

/// A Q-table from rows, with the order its ties follow.
[[nodiscard]] learn::QTable from_rows(const std::vector<store::QRow>& rows, double q0,
                                      const learn::ActionOrder& order = {});
/// A stored policy's Q-table, with its initial value and its prior's order.
[[nodiscard]] learn::QTable from_policy(const store::StoredPolicy& policy);

/// The `prior` column: "handmade" for the ids' own order (empty), else "shuffled:<ids>".
[[nodiscard]] std::string prior_text(const std::vector<int>& order);
/// Its inverse; nullopt for text that is neither.
[[nodiscard]] std::optional<std::vector<int>> parse_prior(std::string_view text);
/// The priors `train --prior` takes: "handmade" (the r-actions' own order) and "shuffled".
[[nodiscard]] inline std::vector<std::string> prior_names() {
    return {"handmade", "shuffled"};
}
/// A uniformly random order of the ids 0..actions-1, fixed by the seed (--prior shuffled).
[[nodiscard]] std::vector<int> shuffled_order(int actions, std::uint64_t seed);

/// What a policy row says besides its Q-values: who it is and how it learned.
struct PolicyIdentity {
    std::string name;
    std::string experiment;  // empty: default_experiment(name)
    std::uint64_t seed = 0;
    std::int64_t episodes = 0;
};

/// A policy row of the environment, over the r-space `rspace` (names) with hash `rspace_hash`.
[[nodiscard]] store::PolicyRow policy_row(const PolicyIdentity& who, const Environment& env,
                                          const std::string& rspace, const std::string& rspace_hash,
                                          const learn::LearnerSettings& set);

/// A KRK policy row over the current r-space.
[[nodiscard]] store::PolicyRow krk_policy_row(const PolicyIdentity& who, Defender defender,
                                              const learn::LearnerSettings& set);

/// The `schedule` of an r-space policy found by policy iteration (rookie rspace optimize),
/// not learned.
inline constexpr std::string_view PolicyIterationSchedule = "policy-iteration";

/// The row of an r-space policy found by policy iteration over `who.episodes` rounds on the
/// n x n board of `board_size` (its environment's size); its Q-table is rspace_policy_table's.
[[nodiscard]] store::PolicyRow rspace_policy_row(const PolicyIdentity& who, Defender defender,
                                                 int board_size = 8);

/// Was the stored policy learned by the flat baseline (primitive states and actions)?
[[nodiscard]] bool is_flat(const store::PolicyRow& row);

/// The learner's settings stored in a policy row (the inverse of policy_row).
[[nodiscard]] learn::LearnerSettings settings_of(const store::PolicyRow& row);

/// An r-space policy (one r-action per r-state) as the Q-table the learned strategy plays:
/// Q = 1 for the chosen r-action; elsewhere the hand-made choice, as the optimiser assumed.
[[nodiscard]] learn::QTable rspace_policy_table(const krk::RSpacePolicy& policy);

/// The r-space policy a stored one plays (the best r-action of each r-state it has tried).
[[nodiscard]] krk::RSpacePolicy rspace_policy_of(const store::StoredPolicy& policy);

/// The named policy of the domain (or its newest when `name` is empty) from the database at
/// `path`. Throws std::runtime_error with a one-line reason when there is none, it is of
/// another domain, its environment is unknown or it was learned over another r-space;
/// store::StoreError when the file is refused.
[[nodiscard]] store::StoredPolicy load_policy(const std::filesystem::path& path,
                                              const std::string& name, const DomainSpec& domain);

/// The named KRK policy (or the newest when `name` is empty), as load_policy.
[[nodiscard]] store::StoredPolicy load_krk_policy(const std::filesystem::path& path,
                                                  const std::string& name);

}  // namespace rookie
