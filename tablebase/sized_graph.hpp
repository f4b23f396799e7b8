#pragma once
// The KRK game graph of an n x n board for the exact evaluator (evaluate.hpp): the interface of
// PositionGraph (graph.hpp) over sized positions. White's moves are not stored (14 million
// starts with some 30 moves each on 16 x 16): the evaluator asks target() for the moves a
// policy plays. Black's king steps are stored, as the sweeps read them.

#include <cstdint>
#include <span>
#include <vector>

#include "board/sized.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie::sized {

class SizedGraph {
  public:
    static constexpr std::uint32_t NoId = 0xFFFFFFFF;
    explicit SizedGraph(const SizedTablebase& tb);

    [[nodiscard]] int size() const { return tb_->size(); }
    [[nodiscard]] const SizedTablebase& tablebase() const { return *tb_; }
    [[nodiscard]] std::uint32_t white_count() const { return std::uint32_t(white_.size()); }
    [[nodiscard]] std::uint32_t black_count() const { return std::uint32_t(black_.size()); }
    [[nodiscard]] Position white_position(std::uint32_t w) const;
    [[nodiscard]] Position black_position(std::uint32_t b) const;
    /// The id of a legal position with the rook on the board.
    [[nodiscard]] std::uint32_t id(const Position& p) const;
    /// The black position a legal white move of start w leads to; NoId for an illegal move.
    [[nodiscard]] std::uint32_t target(std::uint32_t w, Move m) const;
    [[nodiscard]] std::span<const std::uint32_t> black_targets(std::uint32_t b) const {
        return {black_to_.data() + black_begin_[b], black_begin_[b + 1] - black_begin_[b]};
    }
    [[nodiscard]] int black_move_count(std::uint32_t b) const { return black_moves_[b]; }
    [[nodiscard]] bool black_can_take_rook(std::uint32_t b) const {
        return black_flags_[b] & CanTake;
    }
    [[nodiscard]] bool black_mated(std::uint32_t b) const { return black_flags_[b] & Mated; }
    [[nodiscard]] bool black_stalemated(std::uint32_t b) const {
        return black_flags_[b] & Stalemated;
    }

  private:
    enum : std::uint8_t { Mated = 1, Stalemated = 2, CanTake = 4 };
    const SizedTablebase* tb_;
    std::vector<std::uint32_t> white_, black_;        // id -> placement index
    std::vector<std::uint32_t> white_id_, black_id_;  // placement index -> id
    std::vector<std::uint32_t> black_begin_, black_to_;
    std::vector<std::uint8_t> black_moves_, black_flags_;
};

}  // namespace rookie::sized
