#pragma once
// Independent jobs side by side: each index of 0..count-1 run once, on up to `threads` threads
// (0: one per core), the calling thread among them. How the experiments run their seeds.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace rookie {

/// Calls job(i) for every i in 0..count-1, each once, in no fixed order, and returns when all
/// are done. The first exception a job throws is rethrown here once every thread has stopped
/// (the jobs not yet begun are not run).
template <class Job>
void parallel_for(std::size_t count, unsigned threads, Job&& job) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex guard;
    auto work = [&] {
        for (std::size_t i; (i = next++) < count;) try {
                job(i);
            } catch (...) {
                const std::lock_guard lock(guard);
                if (!failure) failure = std::current_exception();
                next = count;
            }
    };
    const unsigned n = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < std::min<std::size_t>(n, count); ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace rookie
