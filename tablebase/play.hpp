#pragma once
// The paper's protocol: games played from random starts, the fifty-move rule applied.
//
// `positions` random legal white-to-move starts (uniform over placements, from `seed`), each
// played `repeat` times; white follows the policy (a move drawn from its distribution), black
// is the defender: random (uniform over legal moves, the rook capture included) or optimal
// (the tablebase's longest resistance: take the rook when possible, else maximise the DTM,
// ties broken at random). A game ends in mate, in a draw (stalemate, the rook taken), or in a
// draw by the fifty-move rule after white's 50th move (FiftyMoveLimit, board/rules.hpp).

#include <cstdint>
#include <vector>

#include "board/rules.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie {

struct PlayedGames {
    std::size_t games = 0;
    std::size_t mates = 0;
    double mean_white_moves = 0;  // over all games; a drawn game counts the moves it lasted
    double sd_white_moves = 0;
    int max_white_moves = 0;
    double draw_fraction = 0;
    std::vector<int> lengths;  // white moves of each game, in play order
    // With `record`: each game's start and moves, and whether it ended in mate.
    std::vector<Position> starts;
    std::vector<std::vector<Move>> moves;
    std::vector<bool> mated;
};

[[nodiscard]] PlayedGames play_protocol(const MovePolicy& policy, Defender defender,
                                        const Tablebase& tb, int positions, int repeat,
                                        std::uint64_t seed, bool record = false);

}  // namespace rookie
