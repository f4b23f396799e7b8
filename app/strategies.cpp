#include "app/strategies.hpp"

#include "domains/krk/policies.hpp"

namespace rookie {

const PositionGraph& StrategyContext::graph() {
    if (!graph_) graph_ = std::make_unique<PositionGraph>(tb_);
    return *graph_;
}

const Expectimax& StrategyContext::expectimax() {
    if (!expectimax_) expectimax_ = std::make_unique<Expectimax>(graph());
    return *expectimax_;
}

const std::vector<StrategyInfo>& strategies() {
    static const std::vector<StrategyInfo> all = {
        {"random", "a uniformly random legal move"},
        {"manual", "the hand-made strategy: the first applicable r-action with a move"},
        {"tablebase", "a DTM-optimal move, uniformly among ties"},
        {"expectimax", "the move that minimises expected moves against the random king"},
    };
    return all;
}

std::optional<MovePolicy> make_strategy(std::string_view name, StrategyContext& ctx) {
    if (name == "random") return random_policy();
    if (name == "manual") return krk::manual_policy();
    if (name == "tablebase") return tablebase_policy(ctx.tablebase());
    if (name == "expectimax") return ctx.expectimax().policy();
    return std::nullopt;
}

}  // namespace rookie
