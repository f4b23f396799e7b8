#pragma once
// KRK move policies built from the relational layer, for the exact evaluator, played games,
// the UCI engine and the console.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ractions/ractions.hpp"
#include "tablebase/policy.hpp"

namespace rookie::krk {

/// The hand-made strategy: the first applicable r-action with a move, uniformly among them.
[[nodiscard]] MovePolicy manual_policy();
/// The same on the n x n board.
[[nodiscard]] SizedMovePolicy sized_manual_policy();

/// The r-space over every legal white-to-move position of a board (175,168 on 8x8): which
/// r-states occur, which r-actions apply in each, and where an applicable r-action has no move
/// (the paper's well-definedness condition fails).
struct RSpaceSurvey {
    struct Violation {
        RState rstate = 0;
        int raction = 0;
        long positions = 0;         // positions of the r-state where it has no move
        long of = 0;                // positions of the r-state
        std::uint32_t example = 0;  // one such position: 8x8 board index, n x n placement index
        std::string example_fen;    // and its FEN
    };
    int size = 8;  // the board's n
    long positions = 0;
    std::map<RState, long> rstates;  // r-state -> positions
    long pairs = 0;                  // applicable (r-state, r-action) pairs
    double mean_applicable = 0;      // r-actions per r-state
    std::vector<Violation> violations;
    std::array<long, RActionCount> manual_use{};  // positions where the manual strategy fires each
};

/// Over the 8x8 board's positions, by board index.
[[nodiscard]] RSpaceSurvey survey_rspace();
/// Over the n x n board's (3 <= n <= 16), by placement index (tablebase/sized_tablebase.hpp): at
/// n = 8 the same counts as survey_rspace(), the examples numbered otherwise.
[[nodiscard]] RSpaceSurvey survey_rspace(int size);

}  // namespace rookie::krk
