#include "experiments/demo.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include <fmt/format.h>

#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "domains/krk/shield.hpp"
#include "experiments/analysis.hpp"
#include "experiments/policies.hpp"
#include "experiments/rspace_scratch.hpp"
#include "experiments/self_play.hpp"
#include "experiments/strategies.hpp"
#include "learner/model_learning.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

namespace {

using paper::Marks;

// The KRK runs use the evaluation seeds of docs/learner.md, 101-120.
constexpr int EvaluationSeeds = DemoKrkSeeds;
constexpr std::uint64_t FirstEvaluationSeed = 101;

// Thrown out of an experiment when the demo is stopped (its runs stored as far as they got).
struct Interrupted {};

// What every experiment of the demo works with.
struct Session {
    const DemoRequest& request;
    store::Database db;
    TaskContext context;
    DemoSummary& out;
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

// The figures of an experiment's runs, from their curves.
ExperimentFigures figures_of(const Training& training) {
    ExperimentFigures out;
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

// The experiment's runs, side by side through the training service, stored at their end; then
// its figures from their curves.
ExperimentFigures run_experiment(Session& s, const DemoExperiment& x) {
    Training training(spec_of(x.environment.domain), x.episodes, x.curve_every, 0, x.assess_every,
                      s.db);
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
    training.make_task(s.context);
    training.run(s.request.should_stop);
    if (s.request.should_stop()) throw Interrupted{};
    return figures_of(training);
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

// DemoKrkSeeds KRK runs of 5,000 games on the evaluation seeds, stored as NAME-s<seed>, a curve
// point every 500 games and the greedy policy assessed every `assess_every`.
DemoExperiment krk_experiment(std::string name, const learn::LearnerSettings& settings,
                              long assess_every, const Environment& environment = {}) {
    DemoExperiment x;
    x.name = std::move(name);
    x.environment = environment;
    x.settings = settings;
    x.runs = EvaluationSeeds;
    x.first_seed = FirstEvaluationSeed;
    x.episodes = 5000;
    x.curve_every = 500;
    x.assess_every = assess_every;
    x.run_suffix = "-s";
    return x;
}

// The stored policy of run `seed` of experiment NAME (KRK: NAME-s<seed>), as a Q-table.
learn::QTable stored_run(Session& s, std::string_view name, std::uint64_t seed,
                         DomainId domain = DomainId::Krk) {
    const std::string_view suffix = domain == DomainId::Krk ? "-s" : "-";
    const auto p = store::load_policy(s.db, fmt::format("{}{}{}", name, suffix, seed),
                                      std::string(spec_of(domain).name));
    return from_policy(*p);
}

void build_or_reuse_tablebase(Session& s) {
    const auto& note = s.request.note;
    if (store::read_tablebase(s.db)) {
        note(fmt::format("reusing the tablebase stored in '{}'", s.request.db.string()));
        return;
    }
    RetrogradeTimings t;
    const Tablebase tb = build_tablebase(&t);
    store::write_tablebase(s.db, tb.values(), t.classify + t.propagate + t.finish);
    note(fmt::format("tablebase built in {:.1f} ms and stored in '{}'",
                     (t.classify + t.propagate + t.finish) * 1e3, s.request.db.string()));
}

// The hand-made, tablebase and expectimax strategies, exactly.
void strategy_figures(Session& s) {
    StrategyContext& ctx = s.context.krk();
    DemoSummary& f = s.out;
    f.optimum = ctx.optimum();
    f.manual = evaluate_exact(ctx.graph(), krk::manual_policy(), Defender::Random).mean_white_moves;
    f.manual_worst_optimal =
        evaluate_exact(ctx.graph(), krk::manual_policy(), Defender::Optimal).max_white_moves;
    f.tablebase = evaluate_exact(ctx.graph(), tablebase_policy(ctx.tablebase()), Defender::Random)
                      .mean_white_moves;
    s.request.note("evaluated the hand-made, tablebase and expectimax strategies");
}

// DemoKrkSeeds runs of 5,000 games for each step-size schedule, the greedy policy evaluated exactly
// at the end; then the default method, model-based learning, assessed every 500 games for the
// games-to-a-mark figures beside the deep-RL baseline (docs/learner.md).
void learned_figures(Session& s) {
    for (const auto schedule : {learn::AlphaSchedule::Constant, learn::AlphaSchedule::Visits}) {
        learn::LearnerSettings settings;
        settings.schedule = schedule;
        const DemoExperiment x =
            krk_experiment(fmt::format("demo-{}", learn::to_string(schedule)), settings, 5000);
        s.out.krk[schedule] = summarize_seeds(run_experiment(s, x).final_greedy);
        s.request.note(fmt::format("KRK: {} runs of 5,000 games, Q(lambda), alpha {}, seeds {}-{}",
                                   EvaluationSeeds, learn::to_string(schedule), FirstEvaluationSeed,
                                   FirstEvaluationSeed + EvaluationSeeds - 1));
    }
    s.out.model_runs =
        run_experiment(s, krk_experiment("demo-model", learn::model_settings(), 500));
    s.out.model = summarize_seeds(s.out.model_runs.final_greedy);
    s.request.note(fmt::format(
        "KRK: {} runs of 5,000 games, model-based (the default), seeds {}-{}", EvaluationSeeds,
        FirstEvaluationSeed, FirstEvaluationSeed + EvaluationSeeds - 1));
}

// The 1/n runs (demo-visits-s101..120) against the optimal defender: bare, and as rookie
// plays them, under the progress shield.
void shield_figures(Session& s) {
    StrategyContext& ctx = s.context.krk();
    DemoSummary& f = s.out;
    std::vector<double> random;
    for (int i = 0; i < EvaluationSeeds; ++i) {
        const learn::QTable q =
            stored_run(s, "demo-visits", FirstEvaluationSeed + std::uint64_t(i));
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
    s.request.note("KRK: the 1/n runs bare against the optimal defender, and under the shield");
}

// The best policy this r-space allows, which the report splits the learned policies' losses
// against, stored as BestRandomPolicy.
void best_rspace_figure(Session& s) {
    const auto best = krk::optimize_rspace(s.context.krk().tables(), Defender::Random);
    const store::PolicyRow row =
        rspace_policy_row({std::string(BestRandomPolicy), std::string(BestRandomPolicy), 0,
                           static_cast<std::int64_t>(best.steps.size())},
                          Defender::Random);
    store::save_policy(s.db, row, to_rows(rspace_policy_table(best.best)), {});
    s.out.best_rspace = best.best_mean;
    s.request.note("KRK: the best r-space policy by policy iteration");
}

// The representation learned from scratch, the pool alone over afterstates (docs/learner.md,
// "Learned from scratch"): the evaluation seeds, 5,000 games each, on 8x8.
void scratch_demo_figures(Session& s) {
    // The first seed's policy is stored for the report, eval, play and uci.
    ScratchOptions o{.database = s.request.db,
                     .games = {5000},
                     .quiet = true,
                     .name = "demo-scratch",
                     .force = true};
    for (int i = 0; i < EvaluationSeeds; ++i)
        o.seeds.push_back(FirstEvaluationSeed + std::uint64_t(i));
    ScratchReport r;
    if (const auto refused = learn_from_scratch(o, r)) throw std::runtime_error(refused->message);
    s.out.scratch = r.summary.front();
    for (const ScratchRun& run : r.runs) {
        s.out.scratch_draw = std::max(s.out.scratch_draw, run.exact.front().draw_probability);
        s.out.scratch_seconds += run.cpu_seconds.front() / EvaluationSeeds;
    }
    s.request.note(
        fmt::format("KRK: learned from scratch ({} runs of 5,000 games)", EvaluationSeeds));
}

// Self-play with the repair schedule (docs/learner.md, "Self-play"): selfplay's defaults on
// the evaluation seeds, 100,000 games each; the first seed's pair stored as demo-selfplay and
// demo-selfplay-black.
void self_play_demo_figures(Session& s) {
    SelfPlayOptions o{.database = s.request.db,
                      .games = {100'000},
                      .schedule = SelfPlaySchedule::Repair,
                      .white_games = 10'000,
                      .block = 5'000,
                      .quiet = true,
                      .name = "demo-selfplay",
                      .force = true};
    for (int i = 0; i < EvaluationSeeds; ++i)
        o.seeds.push_back(FirstEvaluationSeed + std::uint64_t(i));
    SelfPlayReport r;
    if (const auto refused = self_play(o, r)) throw std::runtime_error(refused->message);
    s.out.selfplay = r.white_random.front();
    std::vector<double> against_optimal;
    for (const SelfPlayRun& run : r.runs) {
        s.out.selfplay_holds = std::max(s.out.selfplay_holds, run.points.front().optimal_holds);
        against_optimal.push_back(run.points.front().white_optimal);
    }
    s.out.selfplay_optimal = mean_of(against_optimal);
    s.request.note(
        fmt::format("KRK: self-play, repaired ({} runs of 100,000 games)", EvaluationSeeds));
}

// Learn on 6x6, play on 8x8 and 12x12 with no further learning (docs/learner.md, "Board
// sizes").
void board_sizes(Session& s) {
    DemoSummary& f = s.out;
    const Environment six = *spec_of(DomainId::Krk).parse_environment({.size = "6"});
    const auto started = std::chrono::steady_clock::now();
    const ExperimentFigures learned =
        run_experiment(s, krk_experiment("demo-6x6", learn::model_settings(), 5000, six));
    f.small_learning_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    f.small_on_own = summarize_seeds(learned.final_greedy);
    StrategyContext& ctx = s.context.krk();
    std::vector<double> on_8;
    for (int i = 0; i < EvaluationSeeds; ++i) {
        const learn::QTable q = stored_run(s, "demo-6x6", FirstEvaluationSeed + std::uint64_t(i));
        on_8.push_back(
            evaluate_exact(ctx.graph(), krk::learned_policy(q, ctx.tables()), Defender::Random)
                .mean_white_moves);
    }
    f.small_on_8 = summarize_seeds(on_8);
    const auto& twelve = s.context.sized_krk(12);
    const learn::QTable first = stored_run(s, "demo-6x6", FirstEvaluationSeed);
    f.small_on_12 = evaluate_exact(twelve.graph, krk::sized_learned_policy(first), Defender::Random)
                        .mean_white_moves;
    f.manual_12 =
        evaluate_exact(twelve.graph, krk::sized_manual_policy(), Defender::Random).mean_white_moves;
    s.request.note(
        fmt::format("KRK: learned on 6x6 ({} runs), played on 8x8 and 12x12", EvaluationSeeds));
}

// The grid on 5 x 5 (its first policy applied to 25 x 20), the taxi's rQ-learning against flat
// Q-learning, and the transfer of the `augmented` policies to `modified`.
void small_figures(Session& s) {
    DemoSummary& f = s.out;
    f.grid = run_experiment(s, small("demo-grid", {}, DomainId::Grid, 35, 100, 1));
    const DomainSpec& grid = spec_of(DomainId::Grid);
    const auto big = grid.make_task(*grid.parse_environment({.size = "25x20"}), s.context);
    f.grid_big = big->assess(stored_run(s, "demo-grid", FirstEvaluationSeed, DomainId::Grid)).mean;
    s.request.note("grid: 35 runs of 100 trials on 5 x 5");
    f.taxi = run_experiment(s, small("demo-taxi", {}, DomainId::Taxi, 10, 500, 10));
    f.flat =
        run_experiment(s, small("demo-taxi-flat", {.flat = true}, DomainId::Taxi, 10, 6000, 100));
    f.augmented = run_experiment(
        s, small("demo-taxi-augmented", {.variant = "augmented"}, DomainId::Taxi, 10, 500, 10));
    const DomainSpec& taxi = spec_of(DomainId::Taxi);
    const auto modified =
        taxi.make_task(*taxi.parse_environment({.variant = "modified"}), s.context);
    for (int i = 0; i < 10; ++i)
        f.transfer.push_back(modified->assess(stored_run(
            s, "demo-taxi-augmented", FirstEvaluationSeed + std::uint64_t(i), DomainId::Taxi)));
    f.modified_optimum = f.transfer.front().optimal.value_or(0);
    s.request.note("taxi: rQ-learning, flat Q-learning and the transfer, 10 runs each");
}

}  // namespace

std::optional<Refusal> run_demo_experiments(const DemoRequest& request, DemoSummary& out) {
    out = DemoSummary{.db = request.db};
    Session s{request, store::open_for_writing(request.db), TaskContext(request.db, true), out};
    build_or_reuse_tablebase(s);
    // The deep-RL baseline runs on one core beside the C++ experiments.
    out.dqn.skipped = "not asked for (rookie demo --deep)";
    std::thread dqn_thread;
    if (request.deep)
        dqn_thread =
            std::thread([&] { out.dqn = run_dqn_baseline(request.db, FirstEvaluationSeed); });
    try {
        strategy_figures(s);
        learned_figures(s);
        shield_figures(s);
        best_rspace_figure(s);
        scratch_demo_figures(s);
        self_play_demo_figures(s);
        board_sizes(s);
        small_figures(s);
    } catch (const Interrupted&) {
        if (dqn_thread.joinable()) dqn_thread.join();  // its child got the signal too
        return Refusal{
            fmt::format("interrupted; the runs so far are stored in '{}'", request.db.string()),
            Refusal::Kind::Interrupted};
    }
    if (dqn_thread.joinable()) {
        request.note("waiting for the deep-RL baseline (python3 -m rookie.dqn, 5 runs)");
        dqn_thread.join();
        request.note(out.dqn.skipped.empty() ? "deep-RL baseline: 5 DQN runs stored"
                                             : "deep-RL baseline not run: " + out.dqn.skipped);
    }
    if (request.should_stop()) return Refusal{"", Refusal::Kind::Interrupted};
    return std::nullopt;
}

std::vector<std::string> demo_report_policies() {
    std::vector<std::string> out;
    for (const char* experiment : {"demo-constant", "demo-visits", "demo-model"})
        for (int i = 0; i < EvaluationSeeds; ++i)
            out.push_back(
                fmt::format("{}-s{}", experiment, FirstEvaluationSeed + std::uint64_t(i)));
    out.emplace_back(BestRandomPolicy);
    // The board-sizes section: the first 6x6 policy on 4x4 .. 10x10.
    out.push_back(fmt::format("demo-6x6-s{}", FirstEvaluationSeed));
    return out;
}

}  // namespace rookie
