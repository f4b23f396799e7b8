#pragma once
// Seconds elapsed on the steady clock, as the services report their run times.

#include <chrono>

namespace rookie {

[[nodiscard]] inline double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace rookie
