#pragma once
// A shield that makes any r-action policy mate from every start against every defender.
//
// The hand-made strategy mates from every start, however black defends (the exact evaluator
// shows it). Its proof, computed once over the game graph, is a bound per start: the most white
// moves it needs to mate against any defender, when white takes, among the hand-made r-action's
// moves, one that keeps the bound (`Certificate`). It reads the rules and the hand-made strategy
// only, never the tablebase's distances.
//
// The shielded policy carries one number of memory, its budget: the most white moves the game
// may still take, at the start the start's bound. Each move it plays the policy's own choice
// (the learned r-action, its moves uniformly) among the moves after which every black reply
// leaves a position whose bound is within the budget less one; when none is, the hand-made
// r-action's such moves (there always is one: the proof's). The budget then drops by one. So
// every game ends in mate within the start's bound, and no defender can make it loop, while
// the learned choice plays wherever it keeps to the proof's pace on the whole.
//
// The memory is part of the policy: `evaluate_shielded` evaluates the product of position and
// budget exactly (the budget falls every move, so the product has no cycles and a single pass
// from budget 1 up is exact).

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "domains/krk/domain.hpp"
#include "learner/qtable.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie::krk {

class Certificate {
  public:
    static constexpr int Unproven = std::numeric_limits<int>::max();

    explicit Certificate(const KrkTables& tables);

    /// The most white moves the hand-made strategy needs from start w against any defender.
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
/// Q among the visited pairs offered (any_move never).
[[nodiscard]] Choices learned_choices(const learn::QTable& q, const KrkTables& tables);

/// How the shield sets its budget: from the game's start, falling by one each move (the
/// default), or afresh from each position's own bound (no memory: every move must bring the
/// bound down).
enum class ShieldMemory { Budget, None };

class Shield {
  public:
    Shield(const KrkTables& tables, const Certificate& certificate, Choices choices);

    /// The moves the shield allows in start w with `budget` white moves left (at least the
    /// start's bound); `overridden` tells whether the policy's own choice was set aside.
    void moves(std::uint32_t w, int budget, MoveDistribution& out, bool* overridden = nullptr) const;

    /// A policy for played games: it keeps the budget across the moves of one game (a position
    /// that does not follow the last one starts a new game, from its bound). Not for
    /// evaluate_exact, which asks positions in no game order: use evaluate_shielded.
    [[nodiscard]] MovePolicy game_policy(ShieldMemory memory = ShieldMemory::Budget) const;

    [[nodiscard]] const KrkTables& tables() const { return tables_; }
    [[nodiscard]] const Certificate& certificate() const { return certificate_; }
    [[nodiscard]] int choice(std::uint32_t w) const { return choices_[w][0]; }

  private:
    const KrkTables& tables_;
    const Certificate& certificate_;
    Choices choices_;
};

/// The shielded policy, evaluated exactly over all starts (each from its own bound) on the
/// product of position and budget; ShieldMemory::None evaluates the memoryless variant.
/// `overrides` (optional) receives, per start, the expected number of moves in which the
/// shield set the policy's choice aside.
[[nodiscard]] ExactEvaluation evaluate_shielded(const Shield& shield, Defender defender,
                                                ShieldMemory memory = ShieldMemory::Budget,
                                                std::vector<double>* overrides = nullptr);

}  // namespace rookie::krk
