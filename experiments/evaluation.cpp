#include "experiments/evaluation.hpp"

#include <chrono>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "base/stopwatch.hpp"
#include "board/fen.hpp"
#include "board/pgn.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/policies.hpp"
#include "experiments/self_play.hpp"
#include "experiments/tablebase_source.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

// ---- KRK, exact ----

LossReport losses_of(const std::filesystem::path& db, StrategyContext& ctx, double mean) {
    LossReport l{ctx.learned_name(), ctx.optimum(), std::nullopt, {}, {}};
    store::StoredPolicy stored;
    try {
        stored = load_krk_policy(db, std::string(BestRandomPolicy));
    } catch (const std::runtime_error&) {  // no best r-space policy stored: no split
        return l;
    }
    const krk::RSpacePolicy best = rspace_policy_of(stored);
    const krk::KrkTables& tables = ctx.tables();
    const double best_mean =
        evaluate_exact(ctx.graph(), krk::rspace_move_policy(tables, best), Defender::Random)
            .mean_white_moves;
    l.split = LossSplit{l.optimum, best_mean, mean};
    const learn::QTable& q = ctx.learned();
    l.differences = krk::compare_to_reference(
        tables, [&](std::uint32_t w) { return krk::learned_choice(q, tables, w); }, best,
        Defender::Random);
    // The graph stays behind with the context: each example start leaves as a FEN.
    for (const auto& d : l.differences)
        l.examples.push_back(to_fen(ctx.graph().white_position(d.example)));
    return l;
}

KrkExactResult exact(const EvaluationOptions& o, const std::filesystem::path& db,
                     StrategyContext& ctx, Defender defender, bool learned) {
    const auto start = Clock::now();
    std::vector<double> overrides;
    KrkExactResult r{o.strategy, defender, evaluate_strategy(o.strategy, ctx, defender, &overrides),
                     0,          {},       {},
                     {}};
    r.seconds = seconds_since(start);
    if (learned) r.policy = ctx.learned_name();
    if (shielded(o.strategy, ctx))
        r.shield = ShieldReport{ctx.shield(), ctx.certificate().max_bound(), mean_of(overrides)};
    // The loss split is the bare Q-table's: its greedy choices against the best r-space policy.
    if (learned && defender == Defender::Random && !r.shield)
        r.losses = losses_of(db, ctx, r.e.mean_white_moves);
    return r;
}

// ---- KRK, the paper's protocol ----

// The games of either board, each with its start's FEN (and, on n x n, the Variant tag).
template <class P>
bool write_pgn(const EvaluationOptions& o, const BasicPlayedGames<P>& g, Defender defender) {
    std::ofstream file(o.pgn);
    for (std::size_t i = 0; i < g.games && file; ++i) {
        BasicPgnGame<P, typename BoardTypes<P>::Move> game;
        game.event = "rookie eval";
        game.round = std::to_string(i + 1);
        game.white = "rookie " + o.strategy;
        game.black = std::string(to_string(defender)) + " defender";
        game.result = g.mated[i] ? "1-0" : "1/2-1/2";
        game.start = g.starts[i];
        game.moves = g.moves[i];
        file << to_pgn(game) << "\n";
    }
    return static_cast<bool>(file);
}

// The protocol on P's board of `size` (the table's).
template <class P>
Evaluation protocol(const EvaluationOptions& o, const typename BoardTypes<P>::Policy& policy,
                    const typename BoardTypes<P>::Tablebase& tb, Defender defender, int size) {
    KrkProtocolResult r{o.strategy, defender, o.positions, o.repeat, o.seed, {}, size};
    const auto games =
        play_protocol<P>(policy, defender, tb, o.positions, o.repeat, o.seed, !o.pgn.empty());
    if (!o.pgn.empty() && !write_pgn(o, games, defender))
        return Refusal::data(fmt::format("cannot write '{}'", o.pgn));
    r.games = games;
    return r;
}

// ---- KRK on an n x n board (n != 8) ----

// Every strategy on n x n, exactly over all starts or by the paper's protocol.
Evaluation sized_eval(const EvaluationOptions& o, const std::filesystem::path& db, bool quiet,
                      int n, Defender defender, bool learned) {
    if (o.shield && !learned) return Refusal::usage("--shield applies to --strategy learned");
    const auto shield = sized_shield(o.shield);
    if (!shield) return Refusal::usage(shield.error());
    // The policy before the tablebase: a missing one is reported before a table is built.
    try {
        if (learned) (void)load_krk_policy(db, o.policy);
        if (o.strategy == "scratch") (void)load_scratch(db, o.policy);
    } catch (const std::runtime_error& e) {
        return Refusal::data(e.what());
    }
    const sized::SizedTablebase tb = load_sized_tablebase(db, n, quiet);
    SizedStrategyContext ctx(tb);
    ctx.set_policy_source(db, o.policy);
    ctx.set_shield(*shield);
    if (learned) (void)ctx.learned();
    const auto start = Clock::now();
    if (o.positions > 0)
        return protocol<sized::Position>(o, *make_strategy(o.strategy, ctx), tb, defender, n);
    std::vector<double> overrides;
    KrkExactResult r{o.strategy,
                     defender,
                     evaluate_strategy(o.strategy, ctx, defender, &overrides),
                     0,
                     {},
                     {},
                     learned ? ctx.learned_name() : "",
                     n};
    // The overrides figure comes from the budget shield's own exact pass only.
    if (shielded(o.strategy, ctx))
        r.shield = ShieldReport{
            *shield, ctx.shield_certificate().max_bound(),
            overrides.empty() ? std::nullopt : std::optional<double>(mean_of(overrides))};
    r.seconds = seconds_since(start);
    return r;
}

// ---- KRK against a stored defender ----

constexpr std::string_view FixedPrefix = "policy:";

// A strategy exactly against a stored defender on graph g, beside the optimal defender.
template <class Graph, class Context>
KrkExactResult against_fixed(const EvaluationOptions& o, const Graph& g, Context& ctx,
                             const StoredDefender& d, bool learned) {
    const auto start = Clock::now();
    const auto policy = make_strategy(o.strategy, ctx);
    KrkExactResult r{.strategy = o.strategy,
                     .defender = Defender::Policy,
                     .e = evaluate_exact(g, *policy, defender_choice(g, d)),
                     .policy = learned ? ctx.learned_name() : "",
                     .size = g.size()};
    r.fixed = FixedDefenderReport{d.name, d.opponent,
                                  evaluate_exact(g, *policy, Defender::Optimal).forced_draw_starts};
    r.seconds = seconds_since(start);
    return r;
}

// `--defender policy:NAME`: exact only, the learned strategy bare or under the progress shield.
Evaluation fixed_eval(const EvaluationOptions& o, const std::filesystem::path& db, bool quiet,
                      int n, bool learned) {
    if (o.positions > 0)
        return Refusal::usage("--defender policy:NAME is evaluated exactly (no --positions)");
    std::optional<ShieldMode> shield;
    if (o.shield) {
        if (!learned) return Refusal::usage("--shield applies to --strategy learned");
        shield = parse_shield(*o.shield);
        if (!shield) return Refusal::usage(fmt::format("unknown shield '{}'", *o.shield));
        if (*shield == ShieldMode::Budget)
            return Refusal::usage("--shield budget does not go with --defender policy:NAME");
    }
    const std::string name = o.defender.substr(FixedPrefix.size());
    if (name.empty()) return Refusal::usage("--defender policy: needs a name (policy:NAME)");
    try {
        const StoredDefender d = load_defender(db, name);
        if (d.size != n)
            return Refusal::data(fmt::format("defender '{}' learned on {}x{}, not {}x{}", name,
                                             d.size, d.size, n, n));
        if (learned) (void)load_krk_policy(db, o.policy);
        if (o.strategy == "scratch") (void)load_scratch(db, o.policy);
        if (n == 8) {
            const Tablebase tb = load_tablebase(db, quiet);
            StrategyContext ctx(tb);
            ctx.set_policy_source(db, o.policy);
            if (shield) ctx.set_shield(*shield);
            return against_fixed(o, ctx.graph(), ctx, d, learned);
        }
        const sized::SizedTablebase tb = load_sized_tablebase(db, n, quiet);
        SizedStrategyContext ctx(tb);
        ctx.set_policy_source(db, o.policy);
        if (shield) ctx.set_shield(*shield);
        return against_fixed(o, ctx.graph(), ctx, d, learned);
    } catch (const std::runtime_error& e) {
        return Refusal::data(e.what());
    }
}

// The board size asked for (8 unless --size says otherwise), or why it is refused.
Result<int> board_size(const EvaluationOptions& o) {
    if (!o.environment.size) return 8;
    EnvironmentOptions given;
    given.size = o.environment.size;
    const auto env = spec_of(DomainId::Krk).parse_environment(given);
    if (!env) return Error{env.error()};
    return env->board_size;
}

Evaluation krk_eval(const EvaluationOptions& o, const std::filesystem::path& db, bool quiet) {
    const StrategyInfo* info = find_strategy(o.strategy);
    if (!info) return Refusal::usage(fmt::format("unknown strategy '{}'", o.strategy));
    const auto size = board_size(o);
    if (!size) return Refusal::usage(size.error());
    if (o.defender.starts_with(FixedPrefix)) return fixed_eval(o, db, quiet, *size, info->learned);
    const auto defender = parse_defender(o.defender);
    if (!defender)
        return Refusal::usage(
            fmt::format("unknown defender '{}' (random, optimal or policy:NAME)", o.defender));
    if (*size != 8) try {
            return sized_eval(o, db, quiet, *size, *defender, info->learned);
        } catch (const std::runtime_error& e) {
            return Refusal::data(e.what());
        }
    std::optional<ShieldMode> shield;
    if (o.shield) {
        if (!info->learned) return Refusal::usage("--shield applies to --strategy learned");
        shield = parse_shield(*o.shield);
        if (!shield) return Refusal::usage(fmt::format("unknown shield '{}'", *o.shield));
    }
    if (o.strategy == "scratch") try {  // the policy before the tablebase, as sized_eval
            (void)load_scratch(db, o.policy);
        } catch (const std::runtime_error& e) {
            return Refusal::data(e.what());
        }
    const Tablebase tb = load_tablebase(db, quiet);
    StrategyContext ctx(tb);
    ctx.set_policy_source(db, o.policy);
    if (shield) ctx.set_shield(*shield);
    std::optional<MovePolicy> policy;
    try {
        policy = make_strategy(o.strategy, ctx);
    } catch (const std::runtime_error& e) {
        return Refusal::data(e.what());
    }
    if (o.positions > 0) return protocol<Position>(o, *policy, tb, *defender, 8);
    try {
        return exact(o, db, ctx, *defender, info->learned);
    } catch (const std::runtime_error& e) {
        return Refusal::data(e.what());
    }
}

// ---- grid and taxi ----

// Where to play: as learned, unless the options name another size or variant.
Result<Environment> played_on(const EvaluationOptions& o, const DomainSpec& spec,
                              const Environment& learned) {
    if (o.given.empty()) return learned;
    EnvironmentOptions options = o.environment;
    options.flat = learned.flat;
    return spec.parse_environment(options);
}

// A grid or taxi policy: its greedy steps where it learned, or on another size or variant
// (no further learning: the relational policy transfers, a flat one cannot).
Evaluation small_eval(const EvaluationOptions& o, const std::filesystem::path& db, bool quiet,
                      const DomainSpec& spec) {
    if (o.positions > 0)
        return Refusal::usage(
            fmt::format("--positions is the KRK protocol; {} is evaluated exactly", spec.name));
    GreedyResult r{&spec, {}, {}, {}, 0, 0, {}, 0, {}};
    store::StoredPolicy stored;
    try {
        stored = load_policy(db, o.policy, spec);
    } catch (const std::runtime_error& e) {
        return Refusal::data(e.what());
    }
    r.policy = stored.info;
    r.learned_on = *environment_of(stored.info);  // load_policy checked it
    const auto env = played_on(o, spec, r.learned_on);
    if (!env) return Refusal::usage(env.error());
    r.played_on = *env;
    if (r.learned_on.flat && !(r.played_on == r.learned_on))
        return Refusal::usage(
            fmt::format("policy '{}' is flat: its states exist only in {} {}, not in {}",
                        r.policy.name, spec.name, r.learned_on.label(), r.played_on.label()));
    TaskContext context(db, quiet);
    std::unique_ptr<Task> task;
    try {
        task = spec.make_task(r.played_on, context);
    } catch (const std::invalid_argument& e) {
        return Refusal::usage(e.what());
    }
    const learn::QTable q = from_policy(stored);
    r.rstates = q.rstates();
    r.pairs = q.pairs();
    const auto start = Clock::now();
    r.a = task->assess(q);
    r.seconds = seconds_since(start);
    learn::Rng rng(o.seed);
    r.paths = task->paths(q, o.paths, rng);
    return r;
}

}  // namespace

Evaluation evaluate(const EvaluationOptions& o, const std::filesystem::path& db, bool quiet) {
    const DomainSpec* spec = find_domain(o.domain);
    if (!spec) return Refusal::usage(fmt::format("unknown domain '{}'", o.domain));
    if (auto misplaced = misplaced_option(*spec, o.given)) return Refusal::usage(*misplaced);
    if (spec->id == DomainId::Krk) return krk_eval(o, db, quiet);
    return small_eval(o, db, quiet, *spec);
}

}  // namespace rookie
