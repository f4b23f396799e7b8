#include "experiments/strategies.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "base/enum_names.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/policies.hpp"

namespace rookie {

template <class P>
auto BasicStrategyContext<P>::graph() -> const Graph& {
    if (!graph_) graph_ = std::make_unique<Graph>(tb_);
    return *graph_;
}

template <class P>
const krk::BasicKrkTables<P>& BasicStrategyContext<P>::tables() {
    if (!tables_) tables_ = std::make_unique<krk::BasicKrkTables<P>>(graph(), tb_);
    return *tables_;
}

template <class P>
std::span<const std::uint64_t> BasicStrategyContext<P>::black_pool() {
    if (!black_pool_)
        black_pool_ = std::make_unique<std::vector<std::uint64_t>>(krk::black_pool_masks(graph()));
    return *black_pool_;
}

template <class P>
const krk::Certificate& BasicStrategyContext<P>::certificate() {
    if (!certificate_) certificate_ = std::make_unique<krk::Certificate>(tables());
    return *certificate_;
}

template <class P>
const krk::BasicShield<P>& BasicStrategyContext<P>::learned_shield() {
    if (!shield_) {
        // The policy first: a missing one is reported before the tables are built.
        const learn::QTable& q = learned();
        shield_ = std::make_unique<krk::BasicShield<P>>(tables(), certificate(),
                                                        krk::learned_choices(q, tables()));
    }
    return *shield_;
}

namespace {

krk::ShieldMemory memory_of(ShieldMode mode) {
    return mode == ShieldMode::Budget ? krk::ShieldMemory::Budget : krk::ShieldMemory::None;
}

}  // namespace

template <class P>
krk::BasicShieldedGame<P>& BasicStrategyContext<P>::learned_game() {
    if (!game_)
        game_ = std::make_unique<krk::BasicShieldedGame<P>>(learned_shield(), memory_of(shield()));
    return *game_;
}

template class BasicStrategyContext<Position>;
template class BasicStrategyContext<sized::Position>;

const Expectimax& StrategyContext::expectimax() {
    if (!expectimax_) expectimax_ = std::make_unique<Expectimax>(graph());
    return *expectimax_;
}

double StrategyContext::optimum() {
    if (!optimum_)
        optimum_ =
            evaluate_exact(graph(), expectimax().policy(), Defender::Random).mean_white_moves;
    return *optimum_;
}

const learn::QTable& LearnedPolicySource::learned() {
    if (!learned_) {
        const auto policy = load_krk_policy(policy_db_, policy_name_);
        learned_ = std::make_unique<learn::QTable>(from_policy(policy));
        learned_name_ = policy.info.name;
    }
    return *learned_;
}

const StoredScratch& LearnedPolicySource::scratch() {
    if (!scratch_)
        scratch_ = std::make_unique<StoredScratch>(load_scratch(policy_db_, policy_name_));
    return *scratch_;
}

namespace {

constexpr EnumName<ShieldMode> ShieldNames[] = {
    {ShieldMode::Progress, "progress"}, {ShieldMode::Budget, "budget"}, {ShieldMode::None, "none"}};

}  // namespace

std::string_view to_string(ShieldMode m) {
    return name_of(ShieldNames, m);
}

std::optional<ShieldMode> parse_shield(std::string_view name) {
    return value_of(ShieldNames, name);
}

const std::vector<std::string>& shield_names() {
    static const std::vector<std::string> names = names_of(ShieldNames);
    return names;
}

const std::vector<StrategyInfo>& strategies() {
    static const std::vector<StrategyInfo> all = {
        {"random", "a uniformly random legal move", false, true},
        {"manual", "the hand-made strategy: the first applicable r-action with a move", false,
         true},
        {"learned",
         "a stored rQ policy (--policy NAME, default the newest): greedy r-action, under the "
         "shield (--shield)",
         true},
        {"scratch",
         "a stored representation learned from scratch (rspace scratch --name; --policy NAME, "
         "default the newest): the moves into its least-valued leaf, bare",
         false, true},
        {"tablebase", "a DTM-optimal move, uniformly among ties", false, true},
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
    if (name == "learned" && !shielded(name, ctx))
        return krk::learned_policy(ctx.learned(), ctx.tables());
    if (name == "learned") {
        krk::ShieldedGame* game = &ctx.learned_game();
        return [game](const Position& p, MoveDistribution& out) { game->moves(p, out); };
    }
    if (name == "tablebase") return tablebase_policy(ctx.tablebase());
    if (name == "expectimax") return ctx.expectimax().policy();
    if (name == "scratch") {
        // The policy first: a missing one is reported before the pool is tabulated.
        const krk::ScratchPolicy& learned = ctx.scratch().policy;
        return krk::scratch_move_policy(ctx.graph(), ctx.black_pool(), learned);
    }
    return std::nullopt;
}

}  // namespace rookie

namespace rookie {

bool shielded(std::string_view name, const LearnedPolicySource& ctx) {
    return name == "learned" && ctx.shield() != ShieldMode::None;
}

ExactEvaluation evaluate_strategy(std::string_view name, StrategyContext& ctx, Defender defender,
                                  std::vector<double>* overrides) {
    if (shielded(name, ctx))
        return krk::evaluate_shielded(ctx.learned_shield(), defender, memory_of(ctx.shield()),
                                      overrides);
    const auto policy = make_strategy(name, ctx);
    if (!policy) throw std::invalid_argument("unknown strategy '" + std::string(name) + "'");
    return evaluate_exact(ctx.graph(), *policy, defender,
                          policy_symmetry(*find_strategy(name), false));
}

PolicySymmetry policy_symmetry(const StrategyInfo& strategy, bool shielded) {
    const bool symmetric = strategy.symmetric || (strategy.learned && !shielded);
    return symmetric ? PolicySymmetry::Symmetric : PolicySymmetry::None;
}

}  // namespace rookie

// ---- n x n ----

namespace rookie {

Result<ShieldMode> sized_shield(const std::optional<std::string>& name) {
    const auto mode = name ? parse_shield(*name) : ShieldMode::Progress;
    if (!mode) return Error{fmt::format("unknown shield '{}'", *name)};
    return *mode;
}

const krk::SizedProgressShield& SizedStrategyContext::progress_shield() {
    if (!progress_) progress_ = std::make_unique<krk::SizedProgressShield>(graph());
    return *progress_;
}

const krk::Certificate& SizedStrategyContext::shield_certificate() {
    return shield() == ShieldMode::Budget ? certificate() : progress_shield().certificate();
}

const std::vector<double>& SizedStrategyContext::expectimax() {
    if (!expectimax_)
        expectimax_ = std::make_unique<std::vector<double>>(sized_expectimax_values(graph()));
    return *expectimax_;
}

std::optional<SizedMovePolicy> make_strategy(std::string_view name, SizedStrategyContext& ctx) {
    if (name == "random") return sized_random_policy();
    if (name == "manual") return krk::sized_manual_policy();
    if (name == "tablebase") return sized_tablebase_policy(ctx.tablebase());
    if (name == "expectimax") return sized_expectimax_policy(ctx.graph(), ctx.expectimax());
    if (name == "scratch") {
        const krk::ScratchPolicy& learned = ctx.scratch().policy;
        return krk::scratch_move_policy(ctx.graph(), ctx.black_pool(), learned);
    }
    if (name == "learned") {
        // The policy first: a missing one is reported before the shield's proof is computed.
        const learn::QTable& q = ctx.learned();
        if (ctx.shield() == ShieldMode::None) return krk::sized_learned_policy(q);
        if (ctx.shield() == ShieldMode::Progress) return ctx.progress_shield().policy(q);
        krk::SizedShieldedGame* game = &ctx.learned_game();
        return
            [game](const sized::Position& p, SizedMoveDistribution& out) { game->moves(p, out); };
    }
    return std::nullopt;
}

ExactEvaluation evaluate_strategy(std::string_view name, SizedStrategyContext& ctx,
                                  Defender defender, std::vector<double>* overrides) {
    if (name == "learned" && ctx.shield() == ShieldMode::Budget)
        return krk::evaluate_shielded(ctx.learned_shield(), defender, krk::ShieldMemory::Budget,
                                      overrides);
    const auto policy = make_strategy(name, ctx);
    if (!policy) throw std::invalid_argument("unknown strategy '" + std::string(name) + "'");
    return evaluate_exact(ctx.graph(), *policy, defender,
                          policy_symmetry(*find_strategy(name), shielded(name, ctx)));
}

}  // namespace rookie
