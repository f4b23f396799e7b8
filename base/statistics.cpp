#include "base/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace rookie {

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
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    // The interquartile mean: the middle half, the quartiles' shares of the boundary values
    // weighted in (so that it is defined for any n).
    const double n = double(sorted.size()), cut = n / 4;
    double sum = 0, weight = 0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        const double from = std::max(double(i), cut), to = std::min(double(i + 1), n - cut);
        if (to > from) {
            sum += (to - from) * sorted[i];
            weight += to - from;
        }
    }
    out.iqm = weight > 0 ? sum / weight : out.mean;
    std::mt19937_64 rng(20211206);
    std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
    std::vector<double> means(10'000);
    for (double& m : means) {
        double s = 0;
        for (std::size_t k = 0; k < values.size(); ++k) s += values[pick(rng)];
        m = s / n;
    }
    std::sort(means.begin(), means.end());
    out.lo = means[means.size() * 25 / 1000];
    out.hi = means[means.size() * 975 / 1000 - 1];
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
