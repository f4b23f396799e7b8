#pragma once
// Seconds elapsed on the steady clock, as the services report their run times, and the CPU
// seconds of a thread, as they report learning times.

#include <chrono>

#include <time.h>

namespace rookie {

[[nodiscard]] inline double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The CPU seconds of the calling thread: a run's learning time, whatever else runs beside it.
[[nodiscard]] inline double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

}  // namespace rookie
