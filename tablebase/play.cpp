#include "tablebase/play.hpp"

#include <algorithm>
#include <cmath>

#include "board/movegen.hpp"
#include "board/random_position.hpp"

namespace rookie {

namespace {

template <class List>
auto pick(const List& moves, std::mt19937_64& rng) {
    std::uniform_int_distribution<std::size_t> k(0, moves.size() - 1);
    return moves[k(rng)];
}

// A random white-to-move start of the table's board.
Position random_start(std::mt19937_64& rng, const Tablebase&) {
    return random_position(rng, Color::White);
}
sized::Position random_start(std::mt19937_64& rng, const sized::SizedTablebase& tb) {
    return sized::random_position(rng, tb.size(), Color::White);
}

// White moves played from `start` until the game ends; `mated` tells how.
template <class P>
int play_game(P p, const typename BoardTypes<P>::Policy& policy, Defender defender,
              const typename BoardTypes<P>::Tablebase& tb, std::mt19937_64& rng, bool& mated,
              std::vector<typename BoardTypes<P>::Move>* record) {
    typename BoardTypes<P>::Distribution dist;
    mated = false;
    for (int moves = 1; moves <= FiftyMoveLimit; ++moves) {
        dist.clear();
        policy(p, dist);
        const auto move = dist.sample(rng);
        if (record) record->push_back(move);
        p = make_move(p, move);
        const auto replies = legal_moves(p);
        if (replies.empty()) {
            mated = in_check(p);
            return moves;
        }
        const auto reply =
            defender == Defender::Random ? pick(replies, rng) : pick(tb.best_moves(p), rng);
        if (record) record->push_back(reply);
        p = make_move(p, reply);
        if (!p.has_rook()) return moves;
    }
    return FiftyMoveLimit;
}

// The games' figures from their lengths and mates.
void summarise(PlayedFigures& out) {
    out.games = out.lengths.size();
    if (!out.games) return;
    double sum = 0, sum_sq = 0;
    for (const int n : out.lengths) {
        sum += n;
        sum_sq += double(n) * n;
    }
    const double g = double(out.games);
    out.max_white_moves = *std::max_element(out.lengths.begin(), out.lengths.end());
    out.mean_white_moves = sum / g;
    out.sd_white_moves =
        std::sqrt(std::max(0.0, sum_sq / g - out.mean_white_moves * out.mean_white_moves));
    out.draw_fraction = double(out.games - out.mates) / g;
}

}  // namespace

template <class P>
BasicPlayedGames<P> play_protocol(const typename BoardTypes<P>::Policy& policy, Defender defender,
                                  const typename BoardTypes<P>::Tablebase& tb, int positions,
                                  int repeat, std::uint64_t seed, bool record) {
    std::mt19937_64 rng(seed);
    std::vector<P> starts;
    for (int i = 0; i < positions; ++i) starts.push_back(random_start(rng, tb));
    BasicPlayedGames<P> out;
    for (int r = 0; r < repeat; ++r)
        for (const P& start : starts) {
            bool mated = false;
            std::vector<typename BoardTypes<P>::Move> moves;
            out.lengths.push_back(
                play_game<P>(start, policy, defender, tb, rng, mated, record ? &moves : nullptr));
            out.mates += mated;
            if (record) {
                out.starts.push_back(start);
                out.moves.push_back(std::move(moves));
                out.mated.push_back(mated);
            }
        }
    summarise(out);
    return out;
}

template PlayedGames play_protocol<Position>(const MovePolicy&, Defender, const Tablebase&, int,
                                             int, std::uint64_t, bool);
template SizedPlayedGames play_protocol<sized::Position>(const SizedMovePolicy&, Defender,
                                                         const sized::SizedTablebase&, int, int,
                                                         std::uint64_t, bool);

}  // namespace rookie
