#pragma once
// The JSON forms of training: `rookie train --json` and `rookie policies --json` write them,
// and a server or the Python module would give the same. docs/cli.md lists the fields.

#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/training.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

/// One run: {"name", "domain", "environment", "flat", "seed", "episodes", "seconds",
/// "episodes_per_second", "r_states", "pairs", then for KRK "final_mean_white_moves",
/// "exact_mean_white_moves", "exact_draw_probability", else "final_mean_steps", "mean_steps",
/// "optimal_steps", "success_rate", "method"}.
[[nodiscard]] nlohmann::ordered_json run_json(const RunResult& r, const DomainSpec& spec);

/// One run's object, or with several {"runs": [...], "curve": [{"episode", "mean", "min",
/// "max"}, ...]} (Training::curve_across).
[[nodiscard]] nlohmann::ordered_json training_json(const Training& t,
                                                   const std::vector<RunResult>& results);

/// A stored policy's row as `rookie policies --json` lists it.
[[nodiscard]] nlohmann::ordered_json policy_row_json(const store::PolicyRow& r);

}  // namespace rookie
