#include "tests/random_positions.hpp"

#include "board/random_position.hpp"

namespace rookie::testing {

std::vector<Position> random_positions(std::uint64_t seed, int count) {
    std::mt19937_64 rng(seed);
    std::vector<Position> out;
    for (int i = 0; i < count; ++i)
        out.push_back(random_position(rng, i % 2 ? Color::Black : Color::White));
    return out;
}

}  // namespace rookie::testing
