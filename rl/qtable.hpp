#pragma once
// A sparse Q-table over (r-state, r-action) pairs, with visit counts.
//
// R-states are sparse (a KRK r-state is a 26-bit set, of which about a thousand occur), r-actions
// dense (at most 64 per domain): each r-state that has been touched gets one row of 64 entries,
// found through a hash map, so a greedy choice costs one lookup.

#include <array>
#include <bit>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

#include "rl/domain.hpp"

namespace rookie::learn {

inline constexpr int MaxActions = 64;

struct QEntry {
    double q = 0;
    std::uint64_t visits = 0;
    bool operator==(const QEntry&) const = default;
};

/// A priority order over the actions: ties between equal Q-values, and the choice where a
/// policy knows nothing, go to the action that comes first. The identity order is the
/// domain's own (for KRK the hand-made strategy's, whose order the r-action ids follow).
class ActionOrder {
  public:
    ActionOrder() {
        for (int a = 0; a < MaxActions; ++a) rank_[std::size_t(a)] = std::uint8_t(a);
    }
    /// `first` lists actions first to last; the actions it leaves out follow in id order.
    explicit ActionOrder(const std::vector<int>& first);
    [[nodiscard]] int rank(int a) const { return rank_[std::size_t(a)]; }
    /// The first action of `mask` in this order (-1 when the mask is empty).
    [[nodiscard]] int first(ActionMask mask) const;
    [[nodiscard]] bool identity() const;
    /// The actions 0..n-1 in order.
    [[nodiscard]] std::vector<int> sequence(int n) const;
    bool operator==(const ActionOrder&) const = default;

  private:
    std::array<std::uint8_t, MaxActions> rank_{};
};

class QTable {
  public:
    explicit QTable(double initial = 0, ActionOrder order = {})
        : initial_(initial), order_(order) {}

    /// Q(s, a), the initial value for a pair never touched.
    [[nodiscard]] double value(RStateKey s, int a) const { return entry(s, a).q; }
    [[nodiscard]] QEntry entry(RStateKey s, int a) const;
    /// The pair's entry, created with the initial value if needed.
    QEntry& at(RStateKey s, int a);
    /// Counts a visit of (s, a): the pair's count, and the r-state as visited.
    void visit(RStateKey s, int a) { ++at(s, a).visits; }

    /// The greedy action among the applicable ones: the largest Q, ties to the first in the
    /// table's order (so an untouched r-state chooses the first applicable action).
    [[nodiscard]] int greedy(RStateKey s, ActionMask applicable) const;
    /// The greedy action among the applicable pairs that were ever visited; the lowest
    /// applicable action in order when none was (how a learned policy acts where it has no
    /// experience: an untouched pair's initial Q says nothing about it).
    [[nodiscard]] int greedy_known(RStateKey s, ActionMask applicable) const;
    /// The largest Q over the applicable actions (0 when none is applicable).
    [[nodiscard]] double best_value(RStateKey s, ActionMask applicable) const;

    /// Was r-state s ever visited?
    [[nodiscard]] bool seen(RStateKey s) const;
    /// Touched pairs, and r-states with a touched pair.
    [[nodiscard]] std::size_t pairs() const;
    [[nodiscard]] std::size_t rstates() const { return rows_.size(); }
    [[nodiscard]] double initial() const { return initial_; }
    [[nodiscard]] const ActionOrder& order() const { return order_; }

    /// All touched pairs in key order (deterministic, for storage and comparison).
    [[nodiscard]] std::map<std::pair<RStateKey, int>, QEntry> sorted() const;
    void set(RStateKey s, int a, QEntry e) { at(s, a) = e; }

    bool operator==(const QTable& other) const { return sorted() == other.sorted(); }

  private:
    struct Row {
        std::array<QEntry, MaxActions> e;
        ActionMask touched = 0;
        bool visited = false;
    };
    const Row* find(RStateKey s) const {
        const auto it = index_.find(s);
        return it == index_.end() ? nullptr : &rows_[it->second];
    }
    double initial_;
    ActionOrder order_;
    std::unordered_map<RStateKey, std::uint32_t> index_;
    std::vector<Row> rows_;
};

}  // namespace rookie::learn
