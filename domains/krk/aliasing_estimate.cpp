#include "domains/krk/aliasing_estimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "relations/pool.hpp"

namespace rookie::krk {

namespace {

// What the moves with one r-action in one r-state led to.
struct Outcomes {
    long n = 0, draws = 0;  // mates are the rest of n not in next or draws
    std::unordered_map<learn::RStateKey, long> next;
};

// A value of the model; an r-state never left by a recorded move (a game cut short there)
// counts as a draw.
double value_of(const std::unordered_map<learn::RStateKey, double>& v, learn::RStateKey s) {
    const auto it = v.find(s);
    return it != v.end() ? it->second : DrawMoves;
}

// Step 1: the r-space's values in white moves, by value iteration over the recorded model.
std::unordered_map<learn::RStateKey, double> model_values(const PlayedGames& g, const Keys& key) {
    std::unordered_map<learn::RStateKey, std::array<Outcomes, RActionCount>> model;
    for (const PlayedMove& m : g.moves) {
        Outcomes& o = model[key(m.w)][m.raction];
        ++o.n;
        if (m.end == PlayedMove::End::Draw) ++o.draws;
        if (m.end == PlayedMove::End::None) ++o.next[key(m.next)];
    }
    std::unordered_map<learn::RStateKey, double> v;
    for (const auto& [s, _] : model) v[s] = 0;
    for (int sweep = 0; sweep < 1000; ++sweep) {
        double change = 0;
        for (const auto& [s, actions] : model) {
            double best = DrawMoves;  // a loop that never ends counts as a draw
            for (const Outcomes& o : actions) {
                if (!o.n) continue;
                double sum = double(o.draws) * DrawMoves;
                for (const auto& [s2, k] : o.next) sum += double(k) * value_of(v, s2);
                best = std::min(best, 1 + sum / double(o.n));
            }
            change = std::max(change, std::abs(best - v[s]));
            v[s] = best;
        }
        if (change < 1e-9) break;
    }
    return v;
}

// Per r-action, the moves and the sum of their targets.
struct Tally {
    std::array<long, RActionCount> n{};
    std::array<double, RActionCount> sum{}, squares{};
    long total = 0;
    void add(int a, double y) {
        ++n[std::size_t(a)];
        sum[std::size_t(a)] += y;
        squares[std::size_t(a)] += y * y;
        ++total;
    }
    [[nodiscard]] double mean(int a) const {
        return sum[std::size_t(a)] / double(n[std::size_t(a)]);
    }
    // The variance of a's mean (the sample variance over n).
    [[nodiscard]] double mean_variance(int a) const {
        const double k = double(n[std::size_t(a)]), m = mean(a);
        return std::max(0.0, squares[std::size_t(a)] / k - m * m) * k / (k - 1) / k;
    }
    // Whether b's mean is below a's by more than Significance standard errors (Welch).
    [[nodiscard]] bool clearly_better(int b, int a) const {
        const double se = std::sqrt(mean_variance(a) + mean_variance(b));
        return mean(a) - mean(b) > Significance * se;
    }
    // The r-action with the least mean among those with MinSamples moves; -1 for none.
    [[nodiscard]] int best() const {
        int out = -1;
        for (int a = 0; a < RActionCount; ++a)
            if (n[std::size_t(a)] >= MinSamples && (out < 0 || mean(a) < mean(out))) out = a;
        return out;
    }
};

// Step 3 for one r-state: its moves' targets and pool masks.
EstimatedAliasing split_gain(learn::RStateKey s, const std::vector<std::size_t>& moves,
                             const std::vector<double>& y, const std::vector<std::uint64_t>& masks,
                             const PlayedGames& g) {
    EstimatedAliasing out{.rstate = s, .moves = long(moves.size())};
    Tally all;
    for (std::size_t i : moves) all.add(g.moves[i].raction, y[i]);
    out.best_single = all.best();
    if (out.best_single < 0) {  // too few moves of any one r-action: the most played
        out.best_single = int(std::max_element(all.n.begin(), all.n.end()) - all.n.begin());
        return out;
    }
    const int a = out.best_single;
    double best_gain = 0;
    for (std::size_t c = 0; c < predicate_pool().size(); ++c) {
        std::array<Tally, 2> side;
        for (std::size_t i : moves) side[masks[i] >> c & 1].add(g.moves[i].raction, y[i]);
        double gain = 0;
        int needed = -1;
        for (const Tally& t : side) {
            const int b = t.best();
            if (b < 0 || t.n[std::size_t(a)] < MinSamples || b == a || !t.clearly_better(b, a))
                continue;
            gain += double(t.total) * (t.mean(a) - t.mean(b));
            needed = b;
        }
        if (gain > best_gain + 1e-12) {
            best_gain = gain;
            out.split = int(c);
            out.needed = needed;
        }
    }
    out.aliasing = best_gain / double(std::max(1L, g.games));
    return out;
}

}  // namespace

AliasingEstimate estimate_splits(const PlayedGames& g, const Keys& key, const PoolMasks& pool) {
    AliasingEstimate out{.games = g.games, .moves = long(g.moves.size())};
    const auto v = model_values(g, key);
    // Step 2: the targets, and the pool's predicates of each move's start as bits.
    std::vector<double> y(g.moves.size());
    std::vector<std::uint64_t> masks(g.moves.size());
    std::unordered_map<learn::RStateKey, std::vector<std::size_t>> by_state;
    for (std::size_t i = 0; i < g.moves.size(); ++i) {
        const PlayedMove& m = g.moves[i];
        y[i] = m.end == PlayedMove::End::Mate   ? 1
               : m.end == PlayedMove::End::Draw ? DrawMoves
                                                : 1 + value_of(v, key(m.next));
        masks[i] = pool(m.w);
        by_state[key(m.w)].push_back(i);
    }
    for (const auto& [s, moves] : by_state) {
        out.rstates.push_back(split_gain(s, moves, y, masks, g));
        out.aliasing += out.rstates.back().aliasing;
    }
    std::sort(out.rstates.begin(), out.rstates.end(), [](const auto& a, const auto& b) {
        return a.aliasing != b.aliasing ? a.aliasing > b.aliasing : a.rstate < b.rstate;
    });
    return out;
}

template <class Tables>
std::uint64_t pool_mask(const Tables& t, std::uint32_t w) {
    static_assert(sizeof(std::uint64_t) * 8 >= 64, "the pool fits a 64-bit mask");
    const auto p = t.graph().white_position(w);
    std::uint64_t mask = 0;
    for (std::size_t c = 0; c < predicate_pool().size(); ++c)
        if (holds(predicate_pool()[c], p)) mask |= std::uint64_t{1} << c;
    return mask;
}

template <class Tables>
AliasingEstimate estimate_aliasing(const Tables& t, const PlayedGames& g) {
    return estimate_splits(
        g, [&](std::uint32_t w) { return learn::RStateKey(t.rstate(w)); },
        [&](std::uint32_t w) { return pool_mask(t, w); });
}

template std::uint64_t pool_mask(const KrkTables&, std::uint32_t);
template std::uint64_t pool_mask(const SizedKrkTables&, std::uint32_t);
template AliasingEstimate estimate_aliasing(const KrkTables&, const PlayedGames&);
template AliasingEstimate estimate_aliasing(const SizedKrkTables&, const PlayedGames&);

}  // namespace rookie::krk
