#include "tests/random_positions.hpp"

namespace rookie::testing {

Position random_position(std::mt19937_64& rng, Color side_to_move) {
    std::uniform_int_distribution<int> square(0, 63);
    for (;;) {
        Position p;
        p.white_king = square_at(square(rng));
        p.white_rook = square_at(square(rng));
        p.black_king = square_at(square(rng));
        p.side_to_move = side_to_move;
        if (is_legal(p)) return p;
    }
}

std::vector<Position> random_positions(std::uint64_t seed, int count) {
    std::mt19937_64 rng(seed);
    std::vector<Position> out;
    for (int i = 0; i < count; ++i)
        out.push_back(random_position(rng, i % 2 ? Color::Black : Color::White));
    return out;
}

}  // namespace rookie::testing
