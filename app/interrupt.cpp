#include "app/interrupt.hpp"

#include "base/child_process.hpp"

namespace rookie {

InterruptGuard::InterruptGuard() {
    signal_ = 0;
    previous_int_ = std::signal(SIGINT, on_signal);
    previous_term_ = std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
}

// The first signal is passed on to the children and kept; later ones change nothing (a child in
// this process group may get a terminal's Ctrl-C twice over, and must still checkpoint).
void InterruptGuard::on_signal(int sig) {
    int none = 0;
    if (signal_.compare_exchange_strong(none, sig)) signal_children(sig);
}

}  // namespace rookie
