#pragma once
// A deliberately naive move generator, written without board/'s attack tables or bitboards:
// every piece of the side to move tries all 64 destinations, geometry and paths are checked
// square by square, and a move is kept when the mover's king is not attacked afterwards.

#include <vector>

#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie::testing {

/// Legal moves, sorted by (from, to).
std::vector<Move> naive_moves(const Position& p);

/// Is `target` attacked by `by`'s pieces in `p`, found by walking the board?
bool naive_attacked(const Position& p, int target_file, int target_rank, Color by);

/// Is the side to move in check?
bool naive_in_check(const Position& p);

}  // namespace rookie::testing
