#pragma once
// The grid world and the taxi as tasks: relational (rQ-learning) or flat (Q-learning over the
// primitive states and actions, the baseline). Made through the registry.

#include <memory>
#include <string>
#include <string_view>

#include "experiments/task.hpp"

namespace rookie {

/// Throws std::invalid_argument with a one-line reason (a flat grid too large to tabulate).
[[nodiscard]] std::unique_ptr<Task> make_grid_task(const Environment& environment);
/// Throws std::invalid_argument for a variant the taxi does not have.
[[nodiscard]] std::unique_ptr<Task> make_taxi_task(const Environment& environment);

/// The flat view's r-space text for a domain and environment (its hash is its fingerprint).
[[nodiscard]] std::string flat_rspace(std::string_view domain, std::string_view environment);

}  // namespace rookie
