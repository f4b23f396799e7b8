#pragma once
// The KRK game graph: every legal position with the rook on the board, and every legal move,
// numbered densely for the exact evaluator. Built once (tens of milliseconds) and shared.
//
// White-to-move positions ("starts", 175,168) and black-to-move positions (223,944) each get
// ids 0..n-1 in order of increasing DTM, so that sweeps in id order propagate values from the
// mates outward. A black move that takes the rook leaves the graph (K vs K is a draw); it is
// recorded as a flag, not an edge.

#include <cstdint>
#include <span>
#include <vector>

#include "board/move.hpp"
#include "board/position.hpp"
#include "tablebase/black_side.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie {

class PositionGraph : public BlackSide {
  public:
    static constexpr std::uint32_t NoId = 0xFFFFFFFF;

    explicit PositionGraph(const Tablebase& tb);
    /// The board's n, as sized::SizedGraph has it.
    [[nodiscard]] static constexpr int size() { return 8; }

    [[nodiscard]] std::uint32_t white_count() const { return std::uint32_t(white_.size()); }

    [[nodiscard]] const Position& white_position(std::uint32_t w) const { return white_[w]; }
    [[nodiscard]] const Position& black_position(std::uint32_t b) const { return black_[b]; }

    /// The id of a legal position with the rook on the board (its side decides the numbering).
    [[nodiscard]] std::uint32_t id(const Position& p) const { return id_[position_index(p)]; }

    /// White's legal moves from start w and the black position each leads to.
    [[nodiscard]] std::span<const Move> white_moves(std::uint32_t w) const {
        return {white_move_.data() + white_begin_[w], white_begin_[w + 1] - white_begin_[w]};
    }
    [[nodiscard]] std::span<const std::uint32_t> white_targets(std::uint32_t w) const {
        return {white_to_.data() + white_begin_[w], white_begin_[w + 1] - white_begin_[w]};
    }
    /// The first edge of start w, for arrays indexed like white_moves() of all starts.
    [[nodiscard]] std::uint32_t white_edge_begin(std::uint32_t w) const { return white_begin_[w]; }
    [[nodiscard]] std::uint32_t white_edge_count() const { return white_begin_.back(); }

  private:
    std::vector<Position> white_, black_;
    std::vector<std::uint32_t> id_;  // by board index
    std::vector<std::uint32_t> white_begin_, white_to_;
    std::vector<Move> white_move_;
};

}  // namespace rookie
