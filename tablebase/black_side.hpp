#pragma once
// Black's side of a KRK game graph, the same on every board: for each black-to-move position
// (by id), the white-to-move positions its king steps lead to, its number of legal moves (the
// capture of the rook included), and whether it is mated, stalemated or can take the rook. A
// capture leaves the graph (K vs K is a draw): it is a flag, not an edge. PositionGraph (8x8)
// and sized::SizedGraph (n x n) both build on it.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rookie {

class BlackSide {
  public:
    /// Black-to-move positions, by id 0..black_count()-1.
    [[nodiscard]] std::uint32_t black_count() const {
        return static_cast<std::uint32_t>(black_moves_.size());
    }
    /// The white-to-move positions black's king steps lead to (rook captures excluded).
    [[nodiscard]] std::span<const std::uint32_t> black_targets(std::uint32_t b) const {
        return {black_to_.data() + black_begin_[b], black_begin_[b + 1] - black_begin_[b]};
    }
    /// Black's legal moves in b, the capture of the rook included.
    [[nodiscard]] int black_move_count(std::uint32_t b) const { return black_moves_[b]; }
    [[nodiscard]] bool black_can_take_rook(std::uint32_t b) const {
        return black_flags_[b] & CanTake;
    }
    [[nodiscard]] bool black_mated(std::uint32_t b) const { return black_flags_[b] & Mated; }
    [[nodiscard]] bool black_stalemated(std::uint32_t b) const {
        return black_flags_[b] & Stalemated;
    }

  protected:
    /// Room for `positions` black positions. A king has at most 8 steps: reserving them costs
    /// address space, not memory, and spares the copies of a growing array (400 MB on 16x16).
    void reserve_black(std::size_t positions) {
        black_to_.reserve(positions * 8);
        black_begin_.reserve(positions + 1);
        black_moves_.reserve(positions);
        black_flags_.reserve(positions);
    }

    /// Adds the next black position, p: its moves, each king step's target by `id`.
    template <class P, class Id>
    void add_black(const P& p, const Id& id) {
        const auto moves = legal_moves(p);
        std::uint8_t flags = 0;
        for (const auto m : moves) {
            if (m.to() == p.white_rook)
                flags |= CanTake;
            else
                black_to_.push_back(id(make_move(p, m)));
        }
        if (moves.empty()) flags |= in_check(p) ? Mated : Stalemated;
        black_moves_.push_back(static_cast<std::uint8_t>(moves.size()));
        black_flags_.push_back(flags);
        black_begin_.push_back(static_cast<std::uint32_t>(black_to_.size()));
    }

  private:
    enum : std::uint8_t { Mated = 1, Stalemated = 2, CanTake = 4 };
    std::vector<std::uint32_t> black_begin_{0}, black_to_;
    std::vector<std::uint8_t> black_moves_, black_flags_;
};

}  // namespace rookie
