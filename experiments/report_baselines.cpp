// The report's "Deep-RL baseline" section: the stored baseline runs (python3 -m rookie.dqn,
// bench/sb3_maskable_ppo.py) beside rQ-learning's stored KRK policies, by the exact evaluation
// of each greedy policy at its checkpoints, against the random king on 8x8.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "experiments/analysis.hpp"
#include "experiments/paper.hpp"
#include "experiments/registry.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "plot/svg.hpp"
#include "store/baseline_table.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

using paper::Marks;

struct Point {
    double games = 0, mean = NAN, draw = NAN;
    double mates = NAN;  // starts mated with certainty (baselines only: not stored for policies)
};

struct Run {
    std::string name;
    double seconds = 0;  // learning time, evaluations left out
    std::vector<Point> curve;
};

std::optional<long> first_reaching(const Run& r, double mark) {
    for (const Point& p : r.curve)
        if (std::isfinite(p.mean) && p.mean <= mark && p.draw <= paper::MarkMaxDraw)
            return long(p.games);
    return std::nullopt;
}

std::string reached(const std::vector<Run>& runs, double mark) {
    std::vector<std::optional<long>> games;
    for (const Run& r : runs) games.push_back(first_reaching(r, mark));
    return to_text(reaching(games));
}

using Methods = std::map<std::string, std::vector<Run>>;

// "dqn", ..., then each rQ-learning experiment: "rQ-learning demo-model (model)".
Methods compute_methods(const ReportInput& in) {
    // Every merged database's runs; a name met again in a later database is that run again.
    std::vector<store::BaselineRun> stored;
    std::set<std::string> names;
    for (const auto& path : in.dbs)
        if (auto db = store::open_for_reading(path))
            for (auto& b : store::read_baselines(*db))
                if (names.insert(b.name).second) stored.push_back(std::move(b));
    Methods methods;
    for (const auto& b : stored) {
        // The ablation ladder's runs have a section of their own (report_ladder.cpp).
        if (b.domain != "krk" || b.defender != "random" || b.method.starts_with("ladder/"))
            continue;
        Run r{b.name, b.seconds, {}};
        for (const auto& p : b.curve)
            r.curve.push_back(
                {double(p.games), p.mean_white_moves, p.draw_probability, double(p.mates)});
        methods[b.method].push_back(std::move(r));
    }
    if (methods.empty()) return methods;  // no baseline stored: no section
    for (const auto& p : in.policies) {
        const auto& i = p.info;
        const auto env = environment_of(i);
        if (!env || env->board_size != 8 || env->defender != Defender::Random ||
            i.method == "policy-iteration" || i.rspace.starts_with("flat:"))
            continue;
        Run r{i.name, i.learning_seconds, {}};
        for (const auto& c : p.curve)
            if (c.greedy_mean)
                r.curve.push_back({double(c.episode), *c.greedy_mean,
                                   c.greedy_success ? 1 - *c.greedy_success : NAN});
        if (!r.curve.empty())
            methods[fmt::format("rQ-learning {} ({})", i.experiment, i.method)].push_back(r);
    }
    return methods;
}

void render_intro(ReportOutput& out) {
    out.md += "## Deep-RL baseline\n\n";
    out.md += fmt::format(
        "Each learner's greedy policy evaluated exactly over all 175,168 starts against the "
        "random king at its checkpoints: the stored baseline runs (`python3 -m rookie.dqn`: "
        "DQN on the board planes and 128 encoded moves, or on the relational view, untuned or "
        "--tuned; `bench/sb3_maskable_ppo.py`: sb3-contrib's "
        "MaskablePPO on either view) beside the stored rQ-learning policies "
        "learned on 8x8 against the random king, all bare. A mark counts as reached at the first "
        "checkpoint whose policy needs at most that many white moves and draws from at most "
        "{:.1f}% of the starts; games are the median over the runs, a run that never reached it "
        "counted as slower than any other (\"not reached\" when half of them never did). The mean "
        "moves are over the starts the policy mates from with certainty, so a policy that mates "
        "from few starts has a small mean over those few: read it with the starts mated and the "
        "draw probability. Learning time leaves the exact evaluations out.\n\n",
        paper::MarkMaxDraw * 100);
    out.md +=
        "| method | runs | games to 12.07 | games to 10 | games to 9 | games to 8 | last "
        "checkpoint: "
        "starts mated | mean moves there | draw probability | learning s per run (median) |\n";
    out.md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
}

// A method's row of the table, from the last checkpoint of each run.
std::string table_row(const std::string& method, const std::vector<Run>& runs) {
    std::vector<double> last_mean, last_draw, last_mates, seconds;
    for (const Run& r : runs) {
        const Point last = r.curve.empty() ? Point{} : r.curve.back();
        last_mean.push_back(last.mean);
        last_draw.push_back(last.draw);
        last_mates.push_back(last.mates);
        seconds.push_back(r.seconds);
    }
    return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", method, runs.size(),
                       reached(runs, Marks[0]), reached(runs, Marks[1]), reached(runs, Marks[2]),
                       reached(runs, Marks[3]), fixed(median(last_mates), 0),
                       fixed(median(last_mean), 3), fixed(median(last_draw), 4),
                       fixed(median(seconds), 1));
}

struct Charts {
    plot::LineChart means =
        learning_chart("Greedy policies that draw from at most 1% of the starts",
                       "exact mean white moves", "games learned from");
    plot::LineChart draws = [] {
        auto c = learning_chart("Greedy policies, exact, against the random king",
                                "draw probability", "games learned from");
        c.y_max = 1.0;
        return c;
    }();
    std::string csv = "method,run,games,exact_mean_white_moves,draw_probability,mates\n";
};

// A method's runs into both charts (the first run labelled) and the CSV.
void add_curves(const std::string& method, const std::vector<Run>& runs, std::size_t colour,
                Charts& c) {
    for (const Run& r : runs) {
        const std::string label = &r == &runs.front() ? method : std::string();
        plot::Series m{.label = label, .color = plot::colour(colour), .markers = true};
        plot::Series d{.label = label, .color = plot::colour(colour), .markers = true};
        for (const Point& p : r.curve) {
            m.x.push_back(p.games);
            m.y.push_back(p.draw <= 0.01 ? p.mean : NAN);
            d.x.push_back(p.games);
            d.y.push_back(p.draw);
            c.csv += fmt::format("{},{},{},{},{},{}\n", csv_text(method), csv_text(r.name), p.games,
                                 fixed(p.mean, 6), fixed(p.draw, 6), fixed(p.mates, 0));
        }
        c.means.series.push_back(std::move(m));
        c.draws.series.push_back(std::move(d));
    }
}

}  // namespace

void baselines_report(ReportInput& in, ReportOutput& out) {
    const Methods methods = compute_methods(in);
    if (methods.empty()) return;
    progress(in, "deep-RL baseline");
    render_intro(out);
    Charts charts;
    std::size_t colour = 0;
    for (const auto& [method, runs] : methods) {
        out.md += table_row(method, runs);
        add_curves(method, runs, colour++, charts);
    }
    for (double m : Marks)
        charts.means.references.push_back({.label = fmt::format("{}", m), .y = m});
    out.md +=
        "\nStarts mated are not stored for the rQ-learning policies (\"-\"); their draw "
        "probability says how many they fail to mate.\n\n";
    out.svg(file_name(out, "baselines", "svg"), plot::render(charts.means),
            "exact mean moves by games of the policies that (nearly) never draw");
    out.svg(file_name(out, "baselines_draws", "svg"), plot::render(charts.draws),
            "exact draw probability by games, baselines and rQ-learning");
    out.file(file_name(out, "baselines", "csv"), charts.csv);
    out.md += "\n";
}

}  // namespace rookie
