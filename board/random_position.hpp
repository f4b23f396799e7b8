#pragma once
// Uniformly random legal KRK positions from an explicit generator (never a global one).

#include <random>

#include "board/position.hpp"

namespace rookie {

/// A uniformly random legal placement of king, rook and king with the given side to move
/// (rejection sampling over the 64^3 placements; clocks 0 and 1).
[[nodiscard]] Position random_position(std::mt19937_64& rng, Color side_to_move);

}  // namespace rookie
