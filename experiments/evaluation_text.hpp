#pragma once
// The text forms of the evaluation service's results (experiments/evaluation.hpp), as `rookie
// eval` prints them: a heading line, then one figure a line.

#include <string>

#include "experiments/evaluation.hpp"

namespace rookie {

/// An exact evaluation; on an n x n board the heading starts "on the NxN board: ".
[[nodiscard]] std::string evaluation_text(const KrkExactResult& r);

/// The paper's protocol of played games.
[[nodiscard]] std::string evaluation_text(const KrkProtocolResult& r);

/// A grid or taxi policy's greedy figures, then each example episode.
[[nodiscard]] std::string evaluation_text(const GreedyResult& r);

}  // namespace rookie
