#pragma once
// A KRK representation learned from scratch (issue 27, points 4 and 5): no hand-made relation,
// r-action or order, only the candidate pool (relations/pool.hpp) and the rules of the game.
//
// The r-actions are the paper's post-conditions, learned: white's move is described by what
// holds after it. A tree over the pool's predicates (PoolTree) sorts every afterstate (the
// position after white's move, black to move) into a leaf; the r-actions offered in a position
// are the leaves its moves lead to, and playing one plays one of its moves at random, as the
// hand-made r-actions are played. Two leaves come from the rules, not from the tree: black
// mated (worth 0 more white moves) and black stalemated (a draw).
//
// The learner (ScratchLearner) knows each leaf's value, the white moves still to come after it,
// as a certainty-equivalence model of its own games: every afterstate it reached, and what
// black's reply led to (the rook taken, or the next start), recorded; a leaf's value is the
// mean over its recorded afterstates of DrawMoves after the rook is taken and otherwise
// 1 + the least value among the leaves the next start offers, capped at DrawMoves (a loop
// counts as a draw), by value iteration. It plays epsilon-greedily on those values (the root
// starts at 0, which optimism explores; a split's halves start at their parent's value, and keep
// it while no afterstate of theirs is recorded). Every `block` games it grows the tree: for
// each leaf, the pool predicate that best splits its recorded afterstates' targets (the largest
// reduction of their squared error, each side at least `min_samples` afterstates and the two
// sides' means `significance` standard errors apart, Welch), the `max_splits` largest
// reductions a round; then it rebuilds the leaves' records and iterates the values anew.
//
// Only played games enter; the tablebase is not read (the exact evaluator judges the greedy
// policy afterwards). The pool's predicates are symmetric, so the greedy policy is too
// (PolicySymmetry::Symmetric). On every board: one template over the position type.

#include <bit>
#include <cstdint>
#include <map>
#include <random>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tablebase/board_types.hpp"
#include "tablebase/policy.hpp"

namespace rookie::krk {

/// A binary tree over the pool's predicates. Keys: 1 the root; 2k and 2k + 1 the halves of
/// node k where its predicate fails and holds.
class PoolTree {
  public:
    using Key = std::uint64_t;
    static constexpr int MaxDepth = 40;

    /// The leaf of an afterstate whose pool predicates are `pool` (bit c: predicate_pool()[c]).
    [[nodiscard]] Key leaf(std::uint64_t pool) const {
        Key k = 1;
        for (auto it = split_.find(k); it != split_.end(); it = split_.find(k))
            k = 2 * k + (pool >> it->second & 1);
        return k;
    }
    void split(Key leaf, int predicate) { split_[leaf] = predicate; }
    [[nodiscard]] std::size_t splits() const { return split_.size(); }
    [[nodiscard]] const std::map<Key, int>& nodes() const { return split_; }
    [[nodiscard]] static int depth(Key k) { return int(std::bit_width(k)) - 1; }
    /// The conditions on the path to a leaf, e.g. "d_wr_bk_le_1 & !d_wk_wr_le_1" ("any" at
    /// the root).
    [[nodiscard]] std::string describe(Key leaf) const;

  private:
    std::map<Key, int> split_;  // node -> the pool predicate it splits by
};

/// What a scratch learner learned, playable on any board: the tree and its leaves' values.
/// Greedy: among a start's moves, those into the leaf of least value; ties to the least key
/// (black mated first, then stalemated, then the tree's leaves), a rule that commutes with
/// the board's symmetries.
struct ScratchPolicy {
    PoolTree tree;
    std::unordered_map<PoolTree::Key, double> value;  // per leaf (one not in it: 0)

    /// `mated`, `stalemated`, `pool`: of each target (black position) in turn. Read-only, so
    /// the exact evaluator may ask from several threads.
    template <class Graph>
    void greedy(const Graph& graph, std::span<const std::uint64_t> pool,
                std::span<const std::uint32_t> targets, std::vector<int>& chosen) const;
};

struct ScratchSettings {
    double epsilon = 0.1;
    long block = 500;      // games between two rounds of splits
    int max_splits = 50;   // splits a round at most
    int min_samples = 30;  // recorded afterstates on each side of a split at least
    double significance = 3;
    int sweep_every = 10;  // games between two sweeps of value iteration while playing
};

inline constexpr double ScratchDrawMoves = 50;  // a draw counts as the fifty-move rule's moves

template <class P>
class ScratchLearner {
  public:
    using Graph = typename BoardTypes<P>::Graph;
    using Move = typename BoardTypes<P>::Move;
    static constexpr std::uint32_t MateLeaf = 0, StalemateLeaf = 1;  // leaf indices

    /// `black_pool`: the pool's predicates of every black position of the graph, as bits.
    ScratchLearner(const Graph& graph, std::span<const std::uint64_t> black_pool,
                   ScratchSettings settings, std::uint64_t seed);

    /// Plays games until `games` have been played in all, growing the tree every block.
    void play_until(long games);
    [[nodiscard]] long games() const { return games_; }
    [[nodiscard]] const PoolTree& tree() const { return tree_; }
    /// Leaves reached at least once (the rules' two included when reached).
    [[nodiscard]] long leaves_reached() const;
    [[nodiscard]] long transitions() const { return long(record_.size()); }

    /// The greedy policy on its values now.
    [[nodiscard]] ScratchPolicy policy() const;

  private:
    struct Leaf {
        PoolTree::Key key = 0;  // 0: the rules' two, or an inner node
        long n = 0, captures = 0;
        std::vector<std::pair<std::uint32_t, std::uint32_t>> next;  // (start's slot, times)
        std::unordered_map<std::uint32_t, std::uint32_t> at;        // slot -> its place in next
    };
    struct Record {
        std::uint32_t b, next;  // next: the start black's reply led to, NoId: the rook taken
    };
    struct Candidate {
        double gain;
        std::uint32_t leaf;
        int predicate;  // -1: none
    };
    Candidate best_split(std::uint32_t leaf, const std::vector<std::size_t>& records,
                         const std::vector<double>& y) const;
    std::uint32_t leaf_of(std::uint32_t b) const;  // cached until the tree grows
    // A start reached is a slot: its offered leaves, kept until the tree grows.
    std::uint32_t slot(std::uint32_t w) const;
    void fill_offers(std::uint32_t slot) const;
    std::span<const std::uint32_t> targets_of(std::uint32_t w) const;
    double best_offer(std::uint32_t slot, const std::vector<double>& v) const;
    void play_game();
    void record(std::uint32_t b, std::uint32_t next);
    double sweep(std::vector<double>& v) const;  // one of value iteration; the largest change
    void converge(std::vector<double>& v) const;
    void grow();
    void rebuild();

    const Graph& graph_;
    std::span<const std::uint64_t> pool_;
    ScratchSettings set_;
    std::mt19937_64 rng_;
    PoolTree tree_;
    std::vector<Leaf> leaves_;
    std::vector<double> v_;  // per leaf: the values it plays on
    std::unordered_map<PoolTree::Key, std::uint32_t> index_;
    std::vector<Record> record_;
    long games_ = 0, grown_ = 0;
    // Caches, cleared when the tree grows.
    mutable std::vector<std::uint32_t> b_leaf_;
    mutable std::unordered_map<std::uint32_t, std::uint32_t> slot_of_;
    mutable std::vector<std::uint32_t> slot_start_;
    mutable std::vector<std::vector<std::uint32_t>> slot_offers_;
    mutable std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> targets_;
};

template <class Graph>
void ScratchPolicy::greedy(const Graph& graph, std::span<const std::uint64_t> pool,
                           std::span<const std::uint32_t> targets, std::vector<int>& chosen) const {
    chosen.clear();
    double best = 0;
    PoolTree::Key best_key = 0;
    for (std::size_t k = 0; k < targets.size(); ++k) {
        const std::uint32_t b = targets[k];
        double v = 0;
        PoolTree::Key key = 0;  // black mated: 0 moves more
        if (graph.black_stalemated(b)) {
            v = ScratchDrawMoves;
            key = 1;
        } else if (!graph.black_mated(b)) {
            key = tree.leaf(pool[b]) + 1;
            const auto it = value.find(key - 1);
            v = it == value.end() ? 0 : it->second;
        }
        if (chosen.empty() || v < best || (v == best && key < best_key)) {
            chosen.assign(1, int(k));
            best = v;
            best_key = key;
        } else if (v == best && key == best_key) {
            chosen.push_back(int(k));
        }
    }
}

/// The greedy policy as a move policy on a board, for the exact evaluator and for play. It
/// keeps references to its arguments, which must outlive it.
[[nodiscard]] MovePolicy scratch_move_policy(const PositionGraph& graph,
                                             std::span<const std::uint64_t> black_pool,
                                             const ScratchPolicy& policy);
[[nodiscard]] SizedMovePolicy scratch_move_policy(const sized::SizedGraph& graph,
                                                  std::span<const std::uint64_t> black_pool,
                                                  const ScratchPolicy& policy);

/// The candidate pool's fingerprint (each predicate's name and meaning, in order): a stored
/// representation whose fingerprint differs was learned over another pool.
[[nodiscard]] std::string pool_fingerprint();

/// The pool's predicates of every black position of a graph, as bits.
template <class Graph>
[[nodiscard]] std::vector<std::uint64_t> black_pool_masks(const Graph& graph);

extern template class ScratchLearner<Position>;
extern template class ScratchLearner<sized::Position>;

}  // namespace rookie::krk
