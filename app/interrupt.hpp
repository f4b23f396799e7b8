#pragma once
// The one SIGINT/SIGTERM guard of the commands that run long (train, demo, sweep): while one
// lives, the first such signal only sets a flag that the work polls between steps, so that it
// can checkpoint and stop cleanly; the command then exits 128 + the signal (130 for Ctrl-C).
// Every child process the command started gets the same signal at once; later signals change
// nothing. The previous handlers come back when the guard goes.

#include <atomic>
#include <csignal>

namespace rookie {

class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    /// Whether a signal came; which one (0: none).
    [[nodiscard]] static bool interrupted() { return signal_.load() != 0; }
    [[nodiscard]] static int signal() { return signal_.load(); }
    /// The exit code for the signal that came: 128 + its number.
    [[nodiscard]] static int exit_code() { return 128 + signal_.load(); }

  private:
    static void on_signal(int sig);
    static inline std::atomic<int> signal_{0};
    using Handler = void (*)(int);
    Handler previous_int_, previous_term_;
};

}  // namespace rookie
