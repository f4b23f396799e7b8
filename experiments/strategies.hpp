#pragma once
// The white strategies that `eval` (and later `play` and `uci`) know by name. Each makes a
// MovePolicy for the exact evaluator and for played games; adding a strategy means adding a
// row here, never changing the evaluator.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "domains/krk/domain.hpp"
#include "learner/qtable.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie {

/// What strategies may need, built on first use and shared.
class StrategyContext {
  public:
    explicit StrategyContext(const Tablebase& tb) : tb_(tb) {}
    /// Where the `learned` strategy finds its policy: a database and a name (empty: newest).
    void set_policy_source(std::filesystem::path db, std::string name) {
        policy_db_ = std::move(db);
        policy_name_ = std::move(name);
    }
    /// The learned Q-table, loaded on first use; throws std::runtime_error if unavailable.
    [[nodiscard]] const learn::QTable& learned();
    [[nodiscard]] const std::string& learned_name() const { return learned_name_; }
    [[nodiscard]] const Tablebase& tablebase() const { return tb_; }
    [[nodiscard]] const PositionGraph& graph();
    [[nodiscard]] const Expectimax& expectimax();
    /// The r-states, r-actions and replies of every position, tabulated (about a second).
    [[nodiscard]] const krk::KrkTables& tables();
    /// The optimum against the random king: expectimax's exact mean white moves, evaluated
    /// once.
    [[nodiscard]] double optimum();

  private:
    const Tablebase& tb_;
    std::unique_ptr<PositionGraph> graph_;
    std::unique_ptr<Expectimax> expectimax_;
    std::unique_ptr<krk::KrkTables> tables_;
    std::optional<double> optimum_;
    std::filesystem::path policy_db_ = "rookie.db";
    std::string policy_name_, learned_name_;
    std::unique_ptr<learn::QTable> learned_;
};

struct StrategyInfo {
    std::string_view name;
    std::string_view description;
    bool learned = false;  // plays a stored policy
};

/// Every strategy, in the order help texts list them.
[[nodiscard]] const std::vector<StrategyInfo>& strategies();

/// The named strategy; nullptr for a name no strategy has.
[[nodiscard]] const StrategyInfo* find_strategy(std::string_view name);

/// The policy of a named strategy; nullopt for an unknown name.
[[nodiscard]] std::optional<MovePolicy> make_strategy(std::string_view name, StrategyContext& ctx);

}  // namespace rookie
