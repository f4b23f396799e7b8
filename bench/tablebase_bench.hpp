#pragma once
// `rookie bench tablebase`: the speed of building, storing, loading, probing and evaluating.

#include <string>
#include <vector>

namespace rookie {

struct BenchFigure {
    std::string name;
    double value = 0;    // the median over the repeats
    std::string unit;    // "ms", "ns", ...
    std::string target;  // the target, for the reader
};

/// Runs each measurement `repeat` times (probes: 10 million per repeat) and keeps the median.
[[nodiscard]] std::vector<BenchFigure> run_tablebase_bench(int repeat);

}  // namespace rookie
