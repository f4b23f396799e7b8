#pragma once
// Move policies: how white chooses a move, as a probability distribution over legal moves.
// A strategy that picks at random among several moves is a distribution, not a sample, so
// the exact evaluator can weigh every branch.

#include <array>
#include <cstddef>
#include <functional>
#include <random>

#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie {

struct WeightedMove {
    Move move;
    double weight = 0;
};

/// Moves with positive weights; weights are relative (the evaluator normalises them).
class MoveDistribution {
  public:
    void add(Move m, double weight = 1.0) { moves_[size_++] = {m, weight}; }
    void clear() { size_ = 0; }
    [[nodiscard]] std::size_t size() const { return size_; }
    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] const WeightedMove* begin() const { return moves_.data(); }
    [[nodiscard]] const WeightedMove* end() const { return moves_.data() + size_; }
    [[nodiscard]] double total_weight() const;

    /// Draws one move with probability proportional to its weight.
    [[nodiscard]] Move sample(std::mt19937_64& rng) const;

  private:
    std::array<WeightedMove, MoveList::Capacity> moves_{};
    std::size_t size_ = 0;
};

/// Fills `out` for a legal white-to-move KRK position (rook on the board).
using MovePolicy = std::function<void(const Position& p, MoveDistribution& out)>;

}  // namespace rookie
