#pragma once
// Retrograde analysis of KRK: builds the whole tablebase in memory.

#include "tablebase/tablebase.hpp"

namespace rookie {

/// Seconds spent in each phase of the last build.
struct RetrogradeTimings {
    double classify = 0;   // legality, checks, mates, stalemates, rook captures
    double propagate = 0;  // alternating back-propagation of wins (white) and losses (black)
    double finish = 0;     // unreached legal positions marked as draws
    int iterations = 0;    // back-propagation rounds, = the longest mate + 1
};

/// Solves KRK exactly; `timings` (if given) receives the time of each phase.
[[nodiscard]] Tablebase build_tablebase(RetrogradeTimings* timings = nullptr);

}  // namespace rookie
