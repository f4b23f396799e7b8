// The report's "Learners compared" section: rookie's own learner beside a standard deep-RL
// library's (sb3-contrib's MaskablePPO, bench/sb3_maskable_ppo.py), the DQNs and the ladder's
// flat rung, by the statistics of rliable (Agarwal et al. 2021): the interquartile mean over
// runs with stratified bootstrap intervals, the probability of improvement between methods,
// and performance profiles, at each budget of games.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

#include "base/statistics.hpp"
#include "experiments/paper.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "plot/svg.hpp"
#include "store/baseline_table.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

// Its own namespace inside the anonymous one: a unity build (ROOKIE_UNITY) compiles this file
// with report_baselines.cpp, whose Methods and Row are others.
namespace {
namespace compared {

constexpr double Inf = std::numeric_limits<double>::infinity();

struct Method {
    std::string_view method;  // baseline_run.method
    std::string_view label;
    std::string_view key;   // the charts' legend
    bool external = false;  // a learner other than rookie's model-based one
};

// rookie's learner first: the probabilities of improvement are of it over the others.
constexpr Method Methods[] = {
    {"ladder/rstate-full/handmade/bare", "rookie's learner (model-based), hand-made order",
     "rookie, hand-made order"},
    {"ladder/rstate-full/shuffled/bare", "rookie's learner (model-based), shuffled order",
     "rookie, shuffled order"},
    {"maskable-ppo/relational", "MaskablePPO, relational view", "MaskablePPO, relational", true},
    {"maskable-ppo/board", "MaskablePPO, board view", "MaskablePPO, board", true},
    {"dqn-tuned/relational", "DQN tuned, relational view", "DQN tuned, relational", true},
    {"dqn-tuned/board", "DQN tuned, board view", "DQN tuned, board", true},
    {"dqn", "DQN untuned, board view", "DQN untuned, board", true},
    {"ladder/position-moves/none/bare", "model-based over positions x moves", "positions x moves"},
};

constexpr long Budgets[] = {1000, 2000, 5000, 10'000, 20'000, 50'000, 100'000};

struct Row {
    const Method* method = nullptr;
    std::map<long long, store::BaselineRun> runs;  // by seed
};

std::vector<Row> read_rows(const ReportInput& in) {
    std::vector<Row> rows;
    auto all = krk_baselines_by_seed(in);
    for (const Method& m : Methods)
        if (auto it = all.find(std::string(m.method)); it != all.end())
            rows.push_back({&m, std::move(it->second)});
    // Nothing to compare rookie's learner with: no section.
    const bool other =
        std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.method->external; });
    if (rows.empty() || rows.front().method != &Methods[0] || !other) return {};
    return rows;
}

// A run's score at a budget: its exact mean white moves, or infinity when it draws from more
// than 0.1% of the starts (worse than any run that mates). Empty when a seed lacks the budget.
std::optional<std::vector<double>> scores(const Row& r, long games) {
    std::vector<double> out;
    for (const auto& [seed, run] : r.runs) {
        const auto* p = point_at(run, games);
        if (!p) return std::nullopt;
        out.push_back(p->draw_probability <= paper::MarkMaxDraw &&
                              std::isfinite(p->mean_white_moves)
                          ? p->mean_white_moves
                          : Inf);
    }
    return out;
}

std::string estimate_cell(const Estimate& e) {
    if (!std::isfinite(e.value)) return "draws";
    const std::string hi = std::isfinite(e.hi) ? fmt::format("{:.3f}", e.hi) : "draws";
    return fmt::format("{:.3f} [{:.3f}, {}]", e.value, e.lo, hi);
}

std::string probability_cell(const Estimate& e) {
    return fmt::format("{:.2f} [{:.2f}, {:.2f}]", e.value, e.lo, e.hi);
}

std::string seeds_text(const Row& r) {
    const long long lo = r.runs.begin()->first, hi = r.runs.rbegin()->first;
    if (lo == hi) return std::to_string(lo);
    return hi - lo + 1 == static_cast<long long>(r.runs.size())
               ? fmt::format("{}-{}", lo, hi)
               : fmt::format("{} seeds", r.runs.size());
}

void render_tables(const std::vector<Row>& rows, ReportOutput& out) {
    out.md += "| method | seeds |";
    for (const long g : Budgets) out.md += " " + grouped(g) + " games |";
    out.md += "\n|---|---|";
    for (std::size_t k = 0; k < std::size(Budgets); ++k) out.md += "---|";
    out.md += "\n";
    for (const Row& r : rows) {
        out.md += fmt::format("| {} | {} |", r.method->label, seeds_text(r));
        for (const long g : Budgets) {
            const auto s = scores(r, g);
            out.md += " " + (s ? estimate_cell(iqm_interval(*s)) : std::string("-")) + " |";
        }
        out.md += "\n";
    }
    out.md +=
        "\nProbability of improvement of rookie's learner (hand-made order) over each other "
        "method: the chance that one of its runs needs fewer moves than one of the other's, "
        "ties half, [95% stratified bootstrap interval]. Above 0.5 rookie's is better.\n\n";
    out.md += "| over |";
    for (const long g : Budgets) out.md += " " + grouped(g) + " |";
    out.md += "\n|---|";
    for (std::size_t k = 0; k < std::size(Budgets); ++k) out.md += "---|";
    out.md += "\n";
    for (std::size_t i = 1; i < rows.size(); ++i) {
        out.md += "| " + std::string(rows[i].method->label) + " |";
        for (const long g : Budgets) {
            const auto x = scores(rows[0], g), y = scores(rows[i], g);
            out.md +=
                " " +
                (x && y ? probability_cell(probability_of_improvement(*x, *y)) : std::string("-")) +
                " |";
        }
        out.md += "\n";
    }
    out.md +=
        "\nLearning time, the median over runs of the CPU seconds to each budget "
        "(evaluations left out):\n\n| method |";
    for (const long g : {5000L, 20'000L, 100'000L}) out.md += " " + grouped(g) + " |";
    out.md += "\n|---|---|---|---|\n";
    for (const Row& r : rows) {
        out.md += "| " + std::string(r.method->label) + " |";
        for (const long g : {5000L, 20'000L, 100'000L}) {
            std::vector<double> s;
            for (const auto& [seed, run] : r.runs)
                if (const auto* p = point_at(run, g)) s.push_back(p->seconds);
            out.md += s.size() == r.runs.size() ? fmt::format(" {:.3g} |", median(s)) : " - |";
        }
        out.md += "\n";
    }
    out.md += "\n";
}

void render_charts(const std::vector<Row>& rows, ReportOutput& out) {
    auto iqm = learning_chart("IQM over runs, 95% stratified bootstrap bands (draws left out)",
                              "exact mean white moves", "log10 of the games learned from");
    auto improvement =
        learning_chart("Probability that rookie's learner needs fewer moves",
                       "probability of improvement", "log10 of the games learned from");
    improvement.y_min = 0.0;
    improvement.y_max = 1.0;
    improvement.references.push_back({.label = "even", .y = 0.5});
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        plot::Series line{
            .label = std::string(r.method->key), .color = plot::colour(i), .markers = true};
        plot::Band band{.color = plot::colour(i)};
        plot::Series better{
            .label = std::string(r.method->key), .color = plot::colour(i), .markers = true};
        plot::Band better_band{.color = plot::colour(i)};
        for (const long g : Budgets) {
            const auto s = scores(r, g);
            if (!s) continue;
            const Estimate e = iqm_interval(*s);
            const double x = std::log10(double(g));
            // A band only where the whole interval is finite.
            if (std::isfinite(e.value) && e.value <= 16) {
                line.x.push_back(x);
                line.y.push_back(e.value);
                if (std::isfinite(e.hi)) {
                    band.x.push_back(x);
                    band.lo.push_back(e.lo);
                    band.hi.push_back(e.hi);
                }
            }
            if (i == 0) continue;
            if (const auto base = scores(rows[0], g)) {
                const Estimate p = probability_of_improvement(*base, *s);
                better.x.push_back(x);
                better.y.push_back(p.value);
                better_band.x.push_back(x);
                better_band.lo.push_back(p.lo);
                better_band.hi.push_back(p.hi);
            }
        }
        iqm.series.push_back(line);
        iqm.bands.push_back(band);
        if (i == 0) continue;
        improvement.series.push_back(better);
        improvement.bands.push_back(better_band);
    }
    iqm.x_min = improvement.x_min = 3;
    iqm.y_min = 7.0;
    for (const double mark : paper::Marks)
        iqm.references.push_back({.label = fmt::format("{}", mark), .y = mark});
    out.svg("compare_iqm.svg", plot::render(iqm), "IQM of exact mean moves by games, per method");
    out.svg("compare_improvement.svg", plot::render(improvement),
            "probability of improvement of rookie's learner over each method, by games");
}

// Performance profiles: the share of runs needing at most tau moves, and the runs as CSV.
void render_profiles(const std::vector<Row>& rows, ReportOutput& out) {
    for (const long g : {10'000L, 100'000L}) {
        auto profile = learning_chart("Performance profiles after " + grouped(g) + " games",
                                      "share of runs at most tau", "tau: exact mean white moves");
        profile.y_min = 0.0;
        profile.y_max = 1.0;
        profile.x_min = 7.0;
        profile.x_max = 12.0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const auto s = scores(rows[i], g);
            if (!s) continue;
            plot::Series line{.label = std::string(rows[i].method->key), .color = plot::colour(i)};
            for (double tau = 7; tau <= 12.0001; tau += 0.025) {
                const double share = double(std::count_if(s->begin(), s->end(),
                                                          [&](double v) { return v <= tau; })) /
                                     double(s->size());
                line.x.push_back(tau);
                line.y.push_back(share);
            }
            profile.series.push_back(line);
        }
        out.svg(fmt::format("compare_profile_{}.svg", g), plot::render(profile),
                "performance profiles after " + grouped(g) + " games");
    }
    std::string csv = "method,seed,games,exact_mean_white_moves,draw_probability,seconds\n";
    for (const Row& r : rows)
        for (const auto& [seed, run] : r.runs)
            for (const auto& p : run.curve)
                csv += fmt::format("{},{},{},{},{},{}\n", r.method->method, seed, p.games,
                                   fixed(p.mean_white_moves, 6), fixed(p.draw_probability, 6),
                                   fixed(p.seconds, 3));
    out.md += out.csv("compare.csv", csv) + "\n\n";
}

}  // namespace compared
}  // namespace

void compare_report(ReportInput& in, ReportOutput& out) {
    const std::vector<compared::Row> rows = compared::read_rows(in);
    if (rows.empty()) return;
    progress(in, "learners compared");
    out.md += "## Learners compared, with rliable's statistics\n\n";
    out.md +=
        "rookie's own learner (the ladder's last rung, identical to `rookie train`) beside the "
        "baseline runs stored: sb3-contrib's MaskablePPO with its library defaults "
        "(bench/sb3_maskable_ppo.py: gamma 0.9, 8 environments, an MlpPolicy; untuned) on "
        "`KRK-v0`'s relational view (the same 26 relations and 27 r-actions) and board view, "
        "the DQN on either view (`python3 -m rookie.dqn`: untuned, or --tuned with the "
        "settings chosen on development seeds 2001-2003 by bench/dqn_tune.py), and the same "
        "model-based learner over positions and moves. Each run's greedy "
        "policy is evaluated exactly over all 175,168 starts against the random king, bare; a "
        "run that draws from more than 0.1% of the starts scores as worse than any that mates. "
        "Each cell: the interquartile mean (IQM) of the runs' exact mean white moves [95% "
        "stratified bootstrap interval: 10,000 resamples of the runs within each task; with one "
        "task, KRK against the random king, that is the percentile bootstrap over each method's "
        "runs at the budget]; \"draws\" where the IQM is a "
        "drawing run's. The seeds are evaluation seeds (101 and up): none of them was used to "
        "choose a setting.\n\n";
    compared::render_tables(rows, out);
    compared::render_charts(rows, out);
    compared::render_profiles(rows, out);
}

}  // namespace rookie
