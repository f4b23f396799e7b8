#pragma once
// Perft: the number of leaf nodes of the legal move tree to a fixed depth, counted the way
// Stockfish 15.1 counts them (bulk counting at the last ply; after the black king takes the
// rook the K vs K game goes on; a mated or stalemated side has no moves and contributes 0).

#include <cstdint>
#include <utility>
#include <vector>

#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie {

/// Leaves at `depth` plies below a legal position (1 at depth 0).
[[nodiscard]] std::uint64_t perft(const Position& p, int depth);

/// perft(p, depth) split by root move, in legal_moves() order.
[[nodiscard]] std::vector<std::pair<Move, std::uint64_t>> perft_divide(const Position& p,
                                                                       int depth);

}  // namespace rookie
