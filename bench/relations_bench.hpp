#pragma once
// `rookie bench relations`: how fast the relational layer is, for the learner's sake.

#include <vector>

#include "bench/tablebase_bench.hpp"

namespace rookie {

/// Positions per second for computing the r-state (all 26 relations) and for instantiating
/// every applicable r-action, over all 175,168 white-to-move positions; medians of `repeat`.
[[nodiscard]] std::vector<BenchFigure> run_relations_bench(int repeat);

}  // namespace rookie
