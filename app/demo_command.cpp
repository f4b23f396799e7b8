#include <algorithm>
#include <chrono>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/policy_source.hpp"
#include "app/small_domains.hpp"
#include "app/strategies.hpp"
#include "app/tablebase_source.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "learner/train.hpp"
#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<store::CurveRow> rows_of(const std::vector<learn::CurvePoint>& curve) {
    std::vector<store::CurveRow> out;
    for (const auto& c : curve)
        out.push_back({c.episode, c.mean_steps, c.sd_steps, c.min_steps, c.max_steps,
                       c.success_rate, c.greedy_mean, c.greedy_success});
    return out;
}

// Progress on stderr: what is being done and the time so far.
class Progress {
  public:
    void operator()(std::string_view what) const {
        fmt::print(stderr, "rookie demo: {} ({:.0f} s)\n", what,
                   std::chrono::duration<double>(Clock::now() - start_).count());
    }

  private:
    Clock::time_point start_ = Clock::now();
};

struct SmallRuns {
    std::vector<double> final_greedy;       // per run, the greedy policy's mean at the end
    std::vector<std::optional<long>> near;  // per run, first episode within 2% for good
    std::size_t rstates = 0, pairs = 0;
    double optimum = 0;
};

// `runs` runs of a grid or taxi experiment, stored as NAME-1 .. NAME-runs.
SmallRuns small_runs(store::Database& db, const std::string& name, const std::string& domain,
                     const std::string& environment, bool flat, int runs, long episodes,
                     long curve_every) {
    const auto d = SmallDomain::make(domain, environment, flat);
    SmallRuns out;
    for (int i = 1; i <= runs; ++i) {
        learn::LearnerSettings set;  // the paper's: alpha 0.1, epsilon 0.1, lambda 0.9, Q0 0
        set.gamma = 0.99;
        set.traces = !flat;  // the baseline is ordinary one-step Q-learning
        learn::QTable q;
        learn::Rng rng{static_cast<std::uint64_t>(i)};
        learn::TrainHooks hooks;
        hooks.curve_every = curve_every;
        hooks.assess_every = curve_every;
        std::optional<long> near;
        hooks.assess = [&](learn::CurvePoint& c) {
            const SmallEvaluation e = d->evaluate(q, 1);
            c.greedy_mean = e.mean_steps;
            c.greedy_success = e.success_rate;
            out.optimum = e.optimal_steps;
            if (e.mean_steps <= 1.02 * e.optimal_steps + 1e-9) {
                if (!near) near = c.episode;
            } else {
                near.reset();
            }
        };
        const auto result = d->train(q, set, rng, 0, episodes, hooks);
        store::PolicyRow row =
            policy_row(fmt::format("{}-{}", name, i), domain, d->rspace(), d->rspace_hash(), set,
                       environment, std::uint64_t(i), result.episodes_done);
        std::ostringstream state;
        state << rng;
        row.rng_state = state.str();
        store::save_policy(db, row, to_rows(q), rows_of(result.curve));
        out.final_greedy.push_back(result.curve.empty() ? 0 : *result.curve.back().greedy_mean);
        out.near.push_back(near);
        out.rstates = std::max(out.rstates, q.rstates());
        out.pairs = std::max(out.pairs, q.pairs());
    }
    return out;
}

double mean_of(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / double(v.size());
}

std::string near_summary(const std::vector<std::optional<long>>& v) {
    std::vector<long> got;
    for (const auto& x : v)
        if (x) got.push_back(*x);
    if (got.empty()) return "never";
    std::sort(got.begin(), got.end());
    return fmt::format(
        "median {}, max {}{}", got[got.size() / 2], got.back(),
        got.size() < v.size() ? fmt::format(" ({} runs never)", v.size() - got.size()) : "");
}

}  // namespace

// `rookie demo`: the paper's experiments end to end. The tablebase built (or reused) in
// rookie.db; the hand-made, tablebase and expectimax strategies evaluated exactly; three
// rQ-learning runs of 5,000 games for each step-size schedule and the best r-space policy by
// policy iteration; the grid (35 runs on 5 x 5, applied to 25 x 20) and the taxi (rQ-learning
// against flat Q-learning, and the transfer from `augmented` to `modified`); all stored as
// policies; the report written to reports/demo/; a summary beside the paper's figures.
int run_demo() {
    const Progress progress;
    const auto path = store::database_path(std::nullopt);
    auto db = store::open_for_writing(path);
    if (store::read_tablebase(db)) {
        progress(fmt::format("reusing the tablebase stored in '{}'", path.string()));
    } else {
        RetrogradeTimings t;
        const Tablebase tb = build_tablebase(&t);
        store::write_tablebase(db, tb.values(), t.classify + t.propagate + t.finish);
        progress(fmt::format("tablebase built in {:.1f} ms and stored in '{}'",
                             (t.classify + t.propagate + t.finish) * 1e3, path.string()));
    }
    const Tablebase tb = load_tablebase(path, true);
    StrategyContext ctx(tb);
    const krk::KrkTables tables(ctx.graph(), tb);
    const double optimum =
        evaluate_exact(ctx.graph(), ctx.expectimax().policy(), Defender::Random).mean_white_moves;
    const auto manual = evaluate_exact(ctx.graph(), krk::manual_policy(), Defender::Random);
    const auto manual_optimal =
        evaluate_exact(ctx.graph(), krk::manual_policy(), Defender::Optimal);
    const auto tablebase =
        evaluate_exact(ctx.graph(), tablebase_policy(tb), Defender::Random).mean_white_moves;
    progress("evaluated the hand-made, tablebase and expectimax strategies");

    // KRK: three runs of 5,000 games for each step-size schedule, the greedy policy evaluated
    // exactly at every 1,000 games.
    std::map<learn::AlphaSchedule, std::vector<double>> krk_means;
    std::vector<std::string> report_policies;
    for (const auto schedule : {learn::AlphaSchedule::Constant, learn::AlphaSchedule::Visits}) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            learn::LearnerSettings set;
            set.schedule = schedule;
            learn::QTable q;
            learn::Rng rng(seed);
            krk::KrkTableDomain domain(Defender::Random, tables);
            learn::TrainHooks hooks;
            hooks.assess_every = 1000;
            hooks.assess = [&](learn::CurvePoint& c) {
                const auto e =
                    evaluate_exact(ctx.graph(), krk::learned_policy(q), Defender::Random);
                c.greedy_mean = e.mean_white_moves;
                c.greedy_success = 1 - e.draw_probability_mean;
            };
            const auto result = learn::train(domain, q, set, rng, 0, 5000, hooks);
            const std::string name = fmt::format("demo-{}-s{}", learn::to_string(schedule), seed);
            store::PolicyRow row = krk_policy_row(name, set, "random", seed, result.episodes_done);
            std::ostringstream state;
            state << rng;
            row.rng_state = state.str();
            store::save_policy(db, row, to_rows(q), rows_of(result.curve));
            krk_means[schedule].push_back(*result.curve.back().greedy_mean);
            report_policies.push_back(name);
        }
        progress(fmt::format("KRK: 3 runs of 5,000 games, alpha {}", learn::to_string(schedule)));
    }

    // The best policy this r-space allows, and where the learned policies' gap comes from.
    const auto best = krk::optimize_rspace(tables, Defender::Random);
    store::PolicyRow row = krk_policy_row("best-random", learn::LearnerSettings{}, "random", 0,
                                          static_cast<std::int64_t>(best.steps.size()));
    row.schedule = "policy-iteration";
    store::save_policy(db, row, to_rows(rspace_policy_table(best.best)), {});
    report_policies.push_back("best-random");
    progress("KRK: the best r-space policy by policy iteration");

    // Grid and taxi.
    const SmallRuns grid = small_runs(db, "demo-grid", "grid", "5x5", false, 35, 100, 1);
    const auto grid_q = store::load_policy(db, "demo-grid-1", "grid");
    const SmallEvaluation grid_big =
        SmallDomain::make("grid", "25x20", false)->evaluate(from_rows(grid_q->q, 0), 1);
    progress("grid: 35 runs of 100 trials on 5 x 5");
    const SmallRuns taxi = small_runs(db, "demo-taxi", "taxi", "classic", false, 10, 500, 10);
    const SmallRuns flat = small_runs(db, "demo-taxi-flat", "taxi", "classic", true, 10, 6000, 100);
    const SmallRuns augmented =
        small_runs(db, "demo-taxi-augmented", "taxi", "augmented", false, 10, 500, 10);
    const auto modified = SmallDomain::make("taxi", "modified", false);
    std::vector<double> transfer, transfer_success;
    for (int i = 1; i <= 10; ++i) {
        const auto p = store::load_policy(db, fmt::format("demo-taxi-augmented-{}", i), "taxi");
        const SmallEvaluation e = modified->evaluate(from_rows(p->q, 0), 1);
        transfer.push_back(e.mean_steps);
        transfer_success.push_back(e.success_rate);
    }
    const double modified_optimum = modified->evaluate(learn::QTable(), 1).optimal_steps;
    progress("taxi: rQ-learning, flat Q-learning and the transfer, 10 runs each");

    ReportOptions report;
    report.out = "reports/demo";
    report.policies = report_policies;
    report.quiet = true;
    if (const int rc = run_report(report); rc != 0) return rc;
    progress("report written to reports/demo/report.md");

    const double visits = mean_of(krk_means[learn::AlphaSchedule::Visits]);
    const double constant = mean_of(krk_means[learn::AlphaSchedule::Constant]);
    auto line = [](std::string_view what, std::string_view rookie, std::string_view paper) {
        fmt::print("  {:<58} {:>16} {:>10}\n", what, rookie, paper);
    };
    fmt::print(
        "\nrookie demo: the paper's experiments, exact figures (KRK: all 175,168 starts)\n\n");
    line("", "rookie", "paper");
    line("KRK, white moves against the random king:", "", "");
    line("  hand-made strategy", fmt::format("{:.4f}", manual.mean_white_moves), "14.646");
    line("  hand-made strategy, worst case against perfect defence",
         fmt::format("{:.0f}", manual_optimal.max_white_moves), "-");
    line("  rQ-learning, 5,000 games, alpha 0.1 (the paper's), mean of 3",
         fmt::format("{:.4f}", constant), "12.07");
    line("  rQ-learning, 5,000 games, alpha 1/n (rookie's), mean of 3",
         fmt::format("{:.4f}", visits), "12.07");
    line("  best r-space policy (policy iteration)", fmt::format("{:.4f}", best.best_mean), "-");
    line("  tablebase (DTM-optimal moves)", fmt::format("{:.4f}", tablebase), "-");
    line("  the optimum (expectimax)", fmt::format("{:.4f}", optimum), "-");
    line("  representation loss: best r-space - optimum",
         fmt::format("{:.4f}", best.best_mean - optimum), "-");
    line("  learning loss: rQ (1/n) - best r-space", fmt::format("{:.4f}", visits - best.best_mean),
         "-");
    line("Grid, 35 runs on 5 x 5:", "", "");
    line("  r-states / pairs", fmt::format("{} / {}", grid.rstates, grid.pairs), "2 / 3");
    line("  first trial from which the greedy policy is optimal", near_summary(grid.near), "-");
    line("  5 x 5 policy on 25 x 20: mean steps (optimum 15.0)",
         fmt::format("{:.4f}", grid_big.mean_steps), "optimal");
    line("Taxi (classic, Taxi-v3's 300 starts), 10 runs each:", "", "");
    line("  r-states / pairs", fmt::format("{} / {}", taxi.rstates, taxi.pairs), "32 / 80");
    line(fmt::format("  rQ-learning after 500 episodes (optimum {:.2f})", taxi.optimum),
         fmt::format("{:.4f}", mean_of(taxi.final_greedy)), "-");
    line("  rQ-learning: episodes until within 2% for good", near_summary(taxi.near), "-");
    line("  flat Q-learning after 6,000 episodes",
         fmt::format("{:.4f}", mean_of(flat.final_greedy)), "-");
    line("  flat Q-learning: episodes until within 2% for good", near_summary(flat.near), "-");
    line(fmt::format("  augmented -> modified, no further learning (optimum {:.2f})",
                     modified_optimum),
         fmt::format("{:.4f}", mean_of(transfer)), "solved");
    line("  ... its worst success rate over the 10 policies",
         fmt::format("{:.4f}", *std::min_element(transfer_success.begin(), transfer_success.end())),
         "-");
    fmt::print(
        "\nThe report (Markdown, SVG plots, CSV): reports/demo/report.md. The policies are in "
        "'{}': rookie policies, rookie eval --strategy learned --policy best-random, rookie eval "
        "--domain taxi --policy demo-taxi-augmented-1 --variant modified.\n",
        path.string());
    return code(ExitCode::Success);
}

}  // namespace rookie
