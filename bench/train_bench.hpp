#pragma once
// `rookie bench train`: KRK self-play training speed, one core.

#include <vector>

#include "bench/tablebase_bench.hpp"

namespace rookie {

/// Tabulating r-states and r-actions; training games per second with the tables (Watkins's
/// Q(lambda), random defender) and without them (relations computed at every step); the n x n
/// tables' tabulation (6x6, 10x10) and training with them on 6x6.
[[nodiscard]] std::vector<BenchFigure> run_train_bench(int repeat);

}  // namespace rookie
