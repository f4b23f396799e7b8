#pragma once
// The JSON forms of the evaluation service's results (experiments/evaluation.hpp): `rookie eval
// --json` writes them, and the Python module returns the exact one as a dict from its exact
// evaluations. docs/cli.md lists the fields.

#include <string_view>

#include <nlohmann/json.hpp>

#include "experiments/evaluation.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie {

/// The one JSON form of an exact evaluation: {"strategy", "defender", "mode": "exact",
/// "starts", "mates", "mean_white_moves", "sd_white_moves", "draw_probability",
/// "max_white_moves", "forced_draw_starts", "sweeps", "converged", "seconds"}, in that order; a
/// value that is not finite is null.
[[nodiscard]] nlohmann::ordered_json evaluation_json(std::string_view strategy,
                                                     const ExactEvaluation& e, double seconds);

/// The same with what `eval` adds: on 8x8 the policy, the shield and the loss split; on an
/// n x n board the size (and a learned strategy's policy, bare).
[[nodiscard]] nlohmann::ordered_json evaluation_json(const KrkExactResult& r);

/// The paper's protocol: the options it played by and the games' figures, "mode": "protocol".
[[nodiscard]] nlohmann::ordered_json evaluation_json(const KrkProtocolResult& r);

/// A grid or taxi policy's greedy figures, with the example episodes.
[[nodiscard]] nlohmann::ordered_json evaluation_json(const GreedyResult& r);

}  // namespace rookie
