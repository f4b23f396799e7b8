#pragma once
// The white strategies that `eval` and `play` (and later `uci`) know by name. Each makes a
// MovePolicy (SizedMovePolicy on an n x n board) for the exact evaluator and for played games;
// adding a strategy means adding a row here, never changing the evaluator.

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/result.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/shield.hpp"
#include "experiments/rspace_scratch.hpp"
#include "rl/qtable.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie {

/// How the learned strategy is kept from looping (domains/krk/shield.hpp): `progress` (every
/// move brings the hand-made proof's bound down; the default), `budget` (the bound may stay
/// while the game is ahead of it; one number of memory) or `none` (the bare greedy policy,
/// which a resisting defender can hold to a draw).
enum class ShieldMode { Progress, Budget, None };

[[nodiscard]] std::string_view to_string(ShieldMode m);
[[nodiscard]] std::optional<ShieldMode> parse_shield(std::string_view name);
[[nodiscard]] const std::vector<std::string>& shield_names();

/// The stored policy the `learned` strategy plays and the shield it plays under: what the 8x8
/// and the n x n strategy contexts share.
class LearnedPolicySource {
  public:
    /// Where the `learned` strategy finds its policy: a database and a name (empty: newest).
    void set_policy_source(std::filesystem::path db, std::string name) {
        policy_db_ = std::move(db);
        policy_name_ = std::move(name);
    }
    /// The learned Q-table, loaded on first use; throws std::runtime_error if unavailable.
    [[nodiscard]] const learn::QTable& learned();
    [[nodiscard]] const std::string& learned_name() const { return learned_name_; }
    /// The representation learned from scratch that the `scratch` strategy plays (the same
    /// source), loaded on first use; throws std::runtime_error if unavailable.
    [[nodiscard]] const StoredScratch& scratch();
    /// Forgets the loaded Q-table and representation: the next use reads them again.
    void forget_learned() {
        learned_.reset();
        learned_name_.clear();
        scratch_.reset();
    }
    /// The shield the `learned` strategy plays under (default progress).
    void set_shield(ShieldMode mode) { shield_mode_ = mode; }
    [[nodiscard]] ShieldMode shield() const { return shield_mode_; }

  private:
    std::filesystem::path policy_db_ = "rookie.db";
    std::string policy_name_, learned_name_;
    std::unique_ptr<learn::QTable> learned_;
    std::unique_ptr<StoredScratch> scratch_;
    ShieldMode shield_mode_ = ShieldMode::Progress;
};

/// What strategies may need on a board (8x8 or n x n), built on first use and shared: the
/// game graph, the KRK tables and the shield from them, one code for both boards.
template <class P>
class BasicStrategyContext : public LearnedPolicySource {
  public:
    using Tablebase = typename BoardTypes<P>::Tablebase;
    using Graph = typename BoardTypes<P>::Graph;

    explicit BasicStrategyContext(const Tablebase& tb) : tb_(tb) {}
    [[nodiscard]] const Tablebase& tablebase() const { return tb_; }
    [[nodiscard]] const Graph& graph();
    /// The r-states, r-actions and replies of every position, tabulated (about a second on
    /// 8x8; shield.hpp gives the n x n costs).
    [[nodiscard]] const krk::BasicKrkTables<P>& tables();
    /// The candidate pool's predicates of every black position (for the `scratch` strategy),
    /// computed on first use (a tenth of a second on 8x8).
    [[nodiscard]] std::span<const std::uint64_t> black_pool();
    /// The hand-made strategy's proof from the tables, computed on first use (a tenth of a
    /// second on 8x8).
    [[nodiscard]] const krk::Certificate& certificate();
    /// The learned policy under the shield from the tables, and its game in play (the
    /// shield's memory).
    [[nodiscard]] const krk::BasicShield<P>& learned_shield();
    [[nodiscard]] krk::BasicShieldedGame<P>& learned_game();
    /// Forgets the learned policy, the shield made from it and its game, and keeps what the
    /// board alone gives (the graph, the tables, the proof): a new game, or another policy or
    /// shield, reads the policy afresh without tabulating the board again. A policy that
    /// make_strategy made from this context reads its Q-table and game, so it must not be
    /// used after this call.
    void forget_policy() {
        forget_learned();
        game_.reset();
        shield_.reset();
    }

  private:
    const Tablebase& tb_;
    std::unique_ptr<Graph> graph_;
    std::unique_ptr<krk::BasicKrkTables<P>> tables_;
    std::unique_ptr<std::vector<std::uint64_t>> black_pool_;
    std::unique_ptr<krk::Certificate> certificate_;
    std::unique_ptr<krk::BasicShield<P>> shield_;
    std::unique_ptr<krk::BasicShieldedGame<P>> game_;
};

extern template class BasicStrategyContext<Position>;
extern template class BasicStrategyContext<sized::Position>;

/// The 8x8 board's: the shared parts, expectimax and the optimum.
class StrategyContext : public BasicStrategyContext<Position> {
  public:
    using BasicStrategyContext::BasicStrategyContext;
    [[nodiscard]] const Expectimax& expectimax();
    /// The optimum against the random king: expectimax's exact mean white moves, evaluated
    /// once.
    [[nodiscard]] double optimum();

  private:
    std::unique_ptr<Expectimax> expectimax_;
    std::optional<double> optimum_;
};

struct StrategyInfo {
    std::string_view name;
    std::string_view description;
    bool learned = false;  // plays a stored policy
    // Commutes with the board's symmetries, so the exact evaluator asks it at one start of
    // each class (tablebase/evaluate.hpp). Expectimax's ties come from floating-point values,
    // which symmetric starts need not share to the last bit. The learned strategy is symmetric
    // bare (its choice is a function of the r-state and the offered r-actions), not under the
    // shield: see policy_symmetry.
    bool symmetric = false;
};

/// How the exact evaluator may ask a strategy: once per symmetry class when it is symmetric
/// (`shielded`: the learned strategy plays under a shield).
[[nodiscard]] PolicySymmetry policy_symmetry(const StrategyInfo& strategy, bool shielded);

/// Every strategy, in the order help texts list them.
[[nodiscard]] const std::vector<StrategyInfo>& strategies();

/// The named strategy; nullptr for a name no strategy has.
[[nodiscard]] const StrategyInfo* find_strategy(std::string_view name);

/// The policy of a named strategy for played games; nullopt for an unknown name. The shielded
/// learned strategy keeps its memory in the context: one game at a time.
[[nodiscard]] std::optional<MovePolicy> make_strategy(std::string_view name, StrategyContext& ctx);

/// Whether the named strategy plays under a shield in this context.
[[nodiscard]] bool shielded(std::string_view name, const LearnedPolicySource& ctx);

/// The learned strategy's shield on an n x n board (n != 8), from its name (nullopt: the
/// default, progress): progress, budget or none, as on 8x8; an unknown name is refused.
[[nodiscard]] Result<ShieldMode> sized_shield(const std::optional<std::string>& name);

/// What strategies may need on an n x n board (n != 8), for `eval --size` and `play --size`:
/// the shared parts (the budget shield from the n x n tables), the progress shield without
/// tables (shield.hpp says why) and expectimax's values.
class SizedStrategyContext : public BasicStrategyContext<sized::Position> {
  public:
    using BasicStrategyContext::BasicStrategyContext;
    /// The progress shield: the hand-made proof on the n x n graph, computed on first use.
    [[nodiscard]] const krk::SizedProgressShield& progress_shield();
    /// The proof the learned strategy's shield plays by: the tables' under the budget shield,
    /// else the progress shield's (the same bounds).
    [[nodiscard]] const krk::Certificate& shield_certificate();
    /// Expectimax's values (sized_expectimax_values), computed on first use.
    [[nodiscard]] const std::vector<double>& expectimax();

  private:
    std::unique_ptr<krk::SizedProgressShield> progress_;
    std::unique_ptr<std::vector<double>> expectimax_;
};

/// The n x n policy of a named strategy, for exact evaluation and played games alike; nullopt
/// for an unknown name. Under the budget shield the learned strategy keeps its memory in the
/// context (one game at a time), as on 8x8: evaluate_strategy evaluates it.
[[nodiscard]] std::optional<SizedMovePolicy> make_strategy(std::string_view name,
                                                           SizedStrategyContext& ctx);

/// A named strategy evaluated exactly over all starts: through evaluate_exact, or for the
/// shielded learned strategy through evaluate_shielded (on the product with its memory), with
/// the expected moves per start in which the shield set the learned choice aside.
[[nodiscard]] ExactEvaluation evaluate_strategy(std::string_view name, StrategyContext& ctx,
                                                Defender defender,
                                                std::vector<double>* overrides = nullptr);
/// The same on an n x n board: the budget shield through evaluate_shielded, every other
/// strategy (the progress shield's too) through evaluate_exact.
[[nodiscard]] ExactEvaluation evaluate_strategy(std::string_view name, SizedStrategyContext& ctx,
                                                Defender defender,
                                                std::vector<double>* overrides = nullptr);

}  // namespace rookie
