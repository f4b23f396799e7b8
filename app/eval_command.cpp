// `rookie eval`: a KRK strategy exactly over all starts or by the paper's protocol of played
// games, or a grid or taxi policy's greedy steps where it learned or elsewhere. Each result is
// computed into a struct once, then rendered as text or JSON.

#include <chrono>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "board/fen.hpp"
#include "board/pgn.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/analysis.hpp"
#include "experiments/evaluation_json.hpp"
#include "experiments/policies.hpp"
#include "experiments/strategies.hpp"
#include "experiments/tablebase_source.hpp"
#include "ractions/ractions.hpp"
#include "store/rookie_db.hpp"
#include "tablebase/play.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

int fail(ExitCode exit, std::string_view message) {
    fmt::print(stderr, "rookie eval: {}\n", message);
    return code(exit);
}

// ---- KRK, exact ----

// For a learned policy against the random king: where its distance from the optimum comes
// from, when the best r-space policy is stored (rookie rspace optimize).
struct LossReport {
    std::string policy;
    double optimum = 0;
    std::optional<LossSplit> split;
    std::vector<krk::RStateDifference> differences;  // learned vs best, costliest first
};

// The shield the learned strategy played under, with what it did.
struct ShieldReport {
    ShieldMode mode = ShieldMode::Progress;
    int bound_max = 0;              // the proof's cap on any game's length
    double overrides_per_game = 0;  // moves where it set the learned choice aside, per start
};

struct ExactResult {
    std::string strategy;
    Defender defender = Defender::Random;
    ExactEvaluation e;
    double seconds = 0;
    std::optional<ShieldReport> shield;
    std::optional<LossReport> losses;
    std::string policy;  // a learned strategy's stored policy
};

LossReport losses_of(const EvalOptions& o, StrategyContext& ctx, double mean) {
    LossReport l{ctx.learned_name(), ctx.optimum(), std::nullopt, {}};
    store::StoredPolicy stored;
    try {
        stored = load_krk_policy(store::database_path(o.db), std::string(BestRandomPolicy));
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
    return l;
}

std::string_view raction_name(int a) {
    return krk::raction_table()[std::size_t(a)].name;
}

Json to_json(const LossReport& l, const PositionGraph& graph) {
    Json j = {{"policy", l.policy}, {"optimum", l.optimum}};
    if (!l.split) {
        j["rspace_best"] = nullptr;
        return j;
    }
    j["rspace_best"] = l.split->rspace_best;
    j["representation_loss"] = l.split->representation();
    j["learning_loss"] = l.split->learning();
    j["rstates_differing"] = l.differences.size();
    Json rows = Json::array();
    for (std::size_t i = 0; i < l.differences.size() && i < 20; ++i) {
        const auto& d = l.differences[i];
        rows.push_back({{"rstate", d.rstate},
                        {"relations", krk::describe_rstate(d.rstate)},
                        {"learned", raction_name(d.chosen)},
                        {"best", raction_name(d.reference)},
                        {"visit_share", d.visit_share},
                        {"cost", d.cost},
                        {"example", to_fen(graph.white_position(d.example))}});
    }
    j["costliest_differences"] = rows;
    return j;
}

void render_json(const ExactResult& r, const PositionGraph& graph) {
    const ExactEvaluation& e = r.e;
    Json j = evaluation_json(r.strategy, e, r.seconds);
    j["defender"] = to_string(r.defender);
    if (!r.policy.empty()) j["policy"] = r.policy;
    j["shield"] = r.shield ? Json(to_string(r.shield->mode)) : Json(nullptr);
    if (r.shield) {
        j["shield_bound_max"] = r.shield->bound_max;
        j["shield_overrides_per_game"] = r.shield->overrides_per_game;
    }
    if (r.losses) j.update(to_json(*r.losses, graph));
    print_json(j);
}

void render_text(const LossReport& l) {
    fmt::print("  policy             {}\n  the optimum        {:.4f} (expectimax)\n", l.policy,
               l.optimum);
    if (!l.split) {
        fmt::print(
            "  best r-space policy unknown (run 'rookie rspace optimize' to split the "
            "loss)\n");
        return;
    }
    fmt::print(
        "  best r-space policy found {:.4f} (an estimate: representation loss {:.4f}, "
        "learning loss {:.4f})\n",
        l.split->rspace_best, l.split->representation(), l.split->learning());
    if (l.differences.empty()) return;
    fmt::print("  where the learned choices cost most ({} r-states differ):\n",
               l.differences.size());
    for (std::size_t i = 0; i < l.differences.size() && i < 5; ++i) {
        const auto& d = l.differences[i];
        fmt::print("    costs {:.4f}: {} instead of {} in [{}]\n", d.cost, raction_name(d.chosen),
                   raction_name(d.reference), krk::describe_rstate(d.rstate));
    }
}

void render_text(const ExactResult& r) {
    const ExactEvaluation& e = r.e;
    std::string played = r.strategy;
    if (!r.policy.empty())
        played += fmt::format(" (policy {}, shield {})", r.policy,
                              r.shield ? to_string(r.shield->mode) : "none");
    fmt::print("strategy {} against the {} defender, exact over all {} starts\n", played,
               to_string(r.defender), e.starts);
    fmt::print(
        "  mean white moves   {:.4f}  (sd {:.3f} over {})\n", e.mean_white_moves, e.sd_white_moves,
        e.forced_draw_starts ? fmt::format("the {} mated starts: {} forced-draw starts left out",
                                           e.starts - e.forced_draw_starts, e.forced_draw_starts)
                             : std::string("starts"));
    fmt::print("  largest expected   {:.3f}\n", e.max_white_moves);
    fmt::print("  draw probability   {:.6f}\n", e.draw_probability_mean);
    fmt::print("  starts mated surely {}\n", e.mates);
    fmt::print("  forced-draw starts {}\n", e.forced_draw_starts);
    if (r.shield) {
        fmt::print(
            "  shield             {}: no game lasts more than {} moves (the hand-made "
            "proof's cap)\n",
            to_string(r.shield->mode), r.shield->bound_max);
        fmt::print(
            "  learned r-action set aside in {:.3f} moves per game ({:.2f} s, one exact "
            "pass)\n",
            r.shield->overrides_per_game, r.seconds);
    } else {
        fmt::print("  value iteration    at most {} sweeps a component, {} ({:.2f} s)\n", e.sweeps,
                   e.converged ? "converged" : "NOT converged", r.seconds);
    }
    if (r.losses) render_text(*r.losses);
}

int exact(const EvalOptions& o, StrategyContext& ctx, Defender defender, bool learned) {
    const auto start = Clock::now();
    std::vector<double> overrides;
    ExactResult r{
        o.strategy, defender,     evaluate_strategy(o.strategy, ctx, defender, &overrides),
        0,          std::nullopt, std::nullopt};
    r.seconds = seconds_since(start);
    if (learned) r.policy = ctx.learned_name();
    if (shielded(o.strategy, ctx))
        r.shield = ShieldReport{ctx.shield(), ctx.certificate().max_bound(), mean_of(overrides)};
    // The loss split is the bare Q-table's: its greedy choices against the best r-space policy.
    if (learned && defender == Defender::Random && !r.shield)
        r.losses = losses_of(o, ctx, r.e.mean_white_moves);
    if (o.json)
        render_json(r, ctx.graph());
    else
        render_text(r);
    if (!r.e.converged) return fail(ExitCode::Failure, "value iteration did not converge");
    return code(ExitCode::Success);
}

// ---- KRK, the paper's protocol ----

bool write_pgn(const EvalOptions& o, const PlayedGames& g, Defender defender) {
    std::ofstream file(o.pgn);
    for (std::size_t i = 0; i < g.games && file; ++i) {
        PgnGame game;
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

void render_json(const EvalOptions& o, const PlayedGames& g, Defender defender) {
    print_json({{"strategy", o.strategy},
                {"defender", to_string(defender)},
                {"mode", "protocol"},
                {"positions", o.positions},
                {"repeat", o.repeat},
                {"seed", o.seed},
                {"games", g.games},
                {"mates", g.mates},
                {"mean_white_moves", finite_or_null(g.mean_white_moves)},
                {"sd_white_moves", finite_or_null(g.sd_white_moves)},
                {"draw_probability", finite_or_null(g.draw_fraction)},
                {"max_white_moves", g.max_white_moves},
                {"forced_draw_starts", nullptr}});
}

void render_text(const EvalOptions& o, const PlayedGames& g, Defender defender) {
    fmt::print("strategy {} against the {} defender, {} starts x {} (seed {})\n", o.strategy,
               to_string(defender), o.positions, o.repeat, o.seed);
    fmt::print("  games              {}\n", g.games);
    fmt::print("  mates              {}\n", g.mates);
    fmt::print("  mean white moves   {:.3f}  (sd {:.3f})\n", g.mean_white_moves, g.sd_white_moves);
    fmt::print("  longest game       {}\n", g.max_white_moves);
    fmt::print("  draws              {:.4f}\n", g.draw_fraction);
}

int protocol(const EvalOptions& o, const MovePolicy& policy, const Tablebase& tb,
             Defender defender) {
    const PlayedGames g =
        play_protocol(policy, defender, tb, o.positions, o.repeat, o.seed, !o.pgn.empty());
    if (!o.pgn.empty() && !write_pgn(o, g, defender))
        return fail(ExitCode::Data, fmt::format("cannot write '{}'", o.pgn));
    if (o.json)
        render_json(o, g, defender);
    else
        render_text(o, g, defender);
    return code(ExitCode::Success);
}

// ---- KRK on an n x n board (n != 8), exact ----

// The strategies n x n boards have: the learned one bare (the shield's proof is the 8x8
// table's), no expectimax and no played games.
int sized_eval(const EvalOptions& o, int n, Defender defender, bool learned) {
    if (o.positions > 0)
        return fail(ExitCode::Usage, "--positions (played games) is for the 8x8 board only");
    if (o.shield && *o.shield != "none")
        return fail(ExitCode::Usage,
                    fmt::format("--shield {} needs the 8x8 board's proof; on {}x{} the learned "
                                "strategy plays bare (--shield none)",
                                *o.shield, n, n));
    const auto path = store::database_path(o.db);
    std::string policy_name;
    std::unique_ptr<learn::QTable> q;
    if (learned) {
        try {
            const auto policy = load_krk_policy(path, o.policy);
            q = std::make_unique<learn::QTable>(from_policy(policy));
            policy_name = policy.info.name;
        } catch (const std::runtime_error& e) {
            return fail(ExitCode::Data, e.what());
        }
    }
    const sized::SizedTablebase tb = load_sized_tablebase(path, n, o.quiet || o.json);
    const auto start = Clock::now();
    const sized::SizedGraph graph(tb);
    SizedMovePolicy policy;
    if (o.strategy == "random")
        policy = sized_random_policy();
    else if (o.strategy == "manual")
        policy = krk::sized_manual_policy();
    else if (o.strategy == "tablebase")
        policy = sized_tablebase_policy(tb);
    else if (learned)
        policy = krk::sized_learned_policy(*q);
    else
        return fail(ExitCode::Usage,
                    fmt::format("--strategy {} is for the 8x8 board only (on {}x{}: random, "
                                "manual, learned or tablebase)",
                                o.strategy, n, n));
    ExactResult r{o.strategy, defender,     evaluate_exact(graph, policy, defender),
                  0,          std::nullopt, std::nullopt,
                  policy_name};
    r.seconds = seconds_since(start);
    if (o.json) {
        Json j = evaluation_json(r.strategy, r.e, r.seconds);
        j["size"] = n;
        if (learned) {
            j["policy"] = policy_name;
            j["shield"] = "none";
        }
        print_json(j);
    } else {
        fmt::print("on the {}x{} board: ", n, n);
        render_text(r);
    }
    if (!r.e.converged) return fail(ExitCode::Failure, "value iteration did not converge");
    return code(ExitCode::Success);
}

int krk_eval(const EvalOptions& o) {
    const auto defender = parse_defender(o.defender);
    if (!defender) return fail(ExitCode::Usage, fmt::format("unknown defender '{}'", o.defender));
    const StrategyInfo* info = find_strategy(o.strategy);
    if (!info) return fail(ExitCode::Usage, fmt::format("unknown strategy '{}'", o.strategy));
    if (o.environment.size) {
        EnvironmentOptions given;
        given.size = o.environment.size;
        const auto env = spec_of(DomainId::Krk).parse_environment(given);
        if (!env) return fail(ExitCode::Usage, env.error());
        if (env->board_size != 8) try {
                return sized_eval(o, env->board_size, *defender, info->learned);
            } catch (const std::runtime_error& e) {
                return fail(ExitCode::Data, e.what());
            }
    }
    std::optional<ShieldMode> shield;
    if (o.shield) {
        if (!info->learned) return fail(ExitCode::Usage, "--shield applies to --strategy learned");
        shield = parse_shield(*o.shield);
        if (!shield) return fail(ExitCode::Usage, fmt::format("unknown shield '{}'", *o.shield));
    }
    const Tablebase tb = load_tablebase(store::database_path(o.db), o.quiet || o.json);
    StrategyContext ctx(tb);
    ctx.set_policy_source(store::database_path(o.db), o.policy);
    if (shield) ctx.set_shield(*shield);
    std::optional<MovePolicy> policy;
    try {
        policy = make_strategy(o.strategy, ctx);
    } catch (const std::runtime_error& e) {
        return fail(ExitCode::Data, e.what());
    }
    if (o.positions > 0) return protocol(o, *policy, tb, *defender);
    try {
        return exact(o, ctx, *defender, info->learned);
    } catch (const std::runtime_error& e) {
        return fail(ExitCode::Data, e.what());
    }
}

// ---- grid and taxi ----

struct SmallResult {
    const DomainSpec* spec = nullptr;
    store::PolicyRow policy;
    Environment learned_on, played_on;
    std::size_t rstates = 0, pairs = 0;
    Assessment a;
    double seconds = 0;
    std::vector<Path> paths;
};

Json to_json(const std::array<int, 2>& c) {
    return Json::array({c[0], c[1]});
}

Json to_json(const Path& p) {
    Json cells = Json::array();
    for (const auto& c : p.cells) cells.push_back(to_json(c));
    return {{"steps", p.cells.size() - 1},
            {"success", p.success},
            {"goal", to_json(p.goal)},
            {"passenger", p.passenger ? to_json(*p.passenger) : Json(nullptr)},
            {"pickup_step", p.pickup_step < 0 ? Json(nullptr) : Json(p.pickup_step)},
            {"cells", cells},
            {"actions", p.actions}};
}

void render_json(const SmallResult& r) {
    Json paths = Json::array();
    for (const Path& p : r.paths) paths.push_back(to_json(p));
    print_json({{"policy", r.policy.name},
                {"domain", r.spec->name},
                {"learned_on", r.learned_on.label()},
                {"environment", r.played_on.label()},
                {"flat", r.played_on.flat},
                {"episodes", r.policy.episodes},
                {"r_states", r.rstates},
                {"pairs", r.pairs},
                {"method", r.a.method},
                {"starts", r.a.starts},
                {"mean_steps", finite_or_null(r.a.mean)},
                {"optimal_steps", value_or_null(r.a.optimal)},
                {"success_rate", finite_or_null(r.a.success)},
                {"worst_steps", finite_or_null(r.a.worst)},
                {"seconds", r.seconds},
                {"paths", paths}});
}

void render_text(const Path& p, std::size_t i) {
    std::string cells;
    for (const auto& c : p.cells) cells += fmt::format(" ({},{})", c[0], c[1]);
    std::string passenger;
    if (p.passenger)
        passenger =
            fmt::format(", passenger at ({},{}) {}", (*p.passenger)[0], (*p.passenger)[1],
                        p.pickup_step < 0 ? std::string("never picked up")
                                          : fmt::format("picked up at step {}", p.pickup_step));
    fmt::print("  path {}: {} steps, {}, goal ({},{}){}:{}\n", i + 1, p.cells.size() - 1,
               p.success ? "reached" : "not reached", p.goal[0], p.goal[1], passenger, cells);
}

void render_text(const SmallResult& r) {
    const std::string_view domain = r.spec->name;
    fmt::print("policy {} ({} {}{}, {} episodes) on {} {}\n", r.policy.name, domain,
               r.learned_on.label(), r.learned_on.flat ? ", flat" : "", r.policy.episodes, domain,
               r.played_on.label());
    fmt::print("  {:<18} {} over {} {} ({:.3f} s)\n", "evaluated", r.a.method, r.a.starts,
               r.a.method == "exact" ? "starts" : "episodes", r.seconds);
    fmt::print("  {:<18} {:.4f}\n", "mean steps", r.a.mean);
    fmt::print("  {:<18} {:.4f}\n", "optimal steps", r.a.optimal.value_or(0));
    fmt::print("  {:<18} {:.4f}\n", "success rate", r.a.success);
    fmt::print("  {:<18} {:.2f}\n", "worst start", r.a.worst);
    fmt::print("  {:<18} {} {}, {} pairs\n", "learned", r.rstates,
               r.learned_on.flat ? "states" : "r-states", r.pairs);
    for (std::size_t i = 0; i < r.paths.size(); ++i) render_text(r.paths[i], i);
}

// Where to play: as learned, unless the options name another size or variant.
Result<Environment> played_on(const EvalOptions& o, const DomainSpec& spec,
                              const Environment& learned) {
    if (o.given.empty()) return learned;
    EnvironmentOptions options = o.environment;
    options.flat = learned.flat;
    return spec.parse_environment(options);
}

// A grid or taxi policy: its greedy steps where it learned, or on another size or variant
// (no further learning: the relational policy transfers, a flat one cannot).
int small_eval(const EvalOptions& o, const DomainSpec& spec) {
    if (o.positions > 0)
        return fail(
            ExitCode::Usage,
            fmt::format("--positions is the KRK protocol; {} is evaluated exactly", spec.name));
    SmallResult r{&spec, {}, {}, {}, 0, 0, {}, 0, {}};
    store::StoredPolicy stored;
    try {
        stored = load_policy(store::database_path(o.db), o.policy, spec);
    } catch (const std::runtime_error& e) {
        return fail(ExitCode::Data, e.what());
    }
    r.policy = stored.info;
    r.learned_on = *environment_of(stored.info);  // load_policy checked it
    const auto env = played_on(o, spec, r.learned_on);
    if (!env) return fail(ExitCode::Usage, env.error());
    r.played_on = *env;
    if (r.learned_on.flat && !(r.played_on == r.learned_on))
        return fail(
            ExitCode::Usage,
            fmt::format("policy '{}' is flat: its states exist only in {} {}, not in {}",
                        r.policy.name, spec.name, r.learned_on.label(), r.played_on.label()));
    TaskContext context(store::database_path(o.db), o.quiet || o.json);
    std::unique_ptr<Task> task;
    try {
        task = spec.make_task(r.played_on, context);
    } catch (const std::invalid_argument& e) {
        return fail(ExitCode::Usage, e.what());
    }
    const learn::QTable q = from_policy(stored);
    r.rstates = q.rstates();
    r.pairs = q.pairs();
    const auto start = Clock::now();
    r.a = task->assess(q);
    r.seconds = seconds_since(start);
    learn::Rng rng(o.seed);
    r.paths = task->paths(q, o.paths, rng);
    if (o.json)
        render_json(r);
    else
        render_text(r);
    return code(ExitCode::Success);
}

}  // namespace

int run_eval(const EvalOptions& o) {
    const DomainSpec* spec = find_domain(o.domain);
    if (!spec) return fail(ExitCode::Usage, fmt::format("unknown domain '{}'", o.domain));
    if (auto misplaced = misplaced_option(*spec, o.given)) return fail(ExitCode::Usage, *misplaced);
    if (spec->id == DomainId::Krk) return krk_eval(o);
    return small_eval(o, *spec);
}

}  // namespace rookie
