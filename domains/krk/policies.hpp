#pragma once
// KRK move policies built from the relational layer, for the exact evaluator, played games,
// the UCI engine and the console.

#include <cstdint>
#include <map>
#include <vector>

#include "ractions/ractions.hpp"
#include "tablebase/policy.hpp"

namespace rookie::krk {

/// The hand-made strategy: the first applicable r-action with a move, uniformly among them.
[[nodiscard]] MovePolicy manual_policy();
/// The same on the n x n board.
[[nodiscard]] SizedMovePolicy sized_manual_policy();

/// The r-space over all 175,168 white-to-move positions: which r-states occur, which r-actions
/// apply in each, and where an applicable r-action has no move (the paper's well-definedness
/// condition fails).
struct RSpaceSurvey {
    struct Violation {
        RState rstate = 0;
        int raction = 0;
        long positions = 0;         // positions of the r-state where it has no move
        long of = 0;                // positions of the r-state
        std::uint32_t example = 0;  // board index of one such position
    };
    long positions = 0;
    std::map<RState, long> rstates;  // r-state -> positions
    long pairs = 0;                  // applicable (r-state, r-action) pairs
    double mean_applicable = 0;      // r-actions per r-state
    std::vector<Violation> violations;
    std::array<long, RActionCount> manual_use{};  // positions where the manual strategy fires each
};

[[nodiscard]] RSpaceSurvey survey_rspace();

}  // namespace rookie::krk
