#pragma once
// Random legal KRK positions for tests, from an explicit seed.

#include <cstdint>
#include <random>
#include <vector>

#include "board/position.hpp"

namespace rookie::testing {

/// `count` random legal positions, alternating white and black to move.
std::vector<Position> random_positions(std::uint64_t seed, int count);

}  // namespace rookie::testing
