#pragma once
// The white strategies that `eval` (and later `play` and `uci`) know by name. Each makes a
// MovePolicy for the exact evaluator and for played games; adding a strategy means adding a
// row here, never changing the evaluator.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tablebase/evaluate.hpp"

namespace rookie {

/// What strategies may need, built on first use and shared.
class StrategyContext {
  public:
    explicit StrategyContext(const Tablebase& tb) : tb_(tb) {}
    [[nodiscard]] const Tablebase& tablebase() const { return tb_; }
    [[nodiscard]] const PositionGraph& graph();
    [[nodiscard]] const Expectimax& expectimax();

  private:
    const Tablebase& tb_;
    std::unique_ptr<PositionGraph> graph_;
    std::unique_ptr<Expectimax> expectimax_;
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
