#pragma once
// The aliasing of the r-space estimated from played games alone (issue 27): the measure that
// diagnose.hpp computes exactly with the tablebase as referee, as a learner could estimate it
// from its own games, with the candidate pool (relations/pool.hpp) as the splits it may make.
//
// From the games, every white move played: its start w, its r-action a, and what followed
// (the next start, mate, or a draw). Then:
//   1. a model of the r-space in white moves, learned from those moves alone (certainty
//      equivalence): Q(S, a) = 1 + the mean over S's recorded moves with a of V(S') (0 after
//      mate, DrawMoves after a draw), V(S) = the least Q(S, a) over the r-actions tried in S,
//      by value iteration;
//   2. each move's target y = 1 + V(the r-state it led to), as above;
//   3. for each r-state S, its best single r-action a_S (the least mean y over S's moves), and
//      for each candidate predicate c splitting S's moves in two: the moves per game that
//      splitting S by c would save, sum over both sides of n_side (mean y of a_S there - the
//      least mean y there), counting a side's r-action only where it has at least MinSamples
//      moves (a_S too) and beats a_S's mean by Significance standard errors. The largest over the
//      candidates is S's estimated aliasing, the candidate that gives it S's best split.
// The estimate sees only what a split by one candidate separates, with the targets of the
// learned model (not Q*), over the behaviour policy's visits: it is not the exact figure, and
// the diagnosis reports both side by side so that a learner's use of it can be judged.

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "domains/krk/tables.hpp"
#include "rl/domain.hpp"

namespace rookie::krk {

/// One white move of a played game.
struct PlayedMove {
    std::uint32_t w = 0;     // the start it was played in
    std::uint32_t next = 0;  // the start black's reply led to (where the game went on)
    std::uint8_t raction = 0;
    enum class End : std::uint8_t { None, Mate, Draw } end = End::None;
};

/// Played games' moves, in order.
struct PlayedGames {
    std::vector<PlayedMove> moves;
    long games = 0;
};

/// A domain that plays as `inner` (a table domain) and records every white move into `out`.
template <class Inner>
class RecordingDomain {
  public:
    using State = typename Inner::State;
    RecordingDomain(const Inner& inner, PlayedGames& out) : inner_(inner), out_(out) {}
    [[nodiscard]] int action_count() const { return inner_.action_count(); }
    [[nodiscard]] State start(learn::Rng& rng) const {
        ++out_.games;
        return inner_.start(rng);
    }
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return inner_.rstate(s); }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const {
        return inner_.applicable(s);
    }
    [[nodiscard]] learn::Step<State> step(const State& s, int action, learn::Rng& rng) const {
        const learn::Step<State> st = inner_.step(s, action, rng);
        PlayedMove m{.w = s.w, .next = st.next.w, .raction = std::uint8_t(action)};
        if (st.done) m.end = st.success ? PlayedMove::End::Mate : PlayedMove::End::Draw;
        out_.moves.push_back(m);
        return st;
    }

  private:
    const Inner& inner_;
    PlayedGames& out_;
};

/// One r-state's estimate.
struct EstimatedAliasing {
    learn::RStateKey rstate = 0;  // the r-state (or, refined, the state) its moves were in
    long moves = 0;               // moves played in it
    int best_single = 0;          // a_S by the estimate
    double aliasing = 0;          // moves per game that its best split would save
    int split = -1;               // that split's candidate (an index into the pool), -1: none
    int needed = -1;              // the r-action the split's other side wants
};

struct AliasingEstimate {
    long games = 0, moves = 0;
    double aliasing = 0;                     // the sum over r-states, per game
    std::vector<EstimatedAliasing> rstates;  // every r-state played in, most aliased first
};

inline constexpr int MinSamples = 10;  // moves of an r-action on one side of a split
/// How many standard errors (Welch's, of the two r-actions' mean targets on one side) a side's
/// best r-action must beat a_S by for the side to count: the largest of 64 candidates' noisy
/// gains would otherwise be mostly noise.
inline constexpr double Significance = 3;
inline constexpr double DrawMoves = 50;  // white moves a draw counts as (the fifty-move rule)

/// Estimates the aliasing of the tables' r-space from the games' moves.
template <class Tables>
[[nodiscard]] AliasingEstimate estimate_aliasing(const Tables& tables, const PlayedGames& games);

/// The same over any state of the starts (`key`, e.g. a refined r-state), the pool's
/// predicates of a start given as bits (`pool`, bit c for predicate_pool()[c]).
using Keys = std::function<learn::RStateKey(std::uint32_t w)>;
using PoolMasks = std::function<std::uint64_t(std::uint32_t w)>;
[[nodiscard]] AliasingEstimate estimate_splits(const PlayedGames& games, const Keys& key,
                                               const PoolMasks& pool);

/// The pool's predicates of start w, as bits.
template <class Tables>
[[nodiscard]] std::uint64_t pool_mask(const Tables& tables, std::uint32_t w);

}  // namespace rookie::krk
