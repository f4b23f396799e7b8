#pragma once
// Retrograde analysis of KRK, one algorithm for every board (retrograde.cpp): the 8x8 board
// with the black king's squares as one Bitboard, the n x n board (3..16) with 256-bit sets
// (square_set.hpp). Each board keeps its own table and index: build_tablebase gives the 8x8
// Tablebase (board/index.hpp), sized::build_sized_tablebase the SizedTablebase
// (sized_tablebase.hpp); both call retrograde<Set> and only package its output.

#include <cstddef>
#include <cstdint>
#include <span>

#include "tablebase/tablebase.hpp"

namespace rookie {

/// Seconds spent in each phase of the last build.
struct RetrogradeTimings {
    double classify = 0;   // legality, checks, mates, the sets of each placement
    double propagate = 0;  // alternating back-propagation of wins (white) and losses (black)
    double finish = 0;     // unreached legal positions marked as draws
    int iterations = 0;    // back-propagation rounds, = the longest mate + 1
    std::size_t working_bytes = 0;  // the solver's sets and flags and the two value arrays
};

/// Solves KRK on the n x n board whose squares fit Set: Bitboard for n = 8, SquareSet256 for
/// 3 <= n <= 16 (instantiated for those two in retrograde.cpp). Writes one byte per placement
/// (a depth to mate in white moves, or DrawValue) into `white` and `black` (white / black to
/// move, n^6 bytes each, which the caller fills with IllegalValue: illegal slots are left as
/// they are) in the dense index
///     (wk * n^2 + wr) * n^2 + bk,   square = n * rank + file.
/// On 8x8, white then black is board/index.hpp's index, the side to move its top digit.
template <class Set>
RetrogradeTimings retrograde(int size, std::span<std::uint8_t> white,
                             std::span<std::uint8_t> black);

/// Solves KRK exactly on 8x8; `timings` (if given) receives the time of each phase.
[[nodiscard]] Tablebase build_tablebase(RetrogradeTimings* timings = nullptr);

}  // namespace rookie
