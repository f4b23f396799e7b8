#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/policy_source.hpp"
#include "app/small_domains.hpp"
#include "app/strategies.hpp"
#include "app/tablebase_source.hpp"
#include "board/fen.hpp"
#include "board/pgn.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "store/rookie_db.hpp"
#include "tablebase/play.hpp"

namespace rookie {

namespace {

std::string number(double x) {
    return std::isfinite(x) ? fmt::format("{:.6f}", x) : std::string("null");
}

// For a learned policy against the random king: where its distance from the optimum comes
// from. The optimum is expectimax's; the best r-space policy is the stored `best-random`
// (rookie rspace optimize), when there is one.
struct Losses {
    double optimum = 0;
    std::optional<double> rspace_best;
    std::vector<krk::RStateDifference> differences;  // learned vs best, costliest first
};

Losses losses(const EvalOptions& o, StrategyContext& ctx) {
    Losses l;
    l.optimum =
        evaluate_exact(ctx.graph(), ctx.expectimax().policy(), Defender::Random).mean_white_moves;
    try {
        const auto stored = load_krk_policy(store::database_path(o.db), "best-random");
        krk::RSpacePolicy best;
        for (const auto& row : stored.q) best[static_cast<krk::RState>(row.rstate)] = row.raction;
        const krk::KrkTables tables(ctx.graph(), ctx.tablebase());
        l.rspace_best =
            evaluate_exact(ctx.graph(), krk::rspace_move_policy(tables, best), Defender::Random)
                .mean_white_moves;
        const learn::QTable& q = ctx.learned();
        l.differences = krk::compare_to_reference(
            tables, [&](std::uint32_t w) { return krk::learned_choice(q, tables, w); }, best,
            Defender::Random);
    } catch (const std::runtime_error&) {  // no best-random policy stored: not reported
    }
    return l;
}

int exact(const EvalOptions& o, const MovePolicy& policy, StrategyContext& ctx, Defender defender) {
    const auto start = std::chrono::steady_clock::now();
    const ExactEvaluation e = evaluate_exact(ctx.graph(), policy, defender);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string loss_json, loss_text, diff_text;
    if (o.strategy == "learned" && defender == Defender::Random) {
        const Losses l = losses(o, ctx);
        loss_json = fmt::format(",\"policy\":{},\"optimum\":{:.6f}",
                                json_string(ctx.learned_name()), l.optimum);
        loss_text =
            fmt::format("  policy             {}\n  the optimum        {:.4f} (expectimax)\n",
                        ctx.learned_name(), l.optimum);
        if (l.rspace_best) {
            loss_json += fmt::format(
                ",\"rspace_best\":{:.6f},\"representation_loss\":{:.6f},\"learning_loss\":{:.6f}",
                *l.rspace_best, *l.rspace_best - l.optimum, e.mean_white_moves - *l.rspace_best);
            // The r-states where the learned choice costs most against the best r-space policy.
            std::string rows;
            const auto& names = krk::raction_table();
            for (std::size_t i = 0; i < l.differences.size() && i < 20; ++i) {
                const auto& d = l.differences[i];
                rows += fmt::format(
                    "{}{{\"rstate\":{},\"relations\":{},\"learned\":\"{}\",\"best\":\"{}\","
                    "\"visit_share\":{:.6f},\"cost\":{:.6f},\"example\":{}}}",
                    rows.empty() ? "" : ",", d.rstate, json_string(krk::describe_rstate(d.rstate)),
                    names[std::size_t(d.chosen)].name, names[std::size_t(d.reference)].name,
                    d.visit_share, d.cost,
                    json_string(to_fen(ctx.graph().white_position(d.example))));
            }
            loss_json += fmt::format(",\"rstates_differing\":{},\"costliest_differences\":[{}]",
                                     l.differences.size(), rows);
            for (std::size_t i = 0; i < l.differences.size() && i < 5; ++i) {
                const auto& d = l.differences[i];
                diff_text += fmt::format("    costs {:.4f}: {} instead of {} in [{}]\n", d.cost,
                                         names[std::size_t(d.chosen)].name,
                                         names[std::size_t(d.reference)].name,
                                         krk::describe_rstate(d.rstate));
            }
            loss_text += fmt::format(
                "  best r-space policy {:.4f} (representation loss {:.4f}, learning loss {:.4f})\n",
                *l.rspace_best, *l.rspace_best - l.optimum, e.mean_white_moves - *l.rspace_best);
            if (!diff_text.empty())
                loss_text +=
                    fmt::format("  where the learned choices cost most ({} r-states differ):\n{}",
                                l.differences.size(), diff_text);
        } else {
            loss_json += ",\"rspace_best\":null";
            loss_text +=
                "  best r-space policy unknown (run 'rookie rspace optimize' to split the loss)\n";
        }
    }
    if (o.json) {
        fmt::print(
            "{{\"strategy\":{},\"defender\":\"{}\",\"mode\":\"exact\",\"starts\":{},\"mates\":{},"
            "\"mean_white_moves\":{},\"sd_white_moves\":{},\"draw_probability\":{},"
            "\"max_white_moves\":{},\"forced_draw_starts\":{},\"sweeps\":{},\"converged\":{},"
            "\"seconds\":{:.3f}{}}}\n",
            json_string(o.strategy), to_string(defender), e.starts, e.mates,
            number(e.mean_white_moves), number(e.sd_white_moves), number(e.draw_probability_mean),
            number(e.max_white_moves), e.forced_draw_starts, e.sweeps,
            e.converged ? "true" : "false", seconds, loss_json);
    } else {
        fmt::print("strategy {} against the {} defender, exact over all {} starts\n", o.strategy,
                   to_string(defender), e.starts);
        fmt::print("  mean white moves   {:.4f}  (sd {:.3f} over starts{})\n", e.mean_white_moves,
                   e.sd_white_moves, e.forced_draw_starts ? ", forced-draw starts left out" : "");
        fmt::print("  largest expected   {:.3f}\n", e.max_white_moves);
        fmt::print("  draw probability   {:.6f}\n", e.draw_probability_mean);
        fmt::print("  starts mated surely {}\n", e.mates);
        fmt::print("  forced-draw starts {}\n", e.forced_draw_starts);
        fmt::print("  value iteration    {} sweeps, {} ({:.2f} s)\n", e.sweeps,
                   e.converged ? "converged" : "NOT converged", seconds);
        fmt::print("{}", loss_text);
    }
    if (!e.converged) {
        fmt::print(stderr, "rookie eval: value iteration did not converge\n");
        return code(ExitCode::Failure);
    }
    return code(ExitCode::Success);
}

int protocol(const EvalOptions& o, const MovePolicy& policy, const Tablebase& tb,
             Defender defender) {
    const PlayedGames g =
        play_protocol(policy, defender, tb, o.positions, o.repeat, o.seed, !o.pgn.empty());
    if (!o.pgn.empty()) {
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
        if (!file) {
            fmt::print(stderr, "rookie eval: cannot write '{}'\n", o.pgn);
            return code(ExitCode::Data);
        }
    }
    if (o.json) {
        fmt::print(
            "{{\"strategy\":{},\"defender\":\"{}\",\"mode\":\"protocol\",\"positions\":{},"
            "\"repeat\":{},\"seed\":{},\"games\":{},\"mates\":{},\"mean_white_moves\":{},"
            "\"sd_white_moves\":{},\"draw_probability\":{},\"max_white_moves\":{},"
            "\"forced_draw_starts\":null}}\n",
            json_string(o.strategy), to_string(defender), o.positions, o.repeat, o.seed, g.games,
            g.mates, number(g.mean_white_moves), number(g.sd_white_moves), number(g.draw_fraction),
            g.max_white_moves);
    } else {
        fmt::print("strategy {} against the {} defender, {} starts x {} (seed {})\n", o.strategy,
                   to_string(defender), o.positions, o.repeat, o.seed);
        fmt::print("  games              {}\n", g.games);
        fmt::print("  mates              {}\n", g.mates);
        fmt::print("  mean white moves   {:.3f}  (sd {:.3f})\n", g.mean_white_moves,
                   g.sd_white_moves);
        fmt::print("  longest game       {}\n", g.max_white_moves);
        fmt::print("  draws              {:.4f}\n", g.draw_fraction);
    }
    return code(ExitCode::Success);
}

// A grid or taxi policy: its greedy steps where it learned, or on another size or variant
// (no further learning: the relational policy transfers, a flat one cannot).
int small_eval(const EvalOptions& o) {
    if (o.positions > 0) {
        fmt::print(stderr,
                   "rookie eval: --positions is the KRK protocol; {} is evaluated exactly\n",
                   o.domain);
        return code(ExitCode::Usage);
    }
    if ((o.size && o.domain != "grid") || (o.variant && o.domain != "taxi")) {
        fmt::print(stderr, "rookie eval: {} applies to --domain {}\n",
                   o.size ? "--size" : "--variant", o.size ? "grid" : "taxi");
        return code(ExitCode::Usage);
    }
    store::StoredPolicy stored;
    try {
        stored = load_small_policy(store::database_path(o.db), o.policy, o.domain);
    } catch (const std::runtime_error& e) {
        fmt::print(stderr, "rookie eval: {}\n", e.what());
        return code(ExitCode::Data);
    } catch (const std::invalid_argument& e) {  // a stored environment this rookie cannot make
        fmt::print(stderr, "rookie eval: {}\n", e.what());
        return code(ExitCode::Data);
    }
    const bool flat = is_flat(stored.info);
    const std::string learned_on = stored.info.defender;
    std::unique_ptr<SmallDomain> domain;
    try {
        domain = SmallDomain::make(o.domain, o.size.value_or(o.variant.value_or(learned_on)), flat);
    } catch (const std::invalid_argument& e) {
        fmt::print(stderr, "rookie eval: {}\n", e.what());
        return code(ExitCode::Usage);
    }
    if (flat && domain->environment() != learned_on) {
        fmt::print(stderr,
                   "rookie eval: policy '{}' is flat: its states exist only in {} {}, not in {}\n",
                   stored.info.name, o.domain, learned_on, domain->environment());
        return code(ExitCode::Usage);
    }
    const learn::QTable q = from_rows(stored.q, stored.info.q0);
    const auto start = std::chrono::steady_clock::now();
    const SmallEvaluation e = domain->evaluate(q, o.seed);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    learn::Rng rng(o.seed);
    const std::vector<Path> paths = domain->paths(q, o.paths, rng);
    if (o.json) {
        std::string list;
        auto cell = [](const std::array<int, 2>& c) { return fmt::format("[{},{}]", c[0], c[1]); };
        for (const Path& p : paths) {
            std::string cells;
            for (const auto& c : p.cells) cells += (cells.empty() ? "" : ",") + cell(c);
            std::string actions;
            for (const auto& a : p.actions) actions += (actions.empty() ? "\"" : ",\"") + a + "\"";
            list += fmt::format(
                "{}{{\"steps\":{},\"success\":{},\"goal\":{},\"passenger\":{},\"pickup_step\":{},"
                "\"cells\":[{}],\"actions\":[{}]}}",
                list.empty() ? "" : ",", p.cells.size() - 1, p.success ? "true" : "false",
                cell(p.goal), p.passenger ? cell(*p.passenger) : "null",
                p.pickup_step < 0 ? "null" : std::to_string(p.pickup_step), cells, actions);
        }
        fmt::print(
            "{{\"policy\":{},\"domain\":\"{}\",\"learned_on\":{},\"environment\":{},\"flat\":{},"
            "\"episodes\":{},\"r_states\":{},\"pairs\":{},\"method\":\"{}\",\"starts\":{},"
            "\"mean_steps\":{},\"optimal_steps\":{},\"success_rate\":{},\"worst_steps\":{},"
            "\"seconds\":{:.3f},\"paths\":[{}]}}\n",
            json_string(stored.info.name), o.domain, json_string(learned_on),
            json_string(domain->environment()), flat ? "true" : "false", stored.info.episodes,
            q.rstates(), q.pairs(), e.method, e.starts, number(e.mean_steps),
            number(e.optimal_steps), number(e.success_rate), number(e.worst_steps), seconds, list);
        return code(ExitCode::Success);
    }
    fmt::print("policy {} ({} {}{}, {} episodes) on {} {}\n", stored.info.name, o.domain,
               learned_on, flat ? ", flat" : "", stored.info.episodes, o.domain,
               domain->environment());
    fmt::print("  {:<18} {} over {} {} ({:.3f} s)\n", "evaluated", e.method, e.starts,
               e.method == "exact" ? "starts" : "episodes", seconds);
    fmt::print("  {:<18} {:.4f}\n", "mean steps", e.mean_steps);
    fmt::print("  {:<18} {:.4f}\n", "optimal steps", e.optimal_steps);
    fmt::print("  {:<18} {:.4f}\n", "success rate", e.success_rate);
    fmt::print("  {:<18} {:.2f}\n", "worst start", e.worst_steps);
    fmt::print("  {:<18} {} {}, {} pairs\n", "learned", q.rstates(), flat ? "states" : "r-states",
               q.pairs());
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const Path& p = paths[i];
        std::string cells;
        for (const auto& c : p.cells) cells += fmt::format(" ({},{})", c[0], c[1]);
        fmt::print("  path {}: {} steps, {}, goal ({},{}){}:{}\n", i + 1, p.cells.size() - 1,
                   p.success ? "reached" : "not reached", p.goal[0], p.goal[1],
                   p.passenger
                       ? fmt::format(
                             ", passenger at ({},{}) {}", (*p.passenger)[0], (*p.passenger)[1],
                             p.pickup_step < 0 ? std::string("never picked up")
                                               : fmt::format("picked up at step {}", p.pickup_step))
                       : "",
                   cells);
    }
    return code(ExitCode::Success);
}

}  // namespace

int run_eval(const EvalOptions& o) {
    if (o.domain != "krk") return small_eval(o);
    const Tablebase tb = load_tablebase(store::database_path(o.db), o.quiet || o.json);
    StrategyContext ctx(tb);
    ctx.set_policy_source(store::database_path(o.db), o.policy);
    std::optional<MovePolicy> policy;
    try {
        policy = make_strategy(o.strategy, ctx);
    } catch (const std::runtime_error& e) {
        fmt::print(stderr, "rookie eval: {}\n", e.what());
        return code(ExitCode::Data);
    }
    if (!policy) {
        fmt::print(stderr, "rookie eval: unknown strategy '{}'\n", o.strategy);
        return code(ExitCode::Usage);
    }
    const Defender defender = o.defender == "optimal" ? Defender::Optimal : Defender::Random;
    if (o.positions > 0) return protocol(o, *policy, tb, defender);
    return exact(o, *policy, ctx, defender);
}

}  // namespace rookie
