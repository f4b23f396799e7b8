#pragma once
// A learned Q-table as a white move policy: the greedy r-action of the position's r-state
// among those offered (any_move only when nothing else is: it exists so that learning can
// reach every primitive move, and it is the one r-action that may hang the rook), a uniformly
// random move among its instantiations. Ties, and the choice in an r-state the table never
// visited, go to the first offered r-action in the table's order: the hand-made strategy's
// choice under the hand-made prior (the identity order), a random order's under `shuffled`.

#include "domains/krk/domain.hpp"
#include "relations/relations.hpp"
#include "rl/qtable.hpp"
#include "tablebase/policy.hpp"

namespace rookie::krk {

[[nodiscard]] MovePolicy learned_policy(const learn::QTable& q);

/// What a Q-table's rows are: r-states (every learner of the r-space), or starts by graph id
/// (the ablation ladder's positions with r-actions, ladder.hpp), whose policy plays the same
/// way with the start in place of its r-state.
enum class QRows { RStates, Positions };

/// The same policy read from the tables, computing no relation (about 10 times faster to
/// tabulate over every start): the same moves as learned_policy(q) (8x8) or
/// sized_learned_policy(q) (n x n) in every start (tests/test_learner.cpp). For positions of
/// tables.graph() only; the tables must outlive it.
[[nodiscard]] MovePolicy learned_policy(const learn::QTable& q, const KrkTables& tables,
                                        QRows rows = QRows::RStates);
[[nodiscard]] SizedMovePolicy learned_policy(const learn::QTable& q, const SizedKrkTables& tables,
                                             QRows rows = QRows::RStates);

/// The r-action the learned policy takes in start w, read from the tables (the same choice).
template <class P>
[[nodiscard]] int learned_choice(const learn::QTable& q, const BasicKrkTables<P>& tables,
                                 std::uint32_t w, QRows rows = QRows::RStates);

/// The r-action the learned policy takes in a position (analysed, with its r-state).
template <class P>
[[nodiscard]] int learned_choice(const learn::QTable& q, const P& p, const BasicAnalysis<P>& a,
                                 RState s);

/// The learned policy on the n x n board: the Q-table is over r-states, which mean the same on
/// every board, so a policy learned on one size plays on any other.
[[nodiscard]] SizedMovePolicy sized_learned_policy(const learn::QTable& q);

}  // namespace rookie::krk
