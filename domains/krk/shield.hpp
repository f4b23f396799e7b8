#pragma once
// A shield that makes any r-action policy mate from every start against every defender.
//
// The hand-made strategy mates from every start, however black defends (the exact evaluator
// shows it). Its proof, computed once over the game graph, is a bound per start: the most white
// moves it needs to mate against any defender, when white takes, among the hand-made r-action's
// moves, one that keeps the bound (`Certificate`). It reads the rules and the hand-made strategy
// only, never the tablebase's distances.
//
// The shielded policy plays the policy's own choice (the learned r-action, its moves uniformly)
// among the moves after which every black reply leaves a position whose bound is lower than
// the current one; when it has none, the policy's next choices the same way; when they have
// none either, the hand-made r-action's such moves (there always is one: the proof's). The
// bound falls every move, so every game ends in mate within the start's bound and no defender
// can make it loop, while the learned choice plays wherever it keeps to the proof's pace.
//
// A variant carries one number of memory, a budget: the most white moves the game may still
// take, at the start the start's bound, falling by one each move; a move is allowed when every
// reply leaves a bound within the budget less one. It lets the learned choice mark time where
// earlier moves gained on the proof. The memory is part of the policy: `evaluate_shielded`
// evaluates the product of position and budget exactly (the budget falls every move, so the
// product has no cycles and a single pass from budget 1 up is exact).
//
// One code for both boards: the certificate, the shield, its played games and its exact
// evaluation are templates over the position type, read from the board's KRK tables
// (tables.hpp: `KrkTables` on 8x8, `SizedKrkTables` on n x n), instantiated for both in
// shield.cpp. Which path each board takes (experiments/strategies.hpp):
//   - 8x8: both shields from the tables (tabulated in about a second).
//   - n x n, budget: from the n x n tables on every n from 3 to 16; evaluating the product of
//     position and budget asks the shield in every start once per budget, which only tables
//     make affordable. Tabulating costs 5.4 s and 230 MB on 10 x 10, 21 s and 580 MB on
//     12 x 12, 171 s and 3.9 GB on 16 x 16 (peak RSS 5.9 GB, the graph's 0.8 GB included;
//     measured 2026-12-20 on 2 loaded cores).
//   - n x n, progress: `SizedProgressShield`, no tables: the proof from one analysis of each
//     start, then each position analysed as the exact evaluator asks for it (the whole command
//     138 s and 1.6 GB on 16 x 16). Its moves are the tables' shield's without memory in every
//     start (tests/test_shield.cpp), so the figures are the same either way (up to value
//     iteration's tolerance); the tables would only cost more time and memory on large boards.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/tables.hpp"
#include "rl/qtable.hpp"
#include "tablebase/black_side.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie::krk {

/// For each white start (by graph id), the black positions the hand-made r-action's moves lead
/// to: what the certificate is computed from, on any board.
struct ManualTargets {
    std::vector<std::uint32_t> begin{0}, to;  // start w's targets: to[begin[w] .. begin[w + 1])
};

class Certificate {
  public:
    static constexpr int Unproven = std::numeric_limits<int>::max();

    /// From the board's tables (8x8 or n x n).
    template <class P>
    explicit Certificate(const BasicKrkTables<P>& tables);
    /// On any board: black's side of its game graph and the hand-made r-action's targets.
    Certificate(const BlackSide& graph, const ManualTargets& manual);

    /// The most white moves the hand-made strategy needs from start w against any defender,
    /// when white takes the best of the hand-made r-action's moves (the uniform choice among
    /// them may need more: up to 33).
    [[nodiscard]] int bound(std::uint32_t w) const { return bound_[w]; }
    /// After white's move to black position b: 0 if black is mated, Unproven if black can
    /// draw (stalemate, the rook en prise), else the largest bound black can reach.
    [[nodiscard]] int after(std::uint32_t b) const { return after_[b]; }
    [[nodiscard]] int max_bound() const { return max_bound_; }
    [[nodiscard]] double mean_bound() const { return mean_bound_; }

  private:
    std::vector<int> bound_, after_;
    int max_bound_ = 0;
    double mean_bound_ = 0;
};

/// The r-actions a policy prefers in each start (by graph id), best first; NoChoice pads.
inline constexpr std::uint8_t NoChoice = 0xFF;
using Choices = std::vector<std::array<std::uint8_t, 3>>;

/// A Q-table's preferences: its greedy choice (learned_choice), then its next two r-actions by
/// Q among the visited pairs offered (any_move never). `rows` says what the table's rows are.
template <class P>
[[nodiscard]] Choices learned_choices(const learn::QTable& q, const BasicKrkTables<P>& tables,
                                      QRows rows = QRows::RStates);

/// How the shield sets its budget: afresh from each position's own bound (no memory: every
/// move must bring the bound down; the default), or from the game's start, falling by one each
/// move (one number of memory: a move may keep the bound while earlier moves gained on it).
enum class ShieldMemory { None, Budget };

/// What the shield played: the r-action, whether it set the policy's first r-action aside
/// (keeping only some of that r-action's moves does not count), and the moves it allows, as
/// bits over the start's stored moves (BasicKrkTables::white_moves).
struct ShieldChoice {
    int action = 0;
    bool overridden = false;
    std::uint64_t moves = 0;
};

template <class P>
class BasicShield {
  public:
    using Tables = BasicKrkTables<P>;
    using Distribution = typename BoardTypes<P>::Distribution;

    BasicShield(const Tables& tables, const Certificate& certificate, Choices choices);

    /// The r-action and moves the shield allows in start w with `budget` white moves left (at
    /// least the start's bound).
    [[nodiscard]] ShieldChoice choose(std::uint32_t w, int budget) const;
    /// The same, its moves uniformly in `out`.
    ShieldChoice moves(std::uint32_t w, int budget, Distribution& out) const;

    [[nodiscard]] const Tables& tables() const { return tables_; }
    [[nodiscard]] const Certificate& certificate() const { return certificate_; }
    [[nodiscard]] int choice(std::uint32_t w) const { return choices_[w][0]; }

  private:
    const Tables& tables_;
    const Certificate& certificate_;
    Choices choices_;
};

using Shield = BasicShield<Position>;
using SizedShield = BasicShield<sized::Position>;

/// The shield in played games, with its memory: a position that follows the last one (a black
/// reply to one of the moves allowed there) continues the game with the budget less one; any
/// other starts a new game from its bound. (A new game whose start happens to follow the last
/// move of the previous one keeps that budget: it still ends within the proof's largest bound.) Not
/// for evaluate_exact, which asks for positions in no game order: evaluate_shielded evaluates it.
template <class P>
class BasicShieldedGame {
  public:
    using Distribution = typename BoardTypes<P>::Distribution;
    BasicShieldedGame(const BasicShield<P>& shield, ShieldMemory memory)
        : shield_(shield), memory_(memory) {}
    ShieldChoice moves(const P& p, Distribution& out);
    [[nodiscard]] int budget() const { return budget_; }
    [[nodiscard]] const ShieldChoice& last() const { return last_; }

  private:
    const BasicShield<P>& shield_;
    ShieldMemory memory_;
    std::uint32_t start_ = BasicKrkTables<P>::NoId;  // where the last move was chosen
    int budget_ = 0;                                 // the budget it was chosen with
    std::vector<std::uint32_t> targets_;             // the black positions its moves lead to
    ShieldChoice last_;
};

using ShieldedGame = BasicShieldedGame<Position>;
using SizedShieldedGame = BasicShieldedGame<sized::Position>;

/// The progress shield on an n x n board, without tables (14 million starts on 16 x 16): the
/// hand-made proof computed on the n x n graph (every start analysed once for the hand-made
/// r-action's moves), and the shielded policy of a Q-table as a move policy that analyses each
/// position it is asked about, as BasicShield::moves does from the tables with no memory (the
/// budget is each position's own bound). A stationary policy: evaluate_exact evaluates it.
class SizedProgressShield {
  public:
    explicit SizedProgressShield(const sized::SizedGraph& graph);
    [[nodiscard]] const Certificate& certificate() const { return certificate_; }
    /// The shielded learned policy of q (which must outlive it): its greedy choice, then its
    /// next two r-actions by Q among the visited pairs, then the hand-made r-action, each kept
    /// to the moves after which every reply lowers the bound.
    [[nodiscard]] SizedMovePolicy policy(const learn::QTable& q) const;

  private:
    const sized::SizedGraph& graph_;
    Certificate certificate_;
};

/// The shielded policy, evaluated exactly over all starts (each from its own bound) on the
/// product of position and budget; ShieldMemory::None evaluates the memoryless variant.
/// `overrides` (optional) receives, per start, the expected number of moves in which the
/// shield set the policy's choice aside.
template <class P>
[[nodiscard]] ExactEvaluation evaluate_shielded(const BasicShield<P>& shield, Defender defender,
                                                ShieldMemory memory = ShieldMemory::None,
                                                std::vector<double>* overrides = nullptr);

}  // namespace rookie::krk
