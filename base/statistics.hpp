#pragma once
// The statistics every figure of rookie is computed with, defined once: the mean, the median
// (of benchmark repeats and of runs), a mean over seeds with its bootstrap interval, and the
// median number of games runs need to reach a mark, counting the runs that never reach it.

#include <cstddef>
#include <optional>
#include <vector>

namespace rookie {

/// The arithmetic mean; 0 for an empty sample.
[[nodiscard]] double mean_of(const std::vector<double>& xs);

/// The median: the middle value of the sorted sample, or the mean of the two middle values
/// when its size is even. NaN values are missing ones, left out; NaN when none is left.
/// Infinite values sort last, so a median that involves one is infinite.
[[nodiscard]] double median(std::vector<double> xs);

/// A mean over seeds with its 95% bootstrap interval (percentile method, 10,000 resamples of
/// the seeds, a fixed generator so a report is reproducible), the interquartile mean (the
/// mean of the middle half, Agarwal et al. 2021) and the worst (largest) value.
struct SeedSummary {
    double mean = 0, lo = 0, hi = 0, iqm = 0, worst = 0;
    std::size_t n = 0;
};
[[nodiscard]] SeedSummary summarize_seeds(const std::vector<double>& values);

/// How many games runs needed to reach a mark: per run, the first checkpoint at or past it,
/// or nullopt when it never got there within its games.
struct Reaching {
    std::optional<double> median;  // over every run, a run that never got there counted as
                                   // slower than any other; nullopt when that median is
                                   // such a run (at most half of the runs reached the mark)
    std::size_t reached = 0, runs = 0;
};
[[nodiscard]] Reaching reaching(const std::vector<std::optional<long>>& games);

}  // namespace rookie
