#pragma once
// The paper's protocol: games played from random starts, the fifty-move rule applied, on the
// 8x8 board or an n x n one (one algorithm over the position type, as evaluate.hpp's).
//
// `positions` random legal white-to-move starts (uniform over placements of the tablebase's
// board, from `seed`), each played `repeat` times; white follows the policy (a move drawn from
// its distribution), black is the defender: random (uniform over legal moves, the rook capture
// included) or optimal (the tablebase's longest resistance: take the rook when possible, else
// maximise the DTM, ties broken at random). A game ends in mate, in a draw (stalemate, the rook
// taken), or in a draw by the fifty-move rule after white's 50th move (FiftyMoveLimit,
// board/rules.hpp).
//
// The generator draws, in this order: every start (rejection sampling), then for each game of
// each round one sample of the policy's distribution and one pick among the defender's replies
// per move pair. The same seed therefore plays the same games, whatever is recorded.

#include <cstdint>
#include <vector>

#include "board/rules.hpp"
#include "board/sized.hpp"
#include "tablebase/board_types.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie {

/// The protocol's figures, whatever the board.
struct PlayedFigures {
    std::size_t games = 0;
    std::size_t mates = 0;
    double mean_white_moves = 0;  // over all games; a drawn game counts the moves it lasted
    double sd_white_moves = 0;
    int max_white_moves = 0;
    double draw_fraction = 0;
    std::vector<int> lengths;  // white moves of each game, in play order
};

/// The figures, and with `record` each game's start and moves, and whether it ended in mate.
template <class P>
struct BasicPlayedGames : PlayedFigures {
    std::vector<P> starts;
    std::vector<std::vector<typename BoardTypes<P>::Move>> moves;
    std::vector<bool> mated;
};

using PlayedGames = BasicPlayedGames<Position>;
using SizedPlayedGames = BasicPlayedGames<sized::Position>;

/// The protocol on P's board (the n x n board's size is the table's). Instantiated for
/// Position and sized::Position (play.cpp).
template <class P>
[[nodiscard]] BasicPlayedGames<P> play_protocol(const typename BoardTypes<P>::Policy& policy,
                                                Defender defender,
                                                const typename BoardTypes<P>::Tablebase& tb,
                                                int positions, int repeat, std::uint64_t seed,
                                                bool record = false);

/// The board named by the table: play_protocol(policy, defender, tb, ...) on either.
[[nodiscard]] inline PlayedGames play_protocol(const MovePolicy& policy, Defender defender,
                                               const Tablebase& tb, int positions, int repeat,
                                               std::uint64_t seed, bool record = false) {
    return play_protocol<Position>(policy, defender, tb, positions, repeat, seed, record);
}
[[nodiscard]] inline SizedPlayedGames play_protocol(const SizedMovePolicy& policy,
                                                    Defender defender,
                                                    const sized::SizedTablebase& tb, int positions,
                                                    int repeat, std::uint64_t seed,
                                                    bool record = false) {
    return play_protocol<sized::Position>(policy, defender, tb, positions, repeat, seed, record);
}

}  // namespace rookie
