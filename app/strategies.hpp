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

  private:
    const Tablebase& tb_;
    std::unique_ptr<PositionGraph> graph_;
    std::unique_ptr<Expectimax> expectimax_;
    std::filesystem::path policy_db_ = "rookie.db";
    std::string policy_name_, learned_name_;
    std::unique_ptr<learn::QTable> learned_;
};

struct StrategyInfo {
    std::string_view name;
    std::string_view description;
};

/// Every strategy, in the order help texts list them.
[[nodiscard]] const std::vector<StrategyInfo>& strategies();

/// The policy of a named strategy; nullopt for an unknown name.
[[nodiscard]] std::optional<MovePolicy> make_strategy(std::string_view name, StrategyContext& ctx);

}  // namespace rookie
