#pragma once
// The median of a sample, for benchmark figures on a noisy machine.

#include <algorithm>
#include <vector>

namespace rookie {

[[nodiscard]] inline double median(std::vector<double> xs) {
    if (xs.empty()) return 0;
    std::sort(xs.begin(), xs.end());
    const std::size_t n = xs.size();
    return n % 2 ? xs[n / 2] : (xs[n / 2 - 1] + xs[n / 2]) / 2;
}

}  // namespace rookie
