#pragma once
// KRK as a learning domain (rl/domain.hpp's Domain concept).
//
//   State      a legal white-to-move KRK position (the learner always moves white) and the
//              number of white moves played in the episode.
//   R-state    the 26-bit set of relations that hold (relations/relations.hpp).
//   Actions    the 27 r-actions (ractions/ractions.hpp). An r-action is offered when its
//              precondition holds in the r-state and it has at least one move in this position
//              (the well-definedness condition fails for a few pairs; see `rookie rspace`).
//   Step       one of the r-action's moves at random; then, unless the game is over, the
//              defender's reply: `random` (uniform over legal moves, taking the rook included,
//              as in the paper) or `optimal` (the tablebase's longest resistance, ties at
//              random).
//   Start      a uniformly random legal white-to-move position.
//   Rewards    +1 for mate (success); -1 for a draw: stalemate, the rook taken, or the
//              fifty-move rule (no mate by white's 50th move: FiftyMoveLimit,
//              board/rules.hpp); 0 otherwise. With gamma < 1 the learner prefers shorter
//              mates.
//
// Two implementations with identical behaviour for the same generator: KrkDomain computes
// relations and instantiations as it goes; KrkTableDomain reads them from KrkTables,
// precomputed once over all positions (about a second), which makes training fast.

#include <cstdint>
#include <span>
#include <vector>

#include "board/rules.hpp"
#include "ractions/ractions.hpp"
#include "rl/domain.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/graph.hpp"

namespace rookie::krk {

inline constexpr double MateReward = 1.0;
inline constexpr double DrawReward = -1.0;

struct KrkState {
    Position position;
    int moves = 0;  // white moves played so far
};

class KrkDomain {
  public:
    using State = KrkState;
    KrkDomain(Defender defender, const Tablebase& tb) : defender_(defender), tb_(tb) {}

    [[nodiscard]] int action_count() const { return RActionCount; }
    [[nodiscard]] State start(learn::Rng& rng) const;
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return krk::rstate(s.position); }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const;
    [[nodiscard]] learn::Step<State> step(const State& s, int action, learn::Rng& rng) const;

  private:
    Defender defender_;
    const Tablebase& tb_;
};

/// Per-position r-states, offered r-actions and their moves, and the defenders' replies,
/// tabulated over the PositionGraph.
class KrkTables {
  public:
    explicit KrkTables(const PositionGraph& graph, const Tablebase& tb);

    const PositionGraph& graph() const { return graph_; }
    RState rstate(std::uint32_t w) const { return rstate_[w]; }
    learn::ActionMask applicable(std::uint32_t w) const { return applicable_[w]; }
    /// Bit k: white_moves(w)[k] is one of action a's moves.
    std::uint32_t moves(std::uint32_t w, int a) const {
        return moves_[std::size_t(w) * RActionCount + std::size_t(a)];
    }
    /// Black's replies in legal-move order (random defender) and the longest-resistance ones
    /// (optimal defender); NoId marks the capture of the rook.
    std::span<const std::uint32_t> replies(std::uint32_t b) const {
        return {reply_.data() + reply_begin_[b], reply_begin_[b + 1] - reply_begin_[b]};
    }
    std::span<const std::uint32_t> best_replies(std::uint32_t b) const {
        return {best_.data() + best_begin_[b], best_begin_[b + 1] - best_begin_[b]};
    }

  private:
    const PositionGraph& graph_;
    std::vector<RState> rstate_;
    std::vector<learn::ActionMask> applicable_;
    std::vector<std::uint32_t> moves_;
    std::vector<std::uint32_t> reply_begin_, reply_, best_begin_, best_;
};

struct KrkTableState {
    std::uint32_t w = 0;  // PositionGraph id of the white-to-move position
    int moves = 0;
};

class KrkTableDomain {
  public:
    using State = KrkTableState;
    KrkTableDomain(Defender defender, const KrkTables& tables) : defender_(defender), t_(tables) {}

    [[nodiscard]] int action_count() const { return RActionCount; }
    [[nodiscard]] State start(learn::Rng& rng) const;
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return t_.rstate(s.w); }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const { return t_.applicable(s.w); }
    [[nodiscard]] learn::Step<State> step(const State& s, int action, learn::Rng& rng) const;
    /// The step after white's k-th legal move (graph().white_moves(s.w)[k]): the board view's
    /// step, where the move is chosen, not an r-action.
    [[nodiscard]] learn::Step<State> play_move(const State& s, int k, learn::Rng& rng) const;

  private:
    Defender defender_;
    const KrkTables& t_;
};

/// KrkDomain on an n x n board: the same states, r-actions, steps and rewards over
/// sized::Position, the optimal defender read from the n x n tablebase. Relations and
/// instantiations are computed as it goes (fast enough for the small boards one learns on).
struct SizedKrkState {
    sized::Position position;
    int moves = 0;
};

class SizedKrkDomain {
  public:
    using State = SizedKrkState;
    SizedKrkDomain(Defender defender, const sized::SizedTablebase& tb)
        : defender_(defender), tb_(tb) {}

    [[nodiscard]] int action_count() const { return RActionCount; }
    [[nodiscard]] State start(learn::Rng& rng) const;
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return krk::rstate(s.position); }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const;
    [[nodiscard]] learn::Step<State> step(const State& s, int action, learn::Rng& rng) const;

  private:
    Defender defender_;
    const sized::SizedTablebase& tb_;
};

static_assert(learn::Domain<KrkDomain>);
static_assert(learn::Domain<SizedKrkDomain>);
static_assert(learn::Domain<KrkTableDomain>);

}  // namespace rookie::krk
