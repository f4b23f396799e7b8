#pragma once
// The KRK game graph of an n x n board for the exact evaluator (evaluate.hpp): the interface of
// PositionGraph (graph.hpp) over sized positions. White's moves are not stored (14 million
// starts with some 30 moves each on 16 x 16): the evaluator asks target() for the moves a
// policy plays. Black's king steps are stored, as the sweeps read them.

#include <cstdint>
#include <span>
#include <vector>

#include "board/sized.hpp"
#include "tablebase/black_side.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie::sized {

class SizedGraph : public BlackSide {
  public:
    static constexpr std::uint32_t NoId = 0xFFFFFFFF;
    explicit SizedGraph(const SizedTablebase& tb);

    [[nodiscard]] int size() const { return tb_->size(); }
    [[nodiscard]] const SizedTablebase& tablebase() const { return *tb_; }
    [[nodiscard]] std::uint32_t white_count() const { return std::uint32_t(white_.size()); }
    [[nodiscard]] Position white_position(std::uint32_t w) const {
        return placement_at(tb_->size(), white_[w], Color::White);
    }
    [[nodiscard]] Position black_position(std::uint32_t b) const {
        return placement_at(tb_->size(), black_[b], Color::Black);
    }
    /// The id of a legal position with the rook on the board.
    [[nodiscard]] std::uint32_t id(const Position& p) const {
        const std::size_t i = tb_->placement_index(p);
        return p.side_to_move == Color::White ? white_id_[i] : black_id_[i];
    }
    /// The black position a legal white move of start w leads to; NoId for an illegal move.
    [[nodiscard]] std::uint32_t target(std::uint32_t w, Move m) const;

  private:
    const SizedTablebase* tb_;
    std::vector<std::uint32_t> white_, black_;        // id -> placement index
    std::vector<std::uint32_t> white_id_, black_id_;  // placement index -> id
};

}  // namespace rookie::sized
