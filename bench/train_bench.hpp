#pragma once
// `rookie bench train`: KRK self-play training speed, one core.

#include <vector>

#include "bench/tablebase_bench.hpp"

namespace rookie {

/// Tabulating r-states and r-actions; training games per second with the tables (Watkins's
/// Q(lambda), random defender) and without them (relations computed at every step).
[[nodiscard]] std::vector<BenchFigure> run_train_bench(int repeat);

}  // namespace rookie
