#pragma once
// The ablation ladder's views of KRK: the table domain (domain.hpp) seen with less abstraction,
// so that the same learners of learner/ run on every rung unchanged.
//
//   PositionRActions  states are positions (graph ids), actions the 27 r-actions: the actions
//                     abstracted, the states not. The greedy policy plays as the r-space's
//                     learned one does (learned.hpp), with the table keyed by position.
//   PositionMoves     states are positions, actions white's legal moves (action k is
//                     legal_moves(position)[k], generation order): no abstraction at all, flat
//                     tabular learning. Ties and unvisited positions go to the lowest k, the
//                     generator's order: no chess knowledge.
//
// Both have the r-space domain's defender, rewards, fifty-move rule and random draws: a step
// of PositionRActions is the table domain's step, one of PositionMoves its play_move.

#include <cstdint>
#include <vector>

#include "domains/krk/domain.hpp"
#include "domains/krk/shield.hpp"
#include "rl/qtable.hpp"
#include "tablebase/policy.hpp"

namespace rookie::krk {

template <class P>
class BasicPositionRActions {
  public:
    using State = KrkTableState;
    explicit BasicPositionRActions(const BasicKrkTableDomain<P>& d) : d_(d) {}
    [[nodiscard]] int action_count() const { return d_.action_count(); }
    [[nodiscard]] State start(learn::Rng& rng) const { return d_.start(rng); }
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return s.w; }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const { return d_.applicable(s); }
    [[nodiscard]] learn::Step<State> step(const State& s, int a, learn::Rng& rng) const {
        return d_.step(s, a, rng);
    }

  private:
    const BasicKrkTableDomain<P>& d_;
};

template <class P>
class BasicPositionMoves {
  public:
    using State = KrkTableState;
    /// Counts every start's legal moves once (a few milliseconds on 8x8).
    BasicPositionMoves(const BasicKrkTableDomain<P>& d, const typename BoardTypes<P>::Graph& g);
    /// The most legal moves of any start (22 on 8x8: 8 king moves and 14 rook moves).
    [[nodiscard]] int action_count() const { return actions_; }
    [[nodiscard]] State start(learn::Rng& rng) const { return d_.start(rng); }
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return s.w; }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const {
        return (learn::ActionMask{1} << legal_[s.w]) - 1;
    }
    [[nodiscard]] learn::Step<State> step(const State& s, int k, learn::Rng& rng) const {
        return d_.play_move(s, k, rng);
    }

  private:
    const BasicKrkTableDomain<P>& d_;
    std::vector<std::uint8_t> legal_;  // per start: its number of legal moves
    int actions_ = 0;
};

using PositionRActions = BasicPositionRActions<Position>;
using PositionMoves = BasicPositionMoves<Position>;

static_assert(learn::Domain<PositionRActions>);
static_assert(learn::Domain<PositionMoves>);

/// The greedy policy of a Q-table over positions and moves (PositionMoves's): the largest Q
/// among the legal moves, ties and unvisited positions to the first legal move. For positions
/// of `graph` only; q and graph must outlive it.
[[nodiscard]] MovePolicy position_move_policy(const learn::QTable& q, const PositionGraph& graph);

/// The same under the progress shield, as shield.hpp plays a policy over r-actions: the greedy
/// move, else the next two by Q among the visited legal moves, the first after which every
/// reply lowers the hand-made proof's bound; else the hand-made r-action's moves that do. A
/// stationary policy, so evaluate_exact evaluates it. q, tables and certificate must outlive it.
[[nodiscard]] MovePolicy shielded_move_policy(const learn::QTable& q, const KrkTables& tables,
                                              const Certificate& certificate);

}  // namespace rookie::krk
