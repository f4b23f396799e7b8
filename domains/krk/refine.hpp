#pragma once
// A refinement of the r-space (issue 27): r-states split by predicates of the candidate pool
// (relations/pool.hpp), a binary tree under each r-state whose leaves are the refined states
// a learner learns over. The splits come from played games (experiments/rspace_refine.hpp
// says how); this class only holds them and answers which state a start is in.
//
// Keys: a node is (path << RelationCount) | S, S the hand-made r-state and path the node's
// place in S's tree, 1 at the root, 2p and 2p + 1 the halves of node p where the predicate
// fails and holds. An r-state never split is its root: a key apart from the plain r-states'.

#include <bit>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "ractions/ractions.hpp"
#include "rl/domain.hpp"

namespace rookie::krk {

class Refinement {
  public:
    /// The leaf a start of r-state s, with the pool's predicates `pool` (bits), belongs to.
    [[nodiscard]] learn::RStateKey key(RState s, std::uint64_t pool) const {
        learn::RStateKey path = 1;
        for (auto it = split_.find(node(s, path)); it != split_.end();
             it = split_.find(node(s, path)))
            path = 2 * path + (pool >> it->second & 1);
        return node(s, path);
    }
    /// Splits a leaf by pool predicate c; its halves become leaves.
    void split(learn::RStateKey leaf, int c) { split_[leaf] = c; }
    [[nodiscard]] std::size_t splits() const { return split_.size(); }
    [[nodiscard]] const std::unordered_map<learn::RStateKey, int>& nodes() const { return split_; }
    /// The hand-made r-state of a key.
    [[nodiscard]] static RState rstate_of(learn::RStateKey key) {
        return RState(key & ((learn::RStateKey{1} << RelationCount) - 1));
    }
    /// How deep a key lies in its r-state's tree (0 at the root).
    [[nodiscard]] static int depth_of(learn::RStateKey key) {
        return int(std::bit_width(key >> RelationCount)) - 1;
    }

  private:
    [[nodiscard]] static learn::RStateKey node(RState s, learn::RStateKey path) {
        return path << RelationCount | s;
    }
    std::unordered_map<learn::RStateKey, int> split_;  // node -> the pool predicate it splits by
};

}  // namespace rookie::krk
