#include "base/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <utility>

namespace rookie {

namespace {

constexpr std::uint64_t BootstrapSeed = 20211206;
constexpr std::size_t Resamples = 10'000;

// The 2.5% and 97.5% points of sorted bootstrap statistics.
std::pair<double, double> percentile_interval(std::vector<double>& stats) {
    std::sort(stats.begin(), stats.end());
    return {stats[stats.size() * 25 / 1000], stats[stats.size() * 975 / 1000 - 1]};
}

std::vector<double> resample(const std::vector<double>& xs, std::mt19937_64& rng) {
    std::uniform_int_distribution<std::size_t> pick(0, xs.size() - 1);
    std::vector<double> out(xs.size());
    for (double& x : out) x = xs[pick(rng)];
    return out;
}

double lower_share(const std::vector<double>& x, const std::vector<double>& y) {
    double wins = 0;
    for (const double a : x)
        for (const double b : y) wins += a < b ? 1.0 : a == b ? 0.5 : 0.0;
    return wins / (double(x.size()) * double(y.size()));
}

}  // namespace

double mean_of(const std::vector<double>& xs) {
    double s = 0;
    for (double x : xs) s += x;
    return xs.empty() ? 0 : s / double(xs.size());
}

double median(std::vector<double> xs) {
    std::erase_if(xs, [](double x) { return std::isnan(x); });
    if (xs.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(xs.begin(), xs.end());
    const std::size_t n = xs.size();
    return n % 2 ? xs[n / 2] : (xs[n / 2 - 1] + xs[n / 2]) / 2;
}

SeedSummary summarize_seeds(const std::vector<double>& values) {
    SeedSummary out;
    out.n = values.size();
    if (values.empty()) return out;
    out.mean = mean_of(values);
    out.worst = *std::max_element(values.begin(), values.end());
    out.iqm = interquartile_mean(values);
    const double n = double(values.size());
    std::mt19937_64 rng(BootstrapSeed);
    std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
    std::vector<double> means(Resamples);
    for (double& m : means) {
        double s = 0;
        for (std::size_t k = 0; k < values.size(); ++k) s += values[pick(rng)];
        m = s / n;
    }
    std::tie(out.lo, out.hi) = percentile_interval(means);
    return out;
}

double interquartile_mean(std::vector<double> values) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const double n = double(values.size()), cut = n / 4;
    double sum = 0, weight = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double from = std::max(double(i), cut), to = std::min(double(i + 1), n - cut);
        if (to > from) {
            sum += (to - from) * values[i];
            weight += to - from;
        }
    }
    return sum / weight;
}

namespace {

// The ranks of a sample, 1 for the least, ties given their mean rank.
std::vector<double> ranks_of(const std::vector<double>& x) {
    std::vector<std::size_t> order(x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    std::vector<double> rank(x.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
        for (std::size_t k = i; k <= j; ++k) rank[order[k]] = double(i + j) / 2 + 1;
        i = j + 1;
    }
    return rank;
}

}  // namespace

double rank_correlation(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size() || x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> rx = ranks_of(x), ry = ranks_of(y);
    const double mx = mean_of(rx), my = mean_of(ry);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < rx.size(); ++i) {
        sxy += (rx[i] - mx) * (ry[i] - my);
        sxx += (rx[i] - mx) * (rx[i] - mx);
        syy += (ry[i] - my) * (ry[i] - my);
    }
    if (sxx == 0 || syy == 0) return std::numeric_limits<double>::quiet_NaN();
    return sxy / std::sqrt(sxx * syy);
}

Estimate iqm_interval(const std::vector<double>& runs) {
    Estimate out;
    out.n = runs.size();
    if (runs.empty()) return out;
    out.value = interquartile_mean(runs);
    std::mt19937_64 rng(BootstrapSeed);
    std::vector<double> stats(Resamples);
    for (double& s : stats) s = interquartile_mean(resample(runs, rng));
    std::tie(out.lo, out.hi) = percentile_interval(stats);
    return out;
}

Estimate probability_of_improvement(const std::vector<double>& x, const std::vector<double>& y) {
    Estimate out;
    out.n = std::min(x.size(), y.size());
    if (x.empty() || y.empty()) {
        out.value = out.lo = out.hi = std::numeric_limits<double>::quiet_NaN();
        return out;
    }
    out.value = lower_share(x, y);
    std::mt19937_64 rng(BootstrapSeed);
    std::vector<double> stats(Resamples);
    for (double& s : stats) s = lower_share(resample(x, rng), resample(y, rng));
    std::tie(out.lo, out.hi) = percentile_interval(stats);
    return out;
}

Reaching reaching(const std::vector<std::optional<long>>& games) {
    Reaching out;
    out.runs = games.size();
    std::vector<double> all;
    for (const auto& g : games) {
        all.push_back(g ? double(*g) : std::numeric_limits<double>::infinity());
        out.reached += g.has_value();
    }
    if (const double m = median(all); std::isfinite(m)) out.median = m;
    return out;
}

}  // namespace rookie
