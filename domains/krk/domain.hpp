#pragma once
// KRK as a learning domain (rl/domain.hpp's Domain concept), on the 8x8 board or an n x n one
// (3..16).
//
//   State      a legal white-to-move KRK position (the learner always moves white) and the
//              number of white moves played in the episode.
//   R-state    the 26-bit set of relations that hold (relations/relations.hpp); they mean the
//              same on every board, so a Q-table learned on one size plays on any other.
//   Actions    the 27 r-actions (ractions/ractions.hpp). An r-action is offered when its
//              precondition holds in the r-state and it has at least one move in this position
//              (the well-definedness condition fails for a few pairs; see `rookie rspace`).
//   Step       one of the r-action's moves at random; then, unless the game is over, the
//              defender's reply: `random` (uniform over legal moves, taking the rook included,
//              as in the paper) or `optimal` (the tablebase's longest resistance, ties at
//              random).
//              The table domain can instead let a learned defender reply (defender.hpp), which
//              learns from the same games: self-play, both sides learning.
//   Start      a uniformly random legal white-to-move position.
//   Rewards    +1 for mate (success); -1 for a draw: stalemate, the rook taken, or the
//              fifty-move rule (no mate by white's 50th move: FiftyMoveLimit,
//              board/rules.hpp); 0 otherwise. With gamma < 1 the learner prefers shorter
//              mates.
//
// Two implementations with identical behaviour for the same generator, each one template over
// the position type with both boards instantiated in domain.cpp: BasicKrkDomain computes
// relations and instantiations as it goes; BasicKrkTableDomain reads them from the tables
// (tables.hpp), computed once over all positions, which makes training fast (8x8: KrkDomain
// and KrkTableDomain; n x n: SizedKrkDomain and SizedKrkTableDomain). Both draw the same
// random numbers in the same order: the start, then the k-th move of the r-action in
// legal-move order, then the k-th reply.

#include <cstdint>

#include "board/rules.hpp"
#include "domains/krk/defender.hpp"
#include "domains/krk/tables.hpp"
#include "ractions/ractions.hpp"
#include "rl/domain.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie::krk {

inline constexpr double MateReward = 1.0;
inline constexpr double DrawReward = -1.0;

template <class P>
struct BasicKrkState {
    P position;
    int moves = 0;  // white moves played so far
};

template <class P>
class BasicKrkDomain {
  public:
    using State = BasicKrkState<P>;
    using Tablebase = typename BoardTypes<P>::Tablebase;
    BasicKrkDomain(Defender defender, const Tablebase& tb) : defender_(defender), tb_(tb) {}

    [[nodiscard]] int action_count() const { return RActionCount; }
    [[nodiscard]] State start(learn::Rng& rng) const;
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return krk::rstate(s.position); }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const;
    [[nodiscard]] learn::Step<State> step(const State& s, int action, learn::Rng& rng) const;

  private:
    Defender defender_;
    const Tablebase& tb_;
};

struct KrkTableState {
    std::uint32_t w = 0;  // graph id of the white-to-move position
    int moves = 0;
};

template <class P>
class BasicKrkTableDomain {
  public:
    using State = KrkTableState;
    BasicKrkTableDomain(Defender defender, const BasicKrkTables<P>& tables)
        : defender_(defender), t_(tables) {}

    [[nodiscard]] int action_count() const { return RActionCount; }
    [[nodiscard]] State start(learn::Rng& rng) const;
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return t_.rstate(s.w); }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const { return t_.applicable(s.w); }
    [[nodiscard]] learn::Step<State> step(const State& s, int action, learn::Rng& rng) const;
    /// The step after white's k-th legal move (legal_moves(position)[k]): the board view's
    /// step, where the move is chosen, not an r-action.
    [[nodiscard]] learn::Step<State> play_move(const State& s, int k, learn::Rng& rng) const;
    /// Lets `black` (which must outlive the domain; nullptr: the defender again) reply to
    /// every move, and learn, instead of the defender.
    void set_learned_defender(BlackPlayer* black) { black_ = black; }

  private:
    // The step once white's move has led to black position b: the game's end, or the reply.
    [[nodiscard]] learn::Step<State> after_white(const State& s, std::uint32_t b,
                                                 learn::Rng& rng) const;

    Defender defender_;
    const BasicKrkTables<P>& t_;
    BlackPlayer* black_ = nullptr;
};

using KrkState = BasicKrkState<Position>;
using KrkDomain = BasicKrkDomain<Position>;
using KrkTableDomain = BasicKrkTableDomain<Position>;
using SizedKrkState = BasicKrkState<sized::Position>;
using SizedKrkDomain = BasicKrkDomain<sized::Position>;
using SizedKrkTableDomain = BasicKrkTableDomain<sized::Position>;

extern template class BasicKrkDomain<Position>;
extern template class BasicKrkDomain<sized::Position>;
extern template class BasicKrkTableDomain<Position>;
extern template class BasicKrkTableDomain<sized::Position>;

static_assert(learn::Domain<KrkDomain>);
static_assert(learn::Domain<SizedKrkDomain>);
static_assert(learn::Domain<KrkTableDomain>);
static_assert(learn::Domain<SizedKrkTableDomain>);

}  // namespace rookie::krk
