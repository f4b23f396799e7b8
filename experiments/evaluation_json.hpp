#pragma once
// The one JSON form of an exact evaluation: `rookie eval --json` writes it (and adds the
// policy, the shield and the board size where they apply), and the Python module returns it as
// a dict from its exact evaluations. docs/cli.md lists the fields.

#include <string_view>

#include <nlohmann/json.hpp>

#include "tablebase/evaluate.hpp"

namespace rookie {

/// {"strategy", "defender", "mode": "exact", "starts", "mates", "mean_white_moves",
/// "sd_white_moves", "draw_probability", "max_white_moves", "forced_draw_starts", "sweeps",
/// "converged", "seconds"}, in that order; a value that is not finite is null.
[[nodiscard]] nlohmann::ordered_json evaluation_json(std::string_view strategy,
                                                     const ExactEvaluation& e, double seconds);

}  // namespace rookie
