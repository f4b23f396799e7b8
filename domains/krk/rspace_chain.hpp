#pragma once
// The Markov chain of an r-space policy over a board's tables (tables.hpp), the parts that the
// optimiser (optimize.hpp) and the diagnosis (diagnose.hpp) share: the r-action a policy plays
// in a start, the expected moves from each black position given the values of the starts, an
// r-action's Q-value in a start, and how often a policy visits each start.
//
// Values count a start that may never end at LoopCost, a large finite number, so that a
// policy that loops or loses the rook is worse by a measurable amount rather than infinitely;
// where nothing loops, every figure is the exact one.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "domains/krk/tables.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie::krk {

using RSpacePolicy = std::unordered_map<RState, int>;  // r-state -> r-action; absent: manual

namespace chain {

inline constexpr int AnyMove = RActionCount - 1;
inline constexpr double LoopCost = 1000;  // expected moves used for a start that may never end
inline constexpr std::uint32_t NoId = PositionGraph::NoId;  // a reply that takes the rook
static_assert(NoId == sized::SizedGraph::NoId);

// The r-action the policy plays in position w.
template <class Tables>
int choice(const Tables& t, const RSpacePolicy& policy, std::uint32_t w) {
    learn::ActionMask offered = t.applicable(w);
    const learn::ActionMask any = learn::ActionMask{1} << AnyMove;
    if (offered & ~any) offered &= ~any;
    const auto it = policy.find(t.rstate(w));
    if (it != policy.end() && (offered >> it->second & 1)) return it->second;
    return std::countr_zero(offered);  // the hand-made order's first offered r-action
}

// Expected white moves still to come after white's move, from each black position.
template <class Tables>
std::vector<double> black_values(const Tables& t, const std::vector<double>& e, Defender defender) {
    const auto& g = t.graph();
    std::vector<double> eb(g.black_count(), 0.0);
    for (std::uint32_t b = 0; b < g.black_count(); ++b) {
        if (g.black_mated(b) || g.black_stalemated(b)) continue;
        double sum = 0, worst = 0;
        for (std::uint32_t w2 : t.replies(b)) {
            const double v = w2 == NoId ? LoopCost : e[w2];
            sum += v;
            worst = std::max(worst, v);
        }
        eb[b] = defender == Defender::Random ? sum / double(t.replies(b).size()) : worst;
    }
    return eb;
}

// 1 + the expected moves after r-action a's moves (at random) from start w.
template <class Tables>
double q_value(const Tables& t, const std::vector<double>& eb, std::uint32_t w, int a) {
    const auto& g = t.graph();
    const auto targets = t.white_targets(w);
    double sum = 0;
    int n = 0;
    for (std::uint64_t bits = t.moves(w, a); bits; bits &= bits - 1, ++n) {
        const std::uint32_t b = targets[std::size_t(std::countr_zero(bits))];
        sum += g.black_stalemated(b) ? LoopCost : eb[b];
    }
    return 1 + sum / n;
}

// Expected visits of each start from a uniformly random start: d = mu + P^T d.
template <class Tables>
std::vector<double> occupancy(const Tables& t, const std::function<int(std::uint32_t)>& choose,
                              Defender defender) {
    const auto& g = t.graph();
    const std::uint32_t nw = g.white_count();
    std::vector<double> d(nw, 1.0 / nw), next(nw);
    for (int sweep = 0; sweep < 300; ++sweep) {
        std::fill(next.begin(), next.end(), 1.0 / nw);
        for (std::uint32_t w = 0; w < nw; ++w) {
            const auto targets = t.white_targets(w);
            const std::uint64_t bits = t.moves(w, choose(w));
            const double share = d[w] / std::popcount(bits);
            for (std::uint64_t m = bits; m; m &= m - 1) {
                const std::uint32_t b = targets[std::size_t(std::countr_zero(m))];
                const auto replies =
                    defender == Defender::Random ? t.replies(b) : t.best_replies(b);
                if (g.black_mated(b) || g.black_stalemated(b) || replies.empty()) continue;
                for (std::uint32_t w2 : replies)
                    if (w2 != NoId) next[w2] += share / double(replies.size());
            }
        }
        double change = 0;
        for (std::uint32_t w = 0; w < nw; ++w) change = std::max(change, std::abs(next[w] - d[w]));
        d.swap(next);
        if (change < 1e-12) break;
    }
    return d;
}

}  // namespace chain

}  // namespace rookie::krk
