#pragma once
// The grid world and the taxi as tasks: relational (rQ-learning) or flat (Q-learning over the
// primitive states and actions, the baseline). Made through the registry.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "experiments/task.hpp"

namespace rookie {

/// Why a grid task cannot be made (a flat grid too large to tabulate); nullopt when it can.
[[nodiscard]] std::optional<std::string> grid_refusal(const Environment& environment);
/// Throws std::invalid_argument with grid_refusal's reason.
[[nodiscard]] std::unique_ptr<Task> make_grid_task(const Environment& environment);
/// Throws std::invalid_argument for a variant the taxi does not have.
[[nodiscard]] std::unique_ptr<Task> make_taxi_task(const Environment& environment);

/// The flat view's r-space text for a domain and environment, and its version hash (the
/// text's fingerprint): the flat view's states are the environment's own, so a flat policy
/// belongs to one environment.
[[nodiscard]] std::string flat_rspace(std::string_view domain, std::string_view environment);
[[nodiscard]] std::string flat_rspace_hash(std::string_view domain, std::string_view environment);

}  // namespace rookie
