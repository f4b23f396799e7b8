#pragma once
// The report's sections of each domain (experiments/report.hpp); the registry lists them in
// each DomainSpec's `report_sections`. Below them, what the sections share.

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/analysis.hpp"
#include "experiments/environment.hpp"
#include "store/baseline_table.hpp"

namespace rookie {

namespace plot {
struct LineChart;
}
struct ReportInput;
struct ReportOutput;

/// KRK: the tablebase against docs/reference.md, every strategy evaluated exactly (and by the
/// paper's protocol), expected moves by starting DTM, the learning curves of the stored
/// policies, and the r-space with the split of each policy's loss.
void krk_report(ReportInput& in, ReportOutput& out);
/// KRK on n x n boards: the policies learned on another board than 8x8 played exactly on every
/// size of the report's --sizes (default 4..10), beside the hand-made strategy, DTM-optimal
/// play, the optimum and a policy learned on n itself with as many games; a table and a plot.
/// Absent when no such policy is stored and no sizes were asked for.
void sizes_report(ReportInput& in, ReportOutput& out);
/// KRK: the stored baseline runs (the Python DQN) beside rQ-learning's stored 8x8 policies, by
/// their greedy policies' exact evaluations at checkpoints: a table of the games each needs to
/// reach 12.07, 10 and 8 white moves, and a plot. Absent when no baseline run is stored.
void baselines_report(ReportInput& in, ReportOutput& out);
/// KRK: the ablation ladder (`rookie sweep --ladder`, experiments/ladder.hpp) from every merged
/// database: each rung's exact figures over seeds at 1,000 to 1,000,000 games, bare and
/// shielded, the games to each mark, what each step buys, and the curves. Absent without runs.
void ladder_report(ReportInput& in, ReportOutput& out);
/// KRK: rookie's learner beside the stored baselines (MaskablePPO on both views, the DQN, the
/// ladder's flat rung) by rliable's statistics: IQM with stratified bootstrap intervals, the
/// probability of improvement, performance profiles. Absent without rookie's ladder runs and
/// one baseline's.
void compare_report(ReportInput& in, ReportOutput& out);
/// KRK: every stored representation learned from scratch (rspace scratch --name), played on 8x8
/// exactly against the random king and, bare, against the optimal defender. Absent without one.
void scratch_report(ReportInput& in, ReportOutput& out);
/// KRK: every stored learned defender (selfplay --name, train --self-play) with the white it
/// learned with, on 8x8, exactly: white bare against both defenders, and what the learned
/// defender holds beside the optimal one. Absent without one.
void self_play_report(ReportInput& in, ReportOutput& out);
/// The grid world: the largest relational experiment's curves and its policy on 25 x 20.
void grid_report(ReportInput& in, ReportOutput& out);
/// The taxi: rQ-learning against the flat baseline on the classic taxi, and the transfer of
/// policies learned on the augmented taxi to the modified one.
void taxi_report(ReportInput& in, ReportOutput& out);

// ---- shared by the sections ----

/// A method's baseline runs by seed.
using RunsBySeed = std::map<long long, store::BaselineRun>;
/// Every merged database's KRK baseline runs against the random king, by method and seed; a
/// seed met in several databases is its run with the most games.
[[nodiscard]] std::map<std::string, RunsBySeed> krk_baselines_by_seed(const ReportInput& in);
/// The point of a run's curve at `games`; nullptr when it has none.
[[nodiscard]] const store::BaselinePoint* point_at(const store::BaselineRun& r, long games);

/// 100000 as "100,000".
[[nodiscard]] std::string grouped(long n);

/// `v` with `digits` decimals; "-" when it is not finite.
[[nodiscard]] std::string fixed(double v, int digits = 4);

/// A CSV string field: quoted, embedded quotes doubled (RFC 4180).
[[nodiscard]] std::string csv_text(std::string_view text);

/// A file name for the report's directory from a name read from the database: letters,
/// digits, '-', '_' and '.' kept, anything else (a '/', say) replaced by '_'; a suffix makes
/// it differ from the files `out` already has.
[[nodiscard]] std::string file_name(const ReportOutput& out, std::string_view stem,
                                    std::string_view extension);

/// Progress on the input's note, if any.
void progress(const ReportInput& in, std::string_view what);

/// A learning-curve chart: `x_label` (games or episodes) against `y_label`, both axes from 0.
[[nodiscard]] plot::LineChart learning_chart(std::string title, std::string y_label,
                                             std::string x_label = "games");

/// The legend entries of an experiment's runs on a learning-curve chart.
struct RunLabels {
    std::string band, exploring, greedy;
};

/// An experiment's runs on `chart`: the min-max band and the mean over the runs of the
/// exploring curve (colour 0), and the greedy policy's mean over the runs with markers (colour 1)
/// where it was evaluated.
void add_runs(plot::LineChart& chart, const CurveAcross& exploring, const CurveAcross& greedy,
              const RunLabels& labels);

/// The experiment with the most runs (the first of those, by name) whose environment `keep`
/// accepts; nullptr when there is none.
[[nodiscard]] const Experiment* largest_experiment(
    const std::vector<Experiment>& experiments,
    const std::function<bool(const Environment&)>& keep);

}  // namespace rookie
