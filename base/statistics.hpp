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

/// Spearman's rank correlation of two samples of one size: Pearson's correlation of their
/// ranks, ties given their mean rank. NaN when either sample has a single distinct value or
/// fewer than two points.
[[nodiscard]] double rank_correlation(const std::vector<double>& x, const std::vector<double>& y);

/// The interquartile mean: the mean of the middle half of the sorted sample, the values at the
/// quartiles weighted by their share (so it is defined for any n; Agarwal et al. 2021). An
/// infinite value in the middle half makes it infinite. 0 for an empty sample.
[[nodiscard]] double interquartile_mean(std::vector<double> values);

/// A statistic with its 95% percentile bootstrap interval.
struct Estimate {
    double value = 0, lo = 0, hi = 0;
    std::size_t n = 0;  // the runs it is over (for two samples, the smaller one's)
};

/// The interquartile mean of runs with its stratified bootstrap interval, as rliable computes
/// it: 10,000 resamples of the runs, drawn within each task (here one task per call, so the
/// runs of the one method and budget), a fixed generator. Scores may be infinite (a run that
/// draws, worse than any that mates).
[[nodiscard]] Estimate iqm_interval(const std::vector<double>& runs);

/// rliable's probability of improvement of x over y, lower scores being better: the chance
/// that a run of x scores lower than a run of y, ties counted half (the Mann-Whitney U over
/// n m), with its stratified bootstrap interval (x's and y's runs resampled separately,
/// 10,000 times). NaN for an empty sample.
[[nodiscard]] Estimate probability_of_improvement(const std::vector<double>& x,
                                                  const std::vector<double>& y);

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
