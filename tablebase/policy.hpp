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
#include "board/sized.hpp"

namespace rookie {

template <class M>
struct BasicWeightedMove {
    M move;
    double weight = 0;
};

/// Moves with positive weights; weights are relative (the evaluator normalises them).
template <class M, std::size_t Capacity>
class BasicMoveDistribution {
  public:
    void add(M m, double weight = 1.0) { moves_[size_++] = {m, weight}; }
    void clear() { size_ = 0; }
    [[nodiscard]] std::size_t size() const { return size_; }
    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] const BasicWeightedMove<M>* begin() const { return moves_.data(); }
    [[nodiscard]] const BasicWeightedMove<M>* end() const { return moves_.data() + size_; }
    [[nodiscard]] double total_weight() const {
        double t = 0;
        for (const auto& m : *this) t += m.weight;
        return t;
    }
    /// Draws one move with probability proportional to its weight.
    [[nodiscard]] M sample(std::mt19937_64& rng) const {
        double r = std::uniform_real_distribution<double>(0, total_weight())(rng);
        for (const auto& m : *this) {
            if (r < m.weight) return m.move;
            r -= m.weight;
        }
        return moves_[size_ - 1].move;
    }

  private:
    std::array<BasicWeightedMove<M>, Capacity> moves_{};
    std::size_t size_ = 0;
};

using WeightedMove = BasicWeightedMove<Move>;
using MoveDistribution = BasicMoveDistribution<Move, MoveList::Capacity>;

/// Fills `out` for a legal white-to-move KRK position (rook on the board).
using MovePolicy = std::function<void(const Position& p, MoveDistribution& out)>;

/// The same on the n x n board (board/sized.hpp).
using SizedMoveDistribution = BasicMoveDistribution<sized::Move, sized::MoveList::Capacity>;
using SizedMovePolicy = std::function<void(const sized::Position& p, SizedMoveDistribution& out)>;

}  // namespace rookie
