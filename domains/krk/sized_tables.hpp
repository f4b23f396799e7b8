#pragma once
// The r-space tables of an n x n board: KrkTables' interface (domain.hpp) over
// sized::SizedGraph, tabulated once for the r-space optimiser (optimize.hpp), which reads every
// start's r-state, offered r-actions and their moves at every iteration.
//
// Per start (graph id): its r-state, the r-actions offered (applicable in the r-state and with
// a move), each one's moves as bits over the start's stored moves, and the black position each
// stored move leads to. Per black position: the replies of both defenders, NoId for the
// capture of the rook. SizedGraph stores no white moves (some 30 per start, 14 million starts
// on 16 x 16), and neither does this in full: a start keeps only the moves of the r-actions it
// offers, in legal-move order, and any_move's (every legal move) only where nothing else is
// offered, the one place where an r-space policy plays it. Elsewhere moves(w, any_move) is 0
// though any_move is offered.

#include <cstdint>
#include <span>
#include <vector>

#include "ractions/ractions.hpp"
#include "rl/domain.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie::krk {

class SizedKrkTables {
  public:
    /// Analyses every start of the graph once (about 10 us a start) and reads the optimal
    /// defender's replies from the table.
    SizedKrkTables(const sized::SizedGraph& graph, const sized::SizedTablebase& tb);

    [[nodiscard]] const sized::SizedGraph& graph() const { return graph_; }
    [[nodiscard]] RState rstate(std::uint32_t w) const { return rstate_[w]; }
    [[nodiscard]] learn::ActionMask applicable(std::uint32_t w) const { return applicable_[w]; }
    /// Bit k: white_moves(w)[k] is one of action a's moves.
    [[nodiscard]] std::uint64_t moves(std::uint32_t w, int a) const;
    /// The start's stored moves and the black position each leads to.
    [[nodiscard]] std::span<const sized::Move> white_moves(std::uint32_t w) const {
        return {move_.data() + move_begin_[w], move_begin_[w + 1] - move_begin_[w]};
    }
    [[nodiscard]] std::span<const std::uint32_t> white_targets(std::uint32_t w) const {
        return {target_.data() + move_begin_[w], move_begin_[w + 1] - move_begin_[w]};
    }
    /// As KrkTables::replies and best_replies.
    [[nodiscard]] std::span<const std::uint32_t> replies(std::uint32_t b) const {
        return {reply_.data() + reply_begin_[b], reply_begin_[b + 1] - reply_begin_[b]};
    }
    [[nodiscard]] std::span<const std::uint32_t> best_replies(std::uint32_t b) const {
        return {best_.data() + best_begin_[b], best_begin_[b + 1] - best_begin_[b]};
    }

  private:
    void add_start(std::uint32_t w);
    void add_black(const sized::SizedTablebase& tb, std::uint32_t b);

    const sized::SizedGraph& graph_;
    std::vector<RState> rstate_;
    std::vector<learn::ActionMask> applicable_;
    // Start w's moves and targets: [move_begin_[w], move_begin_[w + 1]); its r-actions with
    // their move bits: [entry_begin_[w], entry_begin_[w + 1]).
    std::vector<std::uint32_t> move_begin_{0}, target_, entry_begin_{0};
    std::vector<sized::Move> move_;
    std::vector<std::uint8_t> entry_action_;
    std::vector<std::uint64_t> entry_bits_;
    std::vector<std::uint32_t> reply_begin_{0}, reply_, best_begin_{0}, best_;
};

}  // namespace rookie::krk
