#include "board/random_position.hpp"

namespace rookie {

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

}  // namespace rookie
