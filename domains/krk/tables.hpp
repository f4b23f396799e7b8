#pragma once
// The r-space tables of a board, 8x8 or n x n: every start's r-state, offered r-actions and
// their moves, and every black position's replies, tabulated once over the game graph for the
// table domain (domain.hpp: training), the learned policy read from tables (learned.hpp), the
// r-space optimiser (optimize.hpp) and the shield (shield.hpp).
//
// Per start (graph id): its r-state, the r-actions offered (applicable in the r-state and with
// a move), each one's moves as bits over the start's stored moves, and the black position each
// stored move leads to. Per black position: the replies of both defenders in order (the legal
// moves for the random king, the tablebase's longest-resistance ones for the optimal
// defender), NoId for the capture of the rook.
//
// A start stores only the moves of the r-actions it offers, in legal-move order, and
// any_move's (every legal move) only where nothing else is offered, the one place where a
// greedy policy plays it: the n x n graph stores no white moves (some 30 per start, 14 million
// starts on 16 x 16), and neither do these tables in full. Elsewhere moves(w, any_move) is 0
// though any_move is offered; the table domain, which explores with it, then draws among the
// legal moves of the position itself (domain.cpp).
//
// One template over the position type, instantiated for both boards in tables.cpp (as
// Stockfish instantiates generate<Type> at the end of src/movegen.cpp): KrkTables (8x8 over
// PositionGraph, about a second to build) and SizedKrkTables (n x n over SizedGraph).

#include <cstdint>
#include <span>
#include <vector>

#include "ractions/ractions.hpp"
#include "rl/domain.hpp"
#include "tablebase/board_types.hpp"

namespace rookie::krk {

/// What the r-space keeps: which relations the r-state holds, which r-actions are offered. The
/// whole r-space by default; the ablation (`rookie rspace ablate`) leaves parts out. A relation
/// left out is not in the r-state (the r-actions' preconditions still read it: they are not
/// redefined); an r-action left out is never offered. any_move cannot be left out: it is the
/// fallback where nothing else is offered.
struct RSpaceView {
    RState relations = (RState{1} << RelationCount) - 1;
    learn::ActionMask ractions = (learn::ActionMask{1} << RActionCount) - 1;
    bool operator==(const RSpaceView&) const = default;
};

template <class P>
class BasicKrkTables {
  public:
    using Position = P;
    using Move = typename BoardTypes<P>::Move;
    using Graph = typename BoardTypes<P>::Graph;
    using Tablebase = typename BoardTypes<P>::Tablebase;
    static constexpr std::uint32_t NoId = Graph::NoId;

    /// Analyses every start of the graph once, on every core (some 10 us a start), and reads
    /// the optimal defender's replies from the tablebase (`rookie bench train` times 8x8, 6x6
    /// and 10x10).
    BasicKrkTables(const Graph& graph, const Tablebase& tb, RSpaceView view = {});

    [[nodiscard]] const Graph& graph() const { return graph_; }
    [[nodiscard]] const RSpaceView& view() const { return view_; }
    /// A copy whose starts carry other r-states, label(w, its r-state) each (a refined
    /// r-space's states numbered to fit an RState): offers, moves and replies unchanged, so
    /// that the optimiser and the diagnosis run over the relabelled r-space as they are.
    template <class Label>
    [[nodiscard]] BasicKrkTables relabelled(const Label& label) const {
        BasicKrkTables out(*this);
        for (std::uint32_t w = 0; w < out.rstate_.size(); ++w)
            out.rstate_[w] = label(w, rstate_[w]);
        return out;
    }
    [[nodiscard]] RState rstate(std::uint32_t w) const { return rstate_[w]; }
    [[nodiscard]] learn::ActionMask applicable(std::uint32_t w) const { return applicable_[w]; }
    /// Bit k: white_moves(w)[k] is one of action a's moves (0 for any_move where something
    /// else is offered).
    [[nodiscard]] std::uint64_t moves(std::uint32_t w, int a) const {
        for (std::uint32_t e = entry_begin_[w]; e < entry_begin_[w + 1]; ++e)
            if (entry_action_[e] == a) return entry_bits_[e];
        return 0;
    }
    /// The start's stored moves (a subsequence of its legal moves) and the black position
    /// each leads to.
    [[nodiscard]] std::span<const Move> white_moves(std::uint32_t w) const {
        return {move_.data() + move_begin_[w], move_begin_[w + 1] - move_begin_[w]};
    }
    [[nodiscard]] std::span<const std::uint32_t> white_targets(std::uint32_t w) const {
        return {target_.data() + move_begin_[w], move_begin_[w + 1] - move_begin_[w]};
    }
    /// Black's replies in legal-move order (random defender) and the longest-resistance ones
    /// (optimal defender); NoId marks the capture of the rook.
    [[nodiscard]] std::span<const std::uint32_t> replies(std::uint32_t b) const {
        return {reply_.data() + reply_begin_[b], reply_begin_[b + 1] - reply_begin_[b]};
    }
    [[nodiscard]] std::span<const std::uint32_t> best_replies(std::uint32_t b) const {
        return {best_.data() + best_begin_[b], best_begin_[b + 1] - best_begin_[b]};
    }

  private:
    // Consecutive starts' moves, targets and entries, as one thread tabulates them: each
    // begin vector holds the ends of its starts' ranges, offsets from the part's own front.
    struct Part {
        std::vector<std::uint32_t> move_end, target, entry_end;
        std::vector<Move> move;
        std::vector<std::uint8_t> entry_action;
        std::vector<std::uint64_t> entry_bits;
    };
    void add_start(std::uint32_t w, Part& part);
    void append(Part& part);
    void add_black(const Tablebase& tb, std::uint32_t b);

    const Graph& graph_;
    RSpaceView view_;
    std::vector<RState> rstate_;
    std::vector<learn::ActionMask> applicable_;
    // Start w's moves and targets: [move_begin_[w], move_begin_[w + 1]); its r-actions with
    // their move bits: [entry_begin_[w], entry_begin_[w + 1]), in r-action order.
    std::vector<std::uint32_t> move_begin_{0}, target_, entry_begin_{0};
    std::vector<Move> move_;
    std::vector<std::uint8_t> entry_action_;
    std::vector<std::uint64_t> entry_bits_;
    std::vector<std::uint32_t> reply_begin_{0}, reply_, best_begin_{0}, best_;
};

using KrkTables = BasicKrkTables<Position>;
using SizedKrkTables = BasicKrkTables<sized::Position>;

extern template class BasicKrkTables<Position>;
extern template class BasicKrkTables<sized::Position>;

}  // namespace rookie::krk
