// `rookie demo`: the paper's experiments end to end. The tablebase built (or reused) in
// rookie.db; the hand-made, tablebase and expectimax strategies evaluated exactly; ten
// Q(lambda) runs of 5,000 games for each step-size schedule and ten of the default model-based
// learner, on the evaluation seeds 101-110, and the best r-space policy by policy iteration; the
// grid (35 runs on 5 x 5, applied to 25 x 20) and the taxi (rQ-learning against flat Q-learning,
// and the transfer from `augmented` to `modified`); the deep-RL baseline (five DQN runs through
// the Python module, docs/python.md); all stored; the report written to reports/demo/; a
// summary beside the paper's figures.

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/interrupt.hpp"
#include "app/json.hpp"
#include "base/child_process.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "domains/krk/shield.hpp"
#include "experiments/analysis.hpp"
#include "experiments/paper.hpp"
#include "experiments/policies.hpp"
#include "experiments/strategies.hpp"
#include "experiments/training.hpp"
#include "learner/model_learning.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

// The KRK runs use the evaluation seeds of docs/learner.md, 101-110.
constexpr int EvaluationSeeds = 10;
constexpr std::uint64_t FirstEvaluationSeed = 101;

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

// One experiment of the demo: `runs` runs of seeds first_seed.., stored as NAME-<seed> (KRK:
// NAME-s<seed>), the greedy policy assessed every `assess_every` episodes.
struct DemoExperiment {
    std::string name;
    Environment environment;
    learn::LearnerSettings settings;
    int runs = 0;
    std::uint64_t first_seed = 1;  // run i has seed first_seed + i - 1
    long episodes = 0, curve_every = 0, assess_every = 0;
    std::string run_suffix = "-";  // the name of run i: NAME + suffix + seed
};

using paper::Marks;

// Thrown out of an experiment when the demo is interrupted (its runs stored as far as they got).
struct Interrupted {};

struct ExperimentResult {
    std::vector<double> final_greedy;  // per run, the greedy policy's mean at the end
    // per mark, per run: the first assessed episode at which it is reached
    std::array<std::vector<std::optional<long>>, Marks.size()> reached;
    std::vector<std::optional<long>> near;  // per run, first episode within 2% for good
    std::size_t rstates = 0, pairs = 0;
    double optimum = 0;  // the environment's optimum where the task knows it
};

// The experiment's runs, side by side through the training service, stored at their end; then
// its figures from their curves.
ExperimentResult run_experiment(store::Database& db, TaskContext& context,
                                const DemoExperiment& x) {
    Training training(spec_of(x.environment.domain), x.episodes, x.curve_every, 0, x.assess_every,
                      db);
    for (int i = 1; i <= x.runs; ++i) {
        auto run = std::make_unique<TrainingRun>();
        run->who = {
            fmt::format("{}{}{}", x.name, x.run_suffix, x.first_seed + std::uint64_t(i - 1)),
            x.name, x.first_seed + std::uint64_t(i - 1), 0};
        run->environment = x.environment;
        run->settings = x.settings;
        run->q = learn::QTable(x.settings.q0, learn::ActionOrder(x.settings.order));
        run->rng.seed(run->who.seed);
        static_cast<void>(training.add(std::move(run)));  // one environment: never refused
    }
    training.make_task(context);
    training.run([] { return InterruptGuard::interrupted(); });
    if (InterruptGuard::interrupted()) throw Interrupted{};
    ExperimentResult out;
    // The optimum where it is cheap (grid, taxi), for the runs' settling episodes.
    const double optimum = training.task().cheap_assessment()
                               ? training.task().assess(learn::QTable()).optimal.value_or(0)
                               : 0;
    out.optimum = optimum;
    for (const auto& r : training.runs()) {
        const auto curve = to_rows(r->curve);
        out.final_greedy.push_back(curve.empty() ? 0 : curve.back().greedy_mean.value_or(0));
        for (std::size_t k = 0; k < Marks.size(); ++k)
            out.reached[k].push_back(games_to_mark(curve, Marks[k]));
        out.near.push_back(optimum > 0 ? settles_within(curve, optimum, 0.02) : std::nullopt);
        out.rstates = std::max(out.rstates, r->q.rstates());
        out.pairs = std::max(out.pairs, r->q.pairs());
    }
    return out;
}

// A grid or taxi experiment with the paper's settings (alpha 0.1, epsilon 0.1, lambda 0.9,
// Q0 0, gamma 0.99; the flat baseline one-step Q-learning), assessed at every curve point.
DemoExperiment small(std::string name, const EnvironmentOptions& options, DomainId domain, int runs,
                     long episodes, long curve_every) {
    DemoExperiment x;
    x.name = std::move(name);
    x.environment = *spec_of(domain).parse_environment(options);
    x.settings.gamma = 0.99;
    x.settings.method = options.flat ? learn::Method::OneStep : learn::Method::QLambda;
    x.runs = runs;
    x.first_seed = FirstEvaluationSeed;
    x.episodes = episodes;
    x.curve_every = x.assess_every = curve_every;
    return x;
}

void build_or_reuse_tablebase(store::Database& db, const std::filesystem::path& path,
                              const Progress& progress) {
    if (store::read_tablebase(db)) {
        progress(fmt::format("reusing the tablebase stored in '{}'", path.string()));
        return;
    }
    RetrogradeTimings t;
    const Tablebase tb = build_tablebase(&t);
    store::write_tablebase(db, tb.values(), t.classify + t.propagate + t.finish);
    progress(fmt::format("tablebase built in {:.1f} ms and stored in '{}'",
                         (t.classify + t.propagate + t.finish) * 1e3, path.string()));
}

// Every figure the summary prints.
struct DemoFigures {
    double optimum = 0, manual = 0, manual_worst_optimal = 0, tablebase = 0, best_rspace = 0;
    std::map<learn::AlphaSchedule, SeedSummary> krk;  // Q(lambda) over the seeds, by schedule
    SeedSummary model;  // the default method over the evaluation seeds 101-110
    // The 1/n runs bare against the optimal defender, and under the progress shield.
    double bare_looping = 0, shielded_looping = 0, shielded_optimal = 0, shielded_worst = 0;
    SeedSummary shielded_random;
    ExperimentResult grid, taxi, flat, augmented;
    double grid_big = 0;               // the first grid policy on 25 x 20
    std::vector<Assessment> transfer;  // each augmented policy on modified
    double modified_optimum = 0;
    // KRK learned on 6x6 (model-based, 5,000 games, the 10 evaluation seeds): on 6x6 itself,
    // on 8x8 (all ten, bare), on 12x12 (the first seed), beside the hand-made strategy there.
    SeedSummary small_on_own, small_on_8;
    double small_on_12 = 0, manual_12 = 0, small_learning_seconds = 0;
    ExperimentResult model_runs;  // the default method's runs, assessed every 500 games
};

// ---- The deep-RL baseline -----------------------------------------------------------------

constexpr int DqnSeeds = 5;
constexpr int DqnGames = 1000;

struct DqnRun {
    std::uint64_t seed = 0;
    double mean = NAN, draw = NAN, seconds = NAN;
    long looping = 0, mates = 0;  // forced-draw and mated starts of the last checkpoint
    std::array<std::optional<long>, Marks.size()> reached{};
};

struct DqnFigures {
    std::vector<DqnRun> runs;
    std::string skipped;  // why the baseline did not run, if it did not
};

// The last non-empty line of a program's output.
std::string last_line(const std::string& text) {
    const auto end = text.find_last_not_of("\n");
    if (end == std::string::npos) return "";
    const auto start = text.rfind('\n', end);
    return text.substr(start == std::string::npos ? 0 : start + 1,
                       end - (start == std::string::npos ? 0 : start + 1) + 1);
}

// `python3 -m rookie.dqn` for the seeds 101-105, one after the other on one core, from the
// module beside this binary (build/python), each run stored in the demo's database.
DqnFigures run_dqn(const std::filesystem::path& db) {
    DqnFigures f;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    const auto module = exe.parent_path() / "python";
    if (ec || !std::filesystem::exists(module / "rookie" / "__init__.py")) {
        f.skipped = fmt::format(
            "the Python module is not built beside the binary ('{}'; make "
            "build builds it)",
            module.string());
        return f;
    }
    const std::string python = "/usr/bin/python3";
    for (int i = 0; i < DqnSeeds; ++i) {
        const std::uint64_t seed = FirstEvaluationSeed + std::uint64_t(i);
        const CommandResult r = run_program(
            {python, "-m", "rookie.dqn", "--games", std::to_string(DqnGames), "--seed",
             std::to_string(seed), "--threads", "1", "--db", db.string(), "--name",
             fmt::format("demo-dqn-s{}", seed), "--json"},
            {}, NoTimeout, {"PYTHONPATH=" + module.string(), "PYTHONDONTWRITEBYTECODE=1"});
        const std::string last = last_line(r.out);
        if (r.exit_code != 0 || !last.starts_with('{')) {
            f.skipped = fmt::format("python3 -m rookie.dqn --seed {} failed (exit {}): {}", seed,
                                    r.exit_code, last_line(r.err));
            return f;
        }
        Json j;
        try {
            j = Json::parse(last);
        } catch (const Json::exception& e) {
            f.skipped =
                fmt::format("python3 -m rookie.dqn --seed {}: unreadable JSON: {}", seed, e.what());
            return f;
        }
        DqnRun run{.seed = seed};
        run.mean = j.at("exact_mean_white_moves").is_null()
                       ? NAN
                       : j.at("exact_mean_white_moves").get<double>();
        run.draw = j.at("draw_probability").get<double>();
        run.seconds = j.at("seconds").get<double>();
        run.looping = j.at("curve").back().at("forced_draw_starts").get<long>();
        run.mates = j.at("curve").back().at("mates").get<long>();
        for (const auto& point : j.at("curve"))
            for (std::size_t k = 0; k < Marks.size(); ++k)
                if (!run.reached[k] && !point.at("exact_mean_white_moves").is_null() &&
                    point.at("exact_mean_white_moves").get<double>() <= Marks[k] &&
                    point.at("draw_probability").get<double>() <= paper::MarkMaxDraw)
                    run.reached[k] = point.at("games").get<long>();
        f.runs.push_back(run);
    }
    return f;
}

// The ten 1/n runs (demo-visits-s101..110) against the optimal defender: bare, and as rookie
// plays them, under the progress shield.
void shield_figures(store::Database& db, StrategyContext& ctx, DemoFigures& f) {
    std::vector<double> random;
    for (int i = 0; i < EvaluationSeeds; ++i) {
        const auto p = store::load_policy(
            db, fmt::format("demo-visits-s{}", FirstEvaluationSeed + std::uint64_t(i)), "krk");
        const learn::QTable q = from_policy(*p);
        f.bare_looping += double(evaluate_exact(ctx.graph(), krk::learned_policy(q, ctx.tables()),
                                                Defender::Optimal)
                                     .forced_draw_starts) /
                          EvaluationSeeds;
        const krk::Shield shield(ctx.tables(), ctx.certificate(),
                                 krk::learned_choices(q, ctx.tables()));
        random.push_back(krk::evaluate_shielded(shield, Defender::Random).mean_white_moves);
        const ExactEvaluation o = krk::evaluate_shielded(shield, Defender::Optimal);
        f.shielded_optimal += o.mean_white_moves / EvaluationSeeds;
        f.shielded_looping += double(o.forced_draw_starts) / EvaluationSeeds;
        f.shielded_worst = std::max(f.shielded_worst, o.max_white_moves);
    }
    f.shielded_random = summarize_seeds(random);
}

// Ten KRK runs of 5,000 games on the evaluation seeds, stored as NAME-s<seed>, a curve point
// every 500 games and the greedy policy assessed every `assess_every`.
DemoExperiment krk_experiment(std::string name, const learn::LearnerSettings& settings,
                              long assess_every) {
    DemoExperiment x;
    x.name = std::move(name);
    x.settings = settings;
    x.runs = EvaluationSeeds;
    x.first_seed = FirstEvaluationSeed;
    x.episodes = 5000;
    x.curve_every = 500;
    x.assess_every = assess_every;
    x.run_suffix = "-s";
    return x;
}

void krk_figures(store::Database& db, TaskContext& context, DemoFigures& f,
                 const Progress& progress) {
    StrategyContext& ctx = context.krk();
    f.optimum = ctx.optimum();
    f.manual = evaluate_exact(ctx.graph(), krk::manual_policy(), Defender::Random).mean_white_moves;
    f.manual_worst_optimal =
        evaluate_exact(ctx.graph(), krk::manual_policy(), Defender::Optimal).max_white_moves;
    f.tablebase = evaluate_exact(ctx.graph(), tablebase_policy(ctx.tablebase()), Defender::Random)
                      .mean_white_moves;
    progress("evaluated the hand-made, tablebase and expectimax strategies");
    // Ten runs of 5,000 games for each step-size schedule on the evaluation seeds 101-110
    // (docs/learner.md), the greedy policy evaluated exactly at the end.
    for (const auto schedule : {learn::AlphaSchedule::Constant, learn::AlphaSchedule::Visits}) {
        learn::LearnerSettings settings;
        settings.schedule = schedule;
        const DemoExperiment x =
            krk_experiment(fmt::format("demo-{}", learn::to_string(schedule)), settings, 5000);
        f.krk[schedule] = summarize_seeds(run_experiment(db, context, x).final_greedy);
        progress(fmt::format("KRK: 10 runs of 5,000 games, Q(lambda), alpha {}, seeds 101-110",
                             learn::to_string(schedule)));
    }
    // The default method, model-based learning, over the 10 evaluation seeds (docs/learner.md).
    // Assessed every 500 games, for the games-to-a-mark figures beside the deep-RL baseline.
    const DemoExperiment model = krk_experiment("demo-model",
                                                {.schedule = learn::AlphaSchedule::Visits,
                                                 .epsilon = learn::ModelEpsilon,
                                                 .method = learn::Method::Model},
                                                500);
    f.model_runs = run_experiment(db, context, model);
    f.model = summarize_seeds(f.model_runs.final_greedy);
    progress("KRK: 10 runs of 5,000 games, model-based (the default), seeds 101-110");
    shield_figures(db, ctx, f);
    progress("KRK: the 1/n runs bare against the optimal defender, and under the shield");
    // The best policy this r-space allows, which the report splits the learned policies'
    // losses against.
    const auto best = krk::optimize_rspace(ctx.tables(), Defender::Random);
    const store::PolicyRow row =
        rspace_policy_row({std::string(BestRandomPolicy), std::string(BestRandomPolicy), 0,
                           static_cast<std::int64_t>(best.steps.size())},
                          Defender::Random);
    store::save_policy(db, row, to_rows(rspace_policy_table(best.best)), {});
    f.best_rspace = best.best_mean;
    progress("KRK: the best r-space policy by policy iteration");
}

// Learn on 6x6, play on 8x8 and 12x12 with no further learning (docs/learner.md, "Board
// sizes").
void board_sizes(store::Database& db, TaskContext& context, DemoFigures& f,
                 const Progress& progress) {
    DemoExperiment six{.name = "demo-6x6",
                       .environment = *spec_of(DomainId::Krk).parse_environment({.size = "6"}),
                       .settings = {.schedule = learn::AlphaSchedule::Visits,
                                    .epsilon = learn::ModelEpsilon,
                                    .method = learn::Method::Model},
                       .runs = EvaluationSeeds,
                       .first_seed = FirstEvaluationSeed,
                       .episodes = 5000,
                       .curve_every = 500,
                       .assess_every = 5000,
                       .run_suffix = "-s"};
    const auto started = std::chrono::steady_clock::now();
    f.small_on_own = summarize_seeds(run_experiment(db, context, six).final_greedy);
    f.small_learning_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    StrategyContext& ctx = context.krk();
    std::vector<double> on_8;
    std::optional<learn::QTable> first;
    for (int i = 0; i < EvaluationSeeds; ++i) {
        const auto stored = store::load_policy(
            db, fmt::format("demo-6x6-s{}", FirstEvaluationSeed + std::uint64_t(i)), "krk");
        const learn::QTable q = from_policy(*stored);
        on_8.push_back(
            evaluate_exact(ctx.graph(), krk::learned_policy(q, ctx.tables()), Defender::Random)
                .mean_white_moves);
        if (!first) first = q;
    }
    f.small_on_8 = summarize_seeds(on_8);
    const auto& twelve = context.sized_krk(12);
    f.small_on_12 =
        evaluate_exact(twelve.graph, krk::sized_learned_policy(*first), Defender::Random)
            .mean_white_moves;
    f.manual_12 =
        evaluate_exact(twelve.graph, krk::sized_manual_policy(), Defender::Random).mean_white_moves;
    progress("KRK: learned on 6x6 (10 runs), played on 8x8 and 12x12");
}

void small_figures(store::Database& db, TaskContext& context, DemoFigures& f,
                   const Progress& progress) {
    f.grid = run_experiment(db, context, small("demo-grid", {}, DomainId::Grid, 35, 100, 1));
    const auto big =
        spec_of(DomainId::Grid)
            .make_task(*spec_of(DomainId::Grid).parse_environment({.size = "25x20"}), context);
    const auto first = store::load_policy(db, fmt::format("demo-grid-{}", FirstEvaluationSeed),
                                          std::string(spec_of(DomainId::Grid).name));
    f.grid_big = big->assess(from_policy(*first)).mean;
    progress("grid: 35 runs of 100 trials on 5 x 5");
    f.taxi = run_experiment(db, context, small("demo-taxi", {}, DomainId::Taxi, 10, 500, 10));
    f.flat = run_experiment(db, context,
                            small("demo-taxi-flat", {.flat = true}, DomainId::Taxi, 10, 6000, 100));
    f.augmented = run_experiment(
        db, context,
        small("demo-taxi-augmented", {.variant = "augmented"}, DomainId::Taxi, 10, 500, 10));
    const DomainSpec& taxi = spec_of(DomainId::Taxi);
    const auto modified = taxi.make_task(*taxi.parse_environment({.variant = "modified"}), context);
    for (int i = 0; i < 10; ++i) {
        const auto p = store::load_policy(
            db, fmt::format("demo-taxi-augmented-{}", FirstEvaluationSeed + std::uint64_t(i)),
            std::string(taxi.name));
        f.transfer.push_back(modified->assess(from_policy(*p)));
    }
    f.modified_optimum = f.transfer.front().optimal.value_or(0);
    progress("taxi: rQ-learning, flat Q-learning and the transfer, 10 runs each");
}

std::string settle_text(const std::vector<std::optional<long>>& near) {
    return to_text(summarize(near));
}

void line(std::string_view what, std::string_view rookie, std::string_view paper) {
    fmt::print("  {:<58} {:>24} {:>8}\n", what, rookie, paper);
}

std::string four(double x) {
    return fmt::format("{:.4f}", x);
}

// "9.305 [9.220, 9.405]": a mean over seeds with its 95% bootstrap interval.
std::string with_ci(const SeedSummary& s) {
    return fmt::format("{:.3f} [{:.3f}, {:.3f}]", s.mean, s.lo, s.hi);
}

void render_krk(const DemoFigures& f) {
    const double visits = f.krk.at(learn::AlphaSchedule::Visits).mean;
    line("", "rookie", "paper");
    line("KRK, white moves against the random king (10 seeds: mean [95% CI]):", "", "");
    line("  hand-made strategy", four(f.manual), "14.646");
    line("  hand-made strategy, worst case against perfect defence",
         fmt::format("{:.0f}", f.manual_worst_optimal), "-");
    line("  model-based (the default), 5,000 games", with_ci(f.model), "12.07");
    line("  ... interquartile mean / worst seed",
         fmt::format("{:.3f} / {:.3f}", f.model.iqm, f.model.worst), "-");
    line("  Q(lambda), 5,000 games, alpha 0.1 (the paper's)",
         with_ci(f.krk.at(learn::AlphaSchedule::Constant)), "12.07");
    line("  Q(lambda), 5,000 games, alpha 1/n", with_ci(f.krk.at(learn::AlphaSchedule::Visits)),
         "12.07");
    line("  the same under the shield (as rookie plays it)", with_ci(f.shielded_random), "-");
    line("  best r-space policy found (policy iteration)", four(f.best_rspace), "-");
    line("  tablebase (DTM-optimal moves)", four(f.tablebase), "-");
    line("  the optimum (expectimax)", four(f.optimum), "-");
    const LossSplit split{f.optimum, f.best_rspace, f.model.mean};
    line("  representation loss: best r-space found - optimum", four(split.representation()), "-");
    line("  learning loss: model-based - best r-space found", four(split.learning()), "-");
    line("  learning loss: Q(lambda) (1/n) - best r-space found", four(visits - f.best_rspace),
         "-");
    line("KRK, against a defender that resists (exact, the worst for each policy):", "", "");
    line("  Q(lambda) (1/n), bare: starts it can be made to loop, mean of 10",
         fmt::format("{:.0f}", f.bare_looping), "-");
    line("  the same under the shield: looping starts / mean / worst case",
         fmt::format("{:.0f} / {:.2f} / {:.0f}", f.shielded_looping, f.shielded_optimal,
                     f.shielded_worst),
         "-");
    line(fmt::format("KRK learned on 6x6 (model-based, 5,000 games, {:.1f} s for the 10 runs):",
                     f.small_learning_seconds),
         "", "");
    line("  on 6x6, against the random king", with_ci(f.small_on_own), "-");
    line("  on 8x8, no further learning (bare)", with_ci(f.small_on_8), "-");
    line("  on 12x12, no further learning (seed 101) / hand-made there",
         fmt::format("{:.3f} / {:.3f}", f.small_on_12, f.manual_12), "-");
}

using MarkGames = std::array<std::vector<std::optional<long>>, Marks.size()>;

// "500 / 1500 / - / -": the median games to each mark over the runs (base/statistics.hpp's
// `reaching`: a run that never got there is the slowest; "-" when half of them never did).
std::string marks_text(const MarkGames& games) {
    std::string out;
    for (const auto& g : games) {
        const Reaching r = reaching(g);
        out += fmt::format("{}{}", out.empty() ? "" : " / ",
                           r.median ? fmt::format("{:.0f}", *r.median) : "-");
    }
    return out;
}

void render_dqn(const DemoFigures& f, const DqnFigures& d) {
    line(fmt::format("KRK deep-RL baseline: DQN on the board, {} games, seeds 101-{}:", DqnGames,
                     100 + DqnSeeds),
         "", "");
    if (!d.skipped.empty()) {
        line(fmt::format("  not run: {}", d.skipped), "", "");
        return;
    }
    std::vector<double> mean, draw, seconds, looping, mates;
    MarkGames reached;
    for (const auto& r : d.runs) {
        mean.push_back(r.mean);
        draw.push_back(r.draw);
        seconds.push_back(r.seconds);
        looping.push_back(double(r.looping));
        mates.push_back(double(r.mates));
        for (std::size_t k = 0; k < Marks.size(); ++k) reached[k].push_back(r.reached[k]);
    }
    line("  starts mated with certainty / looping starts (mean of 5)",
         fmt::format("{:.0f} / {:.0f}", mean_of(mates), mean_of(looping)), "-");
    line("  draw probability / moves over the mated starts (mean of 5)",
         fmt::format("{:.3f} / {:.2f}", mean_of(draw), mean_of(mean)), "-");
    line("  learning time per run, s (exact evaluations left out)",
         fmt::format("{:.1f}", mean_of(seconds)), "-");
    line("  games to 12.07 / 10 / 9 / 8 moves: DQN (median of the runs)", marks_text(reached), "-");
    line("  ... model-based rQ-learning (10 seeds, checked every 500)",
         marks_text(f.model_runs.reached), "-");
}

void render_small(const DemoFigures& f) {
    line("Grid, 35 runs on 5 x 5:", "", "");
    line("  r-states / pairs", fmt::format("{} / {}", f.grid.rstates, f.grid.pairs), "2 / 3");
    line("  first trial from which the greedy policy is optimal", settle_text(f.grid.near), "-");
    line("  5 x 5 policy on 25 x 20: mean steps (optimum 15.0)", four(f.grid_big), "optimal");
    line("Taxi (classic, Taxi-v3's 300 starts), 10 runs each:", "", "");
    line("  r-states / pairs", fmt::format("{} / {}", f.taxi.rstates, f.taxi.pairs), "32 / 80");
    line(fmt::format("  rQ-learning after 500 episodes (optimum {:.2f})", f.taxi.optimum),
         four(mean_of(f.taxi.final_greedy)), "-");
    line("  rQ-learning: episodes until within 2% for good", settle_text(f.taxi.near), "-");
    line("  flat Q-learning after 6,000 episodes", four(mean_of(f.flat.final_greedy)), "-");
    line("  flat Q-learning: episodes until within 2% for good", settle_text(f.flat.near), "-");
    std::vector<double> means;
    double worst_success = 1;
    for (const auto& a : f.transfer) {
        means.push_back(a.mean);
        worst_success = std::min(worst_success, a.success);
    }
    line(fmt::format("  augmented -> modified, no further learning (optimum {:.2f})",
                     f.modified_optimum),
         four(mean_of(means)), "solved");
    line("  ... its worst success rate over the 10 policies", four(worst_success), "-");
}

}  // namespace

int run_demo(const DemoOptions& o) {
    const InterruptGuard guard;  // Ctrl-C or SIGTERM: stop, and stop the DQN children with us
    const Progress progress;
    const auto path = store::database_path(std::nullopt);
    auto db = store::open_for_writing(path);
    build_or_reuse_tablebase(db, path, progress);
    TaskContext context(path, true);
    DemoFigures f;
    // The deep-RL baseline (--deep) runs on one core beside the C++ experiments.
    DqnFigures dqn{.runs = {}, .skipped = "not asked for (rookie demo --deep)"};
    std::thread dqn_thread;
    if (o.deep) dqn_thread = std::thread([&] { dqn = run_dqn(path); });
    try {
        krk_figures(db, context, f, progress);
        board_sizes(db, context, f, progress);
        small_figures(db, context, f, progress);
    } catch (const Interrupted&) {
        if (dqn_thread.joinable()) dqn_thread.join();  // its child got the signal too
        fmt::print(stderr, "rookie demo: interrupted; the runs so far are stored in '{}'\n",
                   path.string());
        return guard.exit_code();
    }
    if (dqn_thread.joinable()) {
        progress("waiting for the deep-RL baseline (python3 -m rookie.dqn, 5 runs)");
        dqn_thread.join();
        progress(dqn.skipped.empty() ? "deep-RL baseline: 5 DQN runs stored"
                                     : "deep-RL baseline not run: " + dqn.skipped);
    }
    if (guard.interrupted()) return guard.exit_code();

    ReportOptions report;
    report.out = "reports/demo";
    for (const char* experiment : {"demo-constant", "demo-visits", "demo-model"})
        for (int i = 0; i < EvaluationSeeds; ++i)
            report.policies.push_back(
                fmt::format("{}-s{}", experiment, FirstEvaluationSeed + std::uint64_t(i)));
    report.policies.emplace_back(BestRandomPolicy);
    // The board-sizes section: the first 6x6 policy on 4x4 .. 10x10.
    report.policies.push_back(fmt::format("demo-6x6-s{}", FirstEvaluationSeed));
    report.quiet = true;
    if (const int rc = run_report(report); rc != 0) return rc;
    progress("report written to reports/demo/report.md");

    fmt::print(
        "\nrookie demo: the paper's experiments, exact figures (KRK: all 175,168 starts)\n\n");
    render_krk(f);
    render_dqn(f, dqn);
    render_small(f);
    fmt::print(
        "\nThe report (Markdown, SVG plots, CSV): reports/demo/report.md. The policies are in "
        "'{}': rookie policies, rookie eval --strategy learned --policy {}, rookie eval "
        "--domain taxi --policy demo-taxi-augmented-101 --variant modified.\n",
        path.string(), BestRandomPolicy);
    return code(ExitCode::Success);
}

}  // namespace rookie
