#include "experiments/strategies.hpp"

#include "domains/krk/learned.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/policies.hpp"

namespace rookie {

const PositionGraph& StrategyContext::graph() {
    if (!graph_) graph_ = std::make_unique<PositionGraph>(tb_);
    return *graph_;
}

const Expectimax& StrategyContext::expectimax() {
    if (!expectimax_) expectimax_ = std::make_unique<Expectimax>(graph());
    return *expectimax_;
}

const krk::KrkTables& StrategyContext::tables() {
    if (!tables_) tables_ = std::make_unique<krk::KrkTables>(graph(), tb_);
    return *tables_;
}

double StrategyContext::optimum() {
    if (!optimum_)
        optimum_ =
            evaluate_exact(graph(), expectimax().policy(), Defender::Random).mean_white_moves;
    return *optimum_;
}

const learn::QTable& StrategyContext::learned() {
    if (!learned_) {
        const auto policy = load_krk_policy(policy_db_, policy_name_);
        learned_ = std::make_unique<learn::QTable>(from_rows(policy.q, policy.info.q0));
        learned_name_ = policy.info.name;
    }
    return *learned_;
}

const std::vector<StrategyInfo>& strategies() {
    static const std::vector<StrategyInfo> all = {
        {"random", "a uniformly random legal move"},
        {"manual", "the hand-made strategy: the first applicable r-action with a move"},
        {"learned", "a stored rQ policy (--policy NAME, default the newest): greedy r-action",
         true},
        {"tablebase", "a DTM-optimal move, uniformly among ties"},
        {"expectimax", "the move that minimises expected moves against the random king"},
    };
    return all;
}

const StrategyInfo* find_strategy(std::string_view name) {
    for (const auto& s : strategies())
        if (s.name == name) return &s;
    return nullptr;
}

std::optional<MovePolicy> make_strategy(std::string_view name, StrategyContext& ctx) {
    if (name == "random") return random_policy();
    if (name == "manual") return krk::manual_policy();
    if (name == "learned") return krk::learned_policy(ctx.learned());
    if (name == "tablebase") return tablebase_policy(ctx.tablebase());
    if (name == "expectimax") return ctx.expectimax().policy();
    return std::nullopt;
}

}  // namespace rookie
