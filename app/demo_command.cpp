#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/policy_source.hpp"
#include "app/strategies.hpp"
#include "app/tablebase_source.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "learner/train.hpp"
#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

// `rookie demo` grows with the project. Today: the tablebase built (or reused) in rookie.db,
// the hand-made, tablebase and expectimax strategies evaluated exactly, and three rQ-learning
// runs of 5,000 games for each step-size schedule and the best r-space policy by policy
// iteration (all stored as policies), beside the paper's and REFERENCE.md's figures. Still to
// come: grid and taxi, the report.
int run_demo() {
    const auto path = store::database_path(std::nullopt);
    auto db = store::open_for_writing(path);
    if (store::read_tablebase(db)) {
        fmt::print("tablebase: reusing the one stored in '{}'\n", path.string());
    } else {
        RetrogradeTimings t;
        const Tablebase tb = build_tablebase(&t);
        store::write_tablebase(db, tb.values(), t.classify + t.propagate + t.finish);
        fmt::print("tablebase: built in {:.1f} ms and stored in '{}'\n",
                   (t.classify + t.propagate + t.finish) * 1e3, path.string());
    }
    const Tablebase tb = load_tablebase(path, false);
    StrategyContext ctx(tb);

    fmt::print("\nWhite moves to mate from all 175,168 KRK starts, evaluated exactly:\n\n");
    fmt::print("  {:<46} {:>10} {:>14}\n", "white's policy", "vs random", "vs optimal");
    fmt::print("  {:<46} {:>10} {:>14}\n", "paper: hand-made strategy (100 starts x 3)", "14.646",
               "-");
    fmt::print("  {:<46} {:>10} {:>14}\n", "paper: rQ-learning, 5,000 games", "12.07", "-");
    for (const char* name : {"manual", "tablebase", "expectimax"}) {
        const MovePolicy policy = *make_strategy(name, ctx);
        const auto random = evaluate_exact(ctx.graph(), policy, Defender::Random);
        const auto optimal = evaluate_exact(ctx.graph(), policy, Defender::Optimal);
        const std::string worst = optimal.forced_draw_starts
                                      ? fmt::format("{} draws", optimal.forced_draw_starts)
                                      : fmt::format("{:.4f}", optimal.mean_white_moves);
        fmt::print("  {:<46} {:>10.4f} {:>14}\n", fmt::format("rookie: {}", name),
                   random.mean_white_moves, worst);
    }
    fmt::print("  {:<46} {:>10} {:>14}\n", "REFERENCE: the optimum against the random king",
               "5.708", "");

    const krk::KrkTables tables(ctx.graph(), tb);
    fmt::print(
        "\nrQ-learning (Watkins's Q(lambda) 0.9, epsilon 0.1, gamma 0.9), 5,000 games against the\n"
        "random king, seeds 1-3; each greedy policy evaluated exactly over all starts:\n\n");
    fmt::print("  {:<46} {:>10} {:>24}\n", "step sizes", "mean", "seeds 1, 2, 3");
    double visits_mean = 0;
    for (const auto schedule : {learn::AlphaSchedule::Constant, learn::AlphaSchedule::Visits}) {
        std::vector<double> means;
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            learn::LearnerSettings set;
            set.schedule = schedule;
            learn::QTable q;
            learn::Rng rng(seed);
            krk::KrkTableDomain domain(Defender::Random, tables);
            const auto result = learn::train(domain, q, set, rng, 0, 5000);
            std::vector<store::CurveRow> curve;
            for (const auto& c : result.curve)
                curve.push_back({c.episode, c.mean_steps, c.sd_steps, c.min_steps, c.max_steps,
                                 c.success_rate, c.greedy_mean, c.greedy_success});
            const std::string name = fmt::format("demo-{}-s{}", learn::to_string(schedule), seed);
            store::save_policy(db, krk_policy_row(name, set, "random", seed, result.episodes_done),
                               to_rows(q), curve);
            means.push_back(evaluate_exact(ctx.graph(), krk::learned_policy(q), Defender::Random)
                                .mean_white_moves);
        }
        visits_mean = (means[0] + means[1] + means[2]) / 3;
        fmt::print("  {:<46} {:>10.4f} {:>24}\n",
                   schedule == learn::AlphaSchedule::Constant
                       ? "constant alpha 0.1 (the paper's settings)"
                       : "alpha 1/n per pair (rookie's default)",
                   (means[0] + means[1] + means[2]) / 3,
                   fmt::format("{:.3f} {:.3f} {:.3f}", means[0], means[1], means[2]));
    }
    fmt::print("  {:<46} {:>10}\n", "paper: rQ-learning after 5,000 games", "12.07");
    // The best policy this r-space allows, and where the learned policies' gap comes from.
    fmt::print(
        "\nThe best r-space policy (policy iteration over the exact model, about 20 s):\n\n");
    const auto best = krk::optimize_rspace(tables, Defender::Random);
    store::PolicyRow row = krk_policy_row("best-random", learn::LearnerSettings{}, "random", 0,
                                          static_cast<std::int64_t>(best.steps.size()));
    row.schedule = "policy-iteration";
    store::save_policy(db, row, to_rows(rspace_policy_table(best.best)), {});
    const double optimum =
        evaluate_exact(ctx.graph(), ctx.expectimax().policy(), Defender::Random).mean_white_moves;
    const char* ending = best.ending == krk::OptimizeResult::Ending::Converged ? "convergence"
                         : best.ending == krk::OptimizeResult::Ending::Cycle
                             ? "a cycle"
                             : "the iteration limit";
    fmt::print("  {:<46} {:>10.4f}   ({} iterations, ended by {})\n",
               "best r-space policy (stored: best-random)", best.best_mean, best.steps.size(),
               ending);
    fmt::print("  {:<46} {:>10.4f}\n", "the optimum (expectimax)", optimum);
    fmt::print("  {:<46} {:>10.4f}\n", "representation loss: best r-space - optimum",
               best.best_mean - optimum);
    fmt::print("  {:<46} {:>10.4f}\n", "learning loss: rQ (1/n, 5,000 games) - best",
               visits_mean - best.best_mean);
    fmt::print(
        "\nThe policies are stored in '{}': rookie policies, rookie eval --strategy learned\n"
        "--policy best-random. Still to come in the demo: the grid and taxi experiments and the\n"
        "report in reports/demo/.\n",
        path.string());
    return code(ExitCode::Success);
}

}  // namespace rookie
