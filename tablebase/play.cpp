#include "tablebase/play.hpp"

#include <cmath>

#include "board/movegen.hpp"
#include "board/random_position.hpp"

namespace rookie {

namespace {

Move pick(const MoveList& moves, std::mt19937_64& rng) {
    std::uniform_int_distribution<std::size_t> k(0, moves.size() - 1);
    return moves[k(rng)];
}

// White moves played from `start` until the game ends; `mated` tells how.
int play_game(Position p, const MovePolicy& policy, Defender defender, const Tablebase& tb,
              std::mt19937_64& rng, bool& mated, std::vector<Move>* record) {
    MoveDistribution dist;
    mated = false;
    for (int moves = 1; moves <= FiftyMoveLimit; ++moves) {
        dist.clear();
        policy(p, dist);
        const Move move = dist.sample(rng);
        if (record) record->push_back(move);
        p = make_move(p, move);
        const MoveList replies = legal_moves(p);
        if (replies.empty()) {
            mated = in_check(p);
            return moves;
        }
        const Move reply =
            defender == Defender::Random ? pick(replies, rng) : pick(tb.best_moves(p), rng);
        if (record) record->push_back(reply);
        p = make_move(p, reply);
        if (!p.has_rook()) return moves;
    }
    return FiftyMoveLimit;
}

}  // namespace

PlayedGames play_protocol(const MovePolicy& policy, Defender defender, const Tablebase& tb,
                          int positions, int repeat, std::uint64_t seed, bool record) {
    std::mt19937_64 rng(seed);
    std::vector<Position> starts;
    for (int i = 0; i < positions; ++i) starts.push_back(random_position(rng, Color::White));
    PlayedGames out;
    double sum = 0, sum_sq = 0;
    for (int r = 0; r < repeat; ++r)
        for (const Position& start : starts) {
            bool mated = false;
            std::vector<Move> moves;
            const int n =
                play_game(start, policy, defender, tb, rng, mated, record ? &moves : nullptr);
            if (record) {
                out.starts.push_back(start);
                out.moves.push_back(std::move(moves));
                out.mated.push_back(mated);
            }
            out.lengths.push_back(n);
            out.mates += mated;
            sum += n;
            sum_sq += double(n) * n;
            out.max_white_moves = std::max(out.max_white_moves, n);
        }
    out.games = out.lengths.size();
    if (out.games) {
        const double g = double(out.games);
        out.mean_white_moves = sum / g;
        out.sd_white_moves =
            std::sqrt(std::max(0.0, sum_sq / g - out.mean_white_moves * out.mean_white_moves));
        out.draw_fraction = double(out.games - out.mates) / g;
    }
    return out;
}

}  // namespace rookie
