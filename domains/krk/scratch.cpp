#include "domains/krk/scratch.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "board/movegen.hpp"
#include "board/rules.hpp"
#include "relations/pool.hpp"
#include "rl/fingerprint.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie::krk {

namespace {

constexpr std::uint32_t NoStart = 0xFFFFFFFF;
constexpr std::uint32_t UnknownLeaf = 0xFFFFFFFE;

// A side of a candidate split: its afterstates' count, and the sum and squares of their targets.
struct SplitSide {
    double n = 0, sum = 0, squares = 0;
    void add(double y) {
        ++n;
        sum += y;
        squares += y * y;
    }
    [[nodiscard]] double mean() const { return sum / n; }
    [[nodiscard]] double mean_variance() const {
        const double m = mean();
        return std::max(0.0, squares / n - m * m) / (n - 1);
    }
};

}  // namespace

std::string PoolTree::describe(Key leaf) const {
    std::string out;
    for (int d = depth(leaf) - 1; d >= 0; --d) {
        const Key node = leaf >> (d + 1);
        const auto it = split_.find(node);
        if (it == split_.end()) continue;
        if (!out.empty()) out += " & ";
        if (!(leaf >> d & 1)) out += "!";
        out += predicate_pool()[std::size_t(it->second)].name();
    }
    return out.empty() ? "any" : out;
}

template <class P>
ScratchLearner<P>::ScratchLearner(const Graph& graph, std::span<const std::uint64_t> black_pool,
                                  ScratchSettings settings, std::uint64_t seed)
    : graph_(graph), pool_(black_pool), set_(settings), rng_(seed) {
    leaves_.push_back({.key = 0});  // black mated
    leaves_.push_back({.key = 0});  // black stalemated
    leaves_.push_back({.key = 1});  // the root
    v_ = {0, ScratchDrawMoves, 0};
    index_[1] = 2;
    b_leaf_.assign(graph.black_count(), UnknownLeaf);
}

template <class P>
std::uint32_t ScratchLearner<P>::leaf_of(std::uint32_t b) const {
    std::uint32_t& cached = b_leaf_[b];
    if (cached != UnknownLeaf) return cached;
    if (graph_.black_mated(b)) return cached = MateLeaf;
    if (graph_.black_stalemated(b)) return cached = StalemateLeaf;
    return cached = index_.at(tree_.leaf(pool_[b]));
}

template <class P>
std::span<const std::uint32_t> ScratchLearner<P>::targets_of(std::uint32_t w) const {
    if constexpr (requires { graph_.white_targets(w); }) {
        return graph_.white_targets(w);
    } else {
        auto [it, fresh] = targets_.try_emplace(w);
        if (fresh)
            for (const Move m : legal_moves(graph_.white_position(w)))
                it->second.push_back(graph_.target(w, m));
        return it->second;
    }
}

template <class P>
std::uint32_t ScratchLearner<P>::slot(std::uint32_t w) const {
    const auto [it, fresh] = slot_of_.try_emplace(w, std::uint32_t(slot_start_.size()));
    if (fresh) {
        slot_start_.push_back(w);
        slot_offers_.emplace_back();
        fill_offers(it->second);
    }
    return it->second;
}

template <class P>
void ScratchLearner<P>::fill_offers(std::uint32_t s) const {
    std::vector<std::uint32_t>& out = slot_offers_[s];
    out.clear();
    for (const std::uint32_t b : targets_of(slot_start_[s])) {
        const std::uint32_t l = leaf_of(b);
        if (std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
    }
}

template <class P>
double ScratchLearner<P>::best_offer(std::uint32_t s, const std::vector<double>& v) const {
    double best = ScratchDrawMoves;
    for (const std::uint32_t l : slot_offers_[s]) best = std::min(best, v[l]);
    return best;
}

template <class P>
void ScratchLearner<P>::record(std::uint32_t b, std::uint32_t next) {
    record_.push_back({b, next});
    Leaf& l = leaves_[leaf_of(b)];
    ++l.n;
    if (next == NoStart) {
        ++l.captures;
        return;
    }
    const std::uint32_t k = slot(next);
    const auto [it, fresh] = l.at.try_emplace(k, std::uint32_t(l.next.size()));
    if (fresh)
        l.next.emplace_back(k, 1);
    else
        ++l.next[it->second].second;
}

template <class P>
void ScratchLearner<P>::play_game() {
    std::uint32_t w = graph_.id(BoardTypes<P>::random_start(rng_, graph_.size()));
    std::vector<std::uint32_t> moves;
    // The fifty-move rule: no mate by white's 50th move is a draw.
    for (int played = 0; played < FiftyMoveLimit; ++played) {
        const auto& offered = slot_offers_[slot(w)];
        std::uint32_t chosen = offered.front();
        if (std::uniform_real_distribution<double>(0, 1)(rng_) < set_.epsilon) {
            chosen =
                offered[std::uniform_int_distribution<std::size_t>(0, offered.size() - 1)(rng_)];
        } else {
            for (const std::uint32_t l : offered)
                if (v_[l] < v_[chosen]) chosen = l;
        }
        moves.clear();
        for (const std::uint32_t b : targets_of(w))
            if (leaf_of(b) == chosen) moves.push_back(b);
        const std::uint32_t b =
            moves[std::uniform_int_distribution<std::size_t>(0, moves.size() - 1)(rng_)];
        if (chosen == MateLeaf || chosen == StalemateLeaf) return;
        const auto replies = graph_.black_targets(b);
        const auto k = std::size_t(
            std::uniform_int_distribution<int>(0, graph_.black_move_count(b) - 1)(rng_));
        if (k >= replies.size()) {  // the rook taken
            record(b, NoStart);
            return;
        }
        record(b, replies[k]);
        w = replies[k];
    }
}

template <class P>
double ScratchLearner<P>::sweep(std::vector<double>& v) const {
    double change = 0;
    for (std::size_t i = 2; i < leaves_.size(); ++i) {
        const Leaf& l = leaves_[i];
        if (!l.n) continue;
        double sum = double(l.captures) * ScratchDrawMoves;
        for (const auto& [w, c] : l.next) sum += double(c) * (1 + best_offer(w, v));
        const double updated = std::min(ScratchDrawMoves, sum / double(l.n));
        change = std::max(change, std::abs(updated - v[i]));
        v[i] = updated;
    }
    return change;
}

template <class P>
void ScratchLearner<P>::converge(std::vector<double>& v) const {
    for (int k = 0; k < 1000 && sweep(v) > 1e-9; ++k) {
    }
}

template <class P>
void ScratchLearner<P>::play_until(long games) {
    while (games_ < games) {
        if (games_ % set_.block == 0 && games_ > grown_) {  // a round of splits
            grow();
            grown_ = games_;
        }
        play_game();
        ++games_;
        if (games_ % set_.sweep_every == 0) sweep(v_);
    }
}

template <class P>
typename ScratchLearner<P>::Candidate ScratchLearner<P>::best_split(
    std::uint32_t leaf, const std::vector<std::size_t>& records,
    const std::vector<double>& y) const {
    Candidate best{0, leaf, -1};
    if (PoolTree::depth(leaves_[leaf].key) >= PoolTree::MaxDepth) return best;
    // The side where each predicate holds, summed over its set bits; the other is the rest.
    constexpr std::size_t PoolSize = 64;
    std::array<SplitSide, PoolSize> holds{};
    SplitSide all;
    for (const std::size_t i : records) {
        all.add(y[i]);
        for (std::uint64_t m = pool_[record_[i].b]; m; m &= m - 1)
            holds[std::size_t(std::countr_zero(m))].add(y[i]);
    }
    for (std::size_t c = 0; c < predicate_pool().size(); ++c) {
        const std::array<SplitSide, 2> side{
            SplitSide{all.n - holds[c].n, all.sum - holds[c].sum, all.squares - holds[c].squares},
            holds[c]};
        if (side[0].n < set_.min_samples || side[1].n < set_.min_samples) continue;
        const double d = side[0].mean() - side[1].mean();
        if (std::abs(d) <=
            set_.significance * std::sqrt(side[0].mean_variance() + side[1].mean_variance()))
            continue;
        const double gain = side[0].n * side[1].n / (side[0].n + side[1].n) * d * d;
        if (gain > best.gain) best = {gain, leaf, int(c)};
    }
    return best;
}

template <class P>
void ScratchLearner<P>::grow() {
    converge(v_);
    // Each record's target, grouped by leaf.
    std::unordered_map<std::uint32_t, std::vector<std::size_t>> by_leaf;
    std::vector<double> y(record_.size());
    for (std::size_t i = 0; i < record_.size(); ++i) {
        const Record& r = record_[i];
        y[i] = r.next == NoStart ? ScratchDrawMoves : 1 + best_offer(slot(r.next), v_);
        by_leaf[leaf_of(r.b)].push_back(i);
    }
    // The largest gain first; a leaf split, its halves are candidates in the same round.
    const auto smaller = [&](const Candidate& a, const Candidate& b) {
        return a.gain != b.gain ? a.gain < b.gain : leaves_[a.leaf].key > leaves_[b.leaf].key;
    };
    std::vector<Candidate> heap;
    const auto consider = [&](std::uint32_t leaf) {
        const Candidate c = best_split(leaf, by_leaf[leaf], y);
        if (c.predicate < 0) return;
        heap.push_back(c);
        std::push_heap(heap.begin(), heap.end(), smaller);
    };
    for (const auto& [leaf, records] : by_leaf) consider(leaf);
    int made = 0;
    for (; made < set_.max_splits && !heap.empty(); ++made) {
        std::pop_heap(heap.begin(), heap.end(), smaller);
        const Candidate c = heap.back();
        heap.pop_back();
        const PoolTree::Key k = leaves_[c.leaf].key;
        tree_.split(k, c.predicate);
        index_.erase(k);
        std::array<std::uint32_t, 2> half{};
        for (int h = 0; h < 2; ++h) {
            half[std::size_t(h)] = std::uint32_t(leaves_.size());
            index_[2 * k + PoolTree::Key(h)] = half[std::size_t(h)];
            leaves_.push_back({.key = 2 * k + PoolTree::Key(h)});
            v_.push_back(v_[c.leaf]);
        }
        leaves_[c.leaf] = {};  // an inner node now: unused
        for (const std::size_t i : by_leaf[c.leaf])
            by_leaf[half[pool_[record_[i].b] >> c.predicate & 1]].push_back(i);
        by_leaf.erase(c.leaf);
        consider(half[0]);
        consider(half[1]);
    }
    if (made) rebuild();
}

template <class P>
void ScratchLearner<P>::rebuild() {
    std::fill(b_leaf_.begin(), b_leaf_.end(), UnknownLeaf);
    for (std::uint32_t k = 0; k < slot_start_.size(); ++k) fill_offers(k);
    for (Leaf& l : leaves_) {
        l.n = l.captures = 0;
        l.next.clear();
        l.at.clear();
    }
    std::vector<Record> all;
    all.swap(record_);
    record_.reserve(all.size());
    for (const Record& r : all) record(r.b, r.next);
    converge(v_);
}

template <class P>
long ScratchLearner<P>::leaves_reached() const {
    long n = 0;
    for (const Leaf& l : leaves_) n += l.n > 0;
    return n;
}

template <class P>
ScratchPolicy ScratchLearner<P>::policy() const {
    // Converged on a copy: the run goes on from the values it plays on, checkpoints or not.
    std::vector<double> v = v_;
    converge(v);
    ScratchPolicy out{.tree = tree_};
    for (std::size_t i = 0; i < leaves_.size(); ++i)
        if (leaves_[i].key) out.value[leaves_[i].key] = v[i];
    return out;
}

MovePolicy scratch_move_policy(const PositionGraph& g, std::span<const std::uint64_t> pool,
                               const ScratchPolicy& learned) {
    return [&g, pool, &learned](const Position& p, MoveDistribution& out) {
        thread_local std::vector<int> chosen;
        const std::uint32_t w = g.id(p);
        learned.greedy(g, pool, g.white_targets(w), chosen);
        const auto moves = g.white_moves(w);
        for (const int k : chosen) out.add(moves[std::size_t(k)]);
    };
}

SizedMovePolicy scratch_move_policy(const sized::SizedGraph& g, std::span<const std::uint64_t> pool,
                                    const ScratchPolicy& learned) {
    return [&g, pool, &learned](const sized::Position& p, SizedMoveDistribution& out) {
        thread_local std::vector<int> chosen;
        thread_local std::vector<std::uint32_t> targets;
        const std::uint32_t w = g.id(p);
        const auto legal = sized::legal_moves(p);
        targets.clear();
        for (const auto m : legal) targets.push_back(g.target(w, m));
        learned.greedy(g, pool, targets, chosen);
        for (const int k : chosen) out.add(legal[std::size_t(k)]);
    };
}

std::string pool_fingerprint() {
    std::vector<std::string> texts;
    for (const PoolPredicate& c : predicate_pool()) {
        texts.push_back(c.name());
        texts.push_back(c.meaning());
    }
    return learn::fingerprint(std::vector<std::string_view>(texts.begin(), texts.end()));
}

template <class Graph>
std::vector<std::uint64_t> black_pool_masks(const Graph& graph) {
    std::vector<std::uint64_t> out(graph.black_count());
    const auto& pool = predicate_pool();
    for (std::uint32_t b = 0; b < out.size(); ++b) {
        const auto p = graph.black_position(b);
        std::uint64_t mask = 0;
        for (std::size_t c = 0; c < pool.size(); ++c)
            if (holds(pool[c], p)) mask |= std::uint64_t{1} << c;
        out[b] = mask;
    }
    return out;
}

template class ScratchLearner<Position>;
template class ScratchLearner<sized::Position>;
template std::vector<std::uint64_t> black_pool_masks(const PositionGraph&);
template std::vector<std::uint64_t> black_pool_masks(const sized::SizedGraph&);

}  // namespace rookie::krk
