#pragma once
// The demo service: the paper's experiments end to end, stored in one database, and their
// figures as one summary. The tablebase built (or reused); the hand-made, tablebase and
// expectimax strategies evaluated exactly; DemoKrkSeeds (20) Q(lambda) runs of 5,000 games for
// each step-size schedule and as many of the default model-based learner, on the evaluation
// seeds 101-120
// (docs/learner.md), through the training service; the 1/n runs bare and under the progress
// shield; the best r-space policy by policy iteration; KRK learned on 6x6 and played on 8x8 and
// 12x12; the grid (35 runs on 5 x 5, applied to 25 x 20) and the taxi (rQ-learning against flat
// Q-learning, and the transfer from `augmented` to `modified`); with `deep`, the deep-RL
// baseline (experiments/dqn_baseline.hpp) on a thread beside them. `rookie demo` calls it,
// writes the report of demo_report_policies, and prints render_demo_summary.

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/statistics.hpp"
#include "experiments/dqn_baseline.hpp"
#include "experiments/paper.hpp"
#include "experiments/task.hpp"
#include "experiments/training.hpp"
#include "learner/rq_learning.hpp"

namespace rookie {

/// Where `rookie demo` writes its report (Markdown, SVG plots, CSV).
inline constexpr std::string_view DemoReportDir = "reports/demo";

/// The KRK experiments' runs, on the evaluation seeds 101 on (the headline figures: rliable's
/// advice of at least 20; the grid and taxi keep the paper's 35 and 10).
inline constexpr int DemoKrkSeeds = 20;

/// What a caller asks of the demo.
struct DemoRequest {
    std::filesystem::path db;  // where every run is stored (and the tablebase)
    bool deep = false;         // also the deep-RL baseline (5 DQN runs, Python)
    // Polled between episodes and after each experiment (default: never stop).
    std::function<bool()> should_stop = [] { return false; };
    // Progress: what has just been done (default: said nowhere).
    std::function<void(std::string_view)> note = [](std::string_view) {};
};

/// Per mark (paper::Marks), per run: the first assessed episode at which it is reached.
using MarkGames = std::array<std::vector<std::optional<long>>, paper::Marks.size()>;

/// An experiment's figures from its runs' curves.
struct ExperimentFigures {
    std::vector<double> final_greedy;       // per run, the greedy policy's mean at the end
    MarkGames reached;                      // KRK: games to each mark
    std::vector<std::optional<long>> near;  // per run, first episode within 2% for good
    std::size_t rstates = 0, pairs = 0;
    double optimum = 0;  // the environment's optimum where the task knows it
};

/// Every figure the demo's summary prints.
struct DemoSummary {
    std::filesystem::path db;
    double optimum = 0, manual = 0, manual_worst_optimal = 0, tablebase = 0, best_rspace = 0;
    std::map<learn::AlphaSchedule, SeedSummary> krk;  // Q(lambda) over the seeds, by schedule
    SeedSummary model;  // the default method over the evaluation seeds 101-120
    // The 1/n runs bare against the optimal defender, and under the progress shield.
    double bare_looping = 0, shielded_looping = 0, shielded_optimal = 0, shielded_worst = 0;
    SeedSummary shielded_random;
    ExperimentFigures grid, taxi, flat, augmented;
    double grid_big = 0;               // the first grid policy on 25 x 20
    std::vector<Assessment> transfer;  // each augmented policy on modified
    double modified_optimum = 0;
    // KRK learned on 6x6 (model-based, 5,000 games, the 20 evaluation seeds): on 6x6 itself,
    // on 8x8 (all of them, bare), on 12x12 (the first seed), beside the hand-made strategy there.
    SeedSummary small_on_own, small_on_8;
    double small_on_12 = 0, manual_12 = 0, small_learning_seconds = 0;
    ExperimentFigures model_runs;  // the default method's runs, assessed every 500 games
    // Learned from scratch (rspace scratch's defaults, 5,000 games, the evaluation seeds): the
    // means, the largest draw probability of a seed, the mean CPU seconds of a run.
    SeedSummary scratch;
    double scratch_draw = 0, scratch_seconds = 0;
    // Self-play, the repair schedule (selfplay's defaults, 100,000 games, the evaluation seeds),
    // bare: against the random king, the most starts the optimal defender holds on a seed, and
    // against the optimal defender (mean of the seeds' means over the starts it does not hold).
    SeedSummary selfplay;
    long selfplay_holds = 0;
    double selfplay_optimal = 0;
    DqnFigures dqn;  // the deep-RL baseline
};

/// Runs the demo's experiments into `out`, each run stored in request.db as it ends. Refused
/// (Refusal::Kind::Interrupted) when should_stop says so: the runs so far are stored, and the
/// message says where (empty when the stop came after the last experiment). Database errors
/// throw, as the store's do.
[[nodiscard]] std::optional<Refusal> run_demo_experiments(const DemoRequest& request,
                                                          DemoSummary& out);

/// The KRK policies the demo's report compares: the three experiments' runs, the best r-space
/// policy, and the first 6x6 policy (the board-sizes section).
[[nodiscard]] std::vector<std::string> demo_report_policies();

/// The summary beside the paper's figures, as `rookie demo` prints it on stdout.
[[nodiscard]] std::string render_demo_summary(const DemoSummary& s);

}  // namespace rookie
