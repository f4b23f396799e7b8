// The report's "Ablation ladder" section: the runs of `rookie sweep --ladder`
// (experiments/ladder.hpp) from every database merged, as a table over seeds at each budget, the
// games each rung needs to reach the marks, what each step of the ladder buys (paired over
// seeds), and the curves.

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "base/statistics.hpp"
#include "experiments/ladder.hpp"
#include "experiments/paper.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "plot/svg.hpp"
#include "store/baseline_table.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

// One row: a rung, an order, bare or shielded, and its runs by seed.
struct Row {
    const LadderRung* rung = nullptr;
    std::string order;
    bool shielded = false;
    std::map<long long, store::BaselineRun> runs;  // by seed
    [[nodiscard]] std::string label() const {
        const std::string o = order == "none"       ? "no order"
                              : order == "handmade" ? "hand-made order"
                                                    : "shuffled order";
        return fmt::format("{}, {}{}", rung->title, o, shielded ? ", shield" : "");
    }
};

std::vector<Row> read_rows(const ReportInput& in) {
    std::vector<Row> rows;
    for (const LadderRung& rung : ladder_rungs())
        for (const std::string& order : rung.orders)
            for (const bool shielded : {false, true}) rows.push_back({&rung, order, shielded, {}});
    bool any = false;
    auto all = krk_baselines_by_seed(in);
    for (Row& r : rows)
        if (auto it = all.find(ladder_method(*r.rung, r.order, r.shielded)); it != all.end()) {
            r.runs = std::move(it->second);
            any = true;
        }
    if (!any) return {};
    std::erase_if(rows, [](const Row& r) { return r.runs.empty(); });
    return rows;
}

// The budgets the table shows: those of 1,000, 5,000, 20,000, 100,000 and 1,000,000 that every
// run of some row reached.
std::vector<long> budgets(const std::vector<Row>& rows) {
    std::vector<long> out;
    for (const long g : {1000L, 5000L, 20'000L, 100'000L, 1'000'000L})
        if (std::any_of(rows.begin(), rows.end(), [g](const Row& r) {
                return std::all_of(r.runs.begin(), r.runs.end(),
                                   [g](const auto& s) { return point_at(s.second, g) != nullptr; });
            }))
            out.push_back(g);
    return out;
}

// "9.305 [9.220, 9.405]; draws 0.1%" over the row's seeds at `games`; "-" when a seed lacks it.
std::string cell(const Row& r, long games) {
    std::vector<double> means, draws;
    std::size_t never = 0;
    for (const auto& [seed, run] : r.runs) {
        const auto* p = point_at(run, games);
        if (!p) return "-";
        draws.push_back(p->draw_probability);
        if (std::isfinite(p->mean_white_moves))
            means.push_back(p->mean_white_moves);
        else
            ++never;
    }
    const double draw = mean_of(draws) * 100;
    const std::string d = draw >= 1 ? fmt::format("{:.1f}%", draw) : fmt::format("{:.2f}%", draw);
    if (means.empty()) return fmt::format("mates nowhere; draws {}", d);
    const SeedSummary s = summarize_seeds(means);
    return fmt::format("{:.3f} [{:.3f}, {:.3f}]; draws {}{}", s.mean, s.lo, s.hi, d,
                       never == 1 ? " (1 seed mates nowhere)"
                       : never    ? fmt::format(" ({} seeds mate nowhere)", never)
                                  : "");
}

std::string reach(const Row& r, double mark) {
    std::vector<std::optional<long>> games;
    for (const auto& [seed, run] : r.runs) {
        std::optional<long> first;
        for (const auto& p : run.curve)
            if (std::isfinite(p.mean_white_moves) && p.mean_white_moves <= mark &&
                p.draw_probability <= paper::MarkMaxDraw) {
                first = long(p.games);
                break;
            }
        games.push_back(first);
    }
    return to_text(reaching(games));
}

// A step of the ladder: from one row to the next, paired over the seeds both have.
struct Step {
    std::string what, from, to;  // from and to: ladder_method keys
};

const std::vector<Step>& steps() {
    static const std::vector<Step> all{
        {"the actions abstracted (moves to r-actions, positions kept, no hand-made order)",
         "ladder/position-moves/none/bare", "ladder/position-ractions/shuffled/bare"},
        {"the states abstracted (positions to r-states, shuffled order)",
         "ladder/position-ractions/shuffled/bare", "ladder/rstate-ractions/shuffled/bare"},
        {"the hand-made order (r-states x r-actions)", "ladder/rstate-ractions/shuffled/bare",
         "ladder/rstate-ractions/handmade/bare"},
        {"the shield (r-states x r-actions, hand-made order)",
         "ladder/rstate-ractions/handmade/bare", "ladder/rstate-ractions/handmade/shield"},
        {"full sweeps after each game (rookie's default learner)",
         "ladder/rstate-ractions/handmade/bare", "ladder/rstate-full/handmade/bare"},
    };
    return all;
}

const Row* find_row(const std::vector<Row>& rows, const std::string& method) {
    for (const Row& r : rows)
        if (ladder_method(*r.rung, r.order, r.shielded) == method) return &r;
    return nullptr;
}

// The change in draw probability (percentage points) and, where both mate everywhere they
// count, in mean white moves, paired over seeds.
std::string step_cell(const Row& from, const Row& to, long games) {
    std::vector<double> moves, draws;
    bool all_moves = true;
    for (const auto& [seed, a] : from.runs) {
        const auto b = to.runs.find(seed);
        if (b == to.runs.end()) continue;
        const auto *p = point_at(a, games), *q = point_at(b->second, games);
        if (!p || !q) continue;
        draws.push_back((q->draw_probability - p->draw_probability) * 100);
        if (std::isfinite(p->mean_white_moves) && std::isfinite(q->mean_white_moves))
            moves.push_back(q->mean_white_moves - p->mean_white_moves);
        else
            all_moves = false;
    }
    if (draws.empty()) return "-";
    // Draws that change by less than 0.00005 points on every seed are not shown.
    std::string out;
    if (std::any_of(draws.begin(), draws.end(), [](double v) { return std::abs(v) >= 5e-5; })) {
        const SeedSummary d = summarize_seeds(draws);
        out = fmt::format("draws {:+.2f} pp [{:+.2f}, {:+.2f}]", d.mean, d.lo, d.hi);
    }
    if (all_moves && !moves.empty()) {
        const SeedSummary m = summarize_seeds(moves);
        out += fmt::format("{}moves {:+.3f} [{:+.3f}, {:+.3f}]", out.empty() ? "" : "; ", m.mean,
                           m.lo, m.hi);
    }
    return out + fmt::format(" ({} seeds)", draws.size());
}

void render_tables(const std::vector<Row>& rows, const std::vector<long>& shown,
                   ReportOutput& out) {
    std::string head = "| rung, order | seeds |", rule = "|---|---:|";
    for (const long g : shown) {
        head += fmt::format(" {} games |", grouped(g));
        rule += "---|";
    }
    out.md += head + "\n" + rule + "\n";
    for (const Row& r : rows) {
        out.md += fmt::format("| {} | {} |", r.label(), r.runs.size());
        for (const long g : shown) out.md += " " + cell(r, g) + " |";
        out.md += "\n";
    }
    out.md += fmt::format(
        "\nGames until the greedy policy is at or below each figure and draws from at most "
        "{:.1f}% of the starts (the median over seeds, a seed that never gets there counted as "
        "slower than every other):\n\n| rung, order | to 12.07 | to 10 | to 9 | to 8 |\n"
        "|---|---|---|---|---|\n",
        paper::MarkMaxDraw * 100);
    for (const Row& r : rows)
        out.md += fmt::format("| {} | {} | {} | {} | {} |\n", r.label(), reach(r, 12.07),
                              reach(r, 10), reach(r, 9), reach(r, 8));
    out.md +=
        "\nWhat each step buys: the change from one row to the next, paired over the seeds both "
        "have (mean [95% bootstrap interval over seeds]); draws in percentage points, moves "
        "where both policies mate from the starts that count (negative is better for both):\n\n";
    out.md += "| step |";
    for (const long g : shown) out.md += fmt::format(" {} games |", grouped(g));
    out.md += "\n|---|";
    for (std::size_t k = 0; k < shown.size(); ++k) out.md += "---|";
    out.md += "\n";
    for (const Step& s : steps()) {
        const Row *from = find_row(rows, s.from), *to = find_row(rows, s.to);
        if (!from || !to) continue;
        out.md += "| " + s.what + " |";
        for (const long g : shown) out.md += " " + step_cell(*from, *to, g) + " |";
        out.md += "\n";
    }
    out.md += "\n";
}

// A row's curve: the mean over seeds at each checkpoint of its first run, of `value`; NaN where
// a seed lacks the point or `keep` refuses the means.
template <class Value, class Keep>
plot::Series curve(const Row& r, std::size_t colour, Value value, Keep keep) {
    plot::Series out{.label = r.label(), .color = plot::colour(colour), .markers = true};
    for (const auto& p : r.runs.begin()->second.curve) {
        std::vector<double> vs, draws;
        for (const auto& [seed, run] : r.runs)
            if (const auto* q = point_at(run, long(p.games))) {
                vs.push_back(value(*q));
                draws.push_back(q->draw_probability);
            }
        const bool all =
            vs.size() == r.runs.size() &&
            std::all_of(vs.begin(), vs.end(), [](double v) { return std::isfinite(v); });
        const double mean = all ? mean_of(vs) : NAN;
        out.x.push_back(std::log10(double(p.games)));
        out.y.push_back(all && keep(mean, mean_of(draws)) ? mean : NAN);
    }
    return out;
}

std::string csv_of(const std::vector<Row>& rows) {
    std::string csv =
        "rung,order,shield,seed,games,exact_mean_white_moves,draw_probability,"
        "mates,forced_draws,learning_seconds\n";
    for (const Row& r : rows)
        for (const auto& [seed, run] : r.runs)
            for (const auto& p : run.curve)
                csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", r.rung->key, r.order,
                                   r.shielded ? "progress" : "none", seed, p.games,
                                   fixed(p.mean_white_moves, 6), fixed(p.draw_probability, 6),
                                   p.mates, p.forced_draws, fixed(p.seconds, 3));
    return csv;
}

void render_charts(const std::vector<Row>& rows, ReportOutput& out) {
    const std::string x = "log10 of the games learned from";
    auto bare = learning_chart("Bare: the means that draw at most 1% and need at most 16",
                               "exact mean white moves", x);
    auto shielded = learning_chart("Under the shield (never a draw)", "exact mean white moves", x);
    auto draws = learning_chart("Bare: draws", "draw probability", x);
    draws.y_max = 1.0;
    auto moves = [](const store::BaselinePoint& p) { return p.mean_white_moves; };
    auto drawn = [](const store::BaselinePoint& p) { return p.draw_probability; };
    std::size_t colour = 0;
    for (const Row& r : rows) {
        if (r.shielded) {
            shielded.series.push_back(
                curve(r, colour - 1, moves, [](double, double) { return true; }));
            continue;
        }
        bare.series.push_back(
            curve(r, colour, moves, [](double m, double d) { return d <= 0.01 && m <= 16; }));
        draws.series.push_back(curve(r, colour++, drawn, [](double, double) { return true; }));
    }
    for (auto* c : {&bare, &shielded, &draws}) c->x_min = 3;
    for (const double mark : paper::Marks)
        for (auto* c : {&bare, &shielded})
            c->references.push_back({.label = fmt::format("{}", mark), .y = mark});
    out.svg("ladder_moves.svg", plot::render(bare), "the ladder's exact mean moves by games, bare");
    out.svg("ladder_shield.svg", plot::render(shielded),
            "the ladder's exact mean moves by games, under the shield");
    out.svg("ladder_draws.svg", plot::render(draws), "the ladder's draw probability by games");
    out.md += out.csv("ladder.csv", csv_of(rows)) + "\n\n";
}

}  // namespace

void ladder_report(ReportInput& in, ReportOutput& out) {
    const std::vector<Row> rows = read_rows(in);
    if (rows.empty()) return;
    progress(in, "ablation ladder");
    out.md += "## The ablation ladder: what each ingredient buys\n\n";
    out.md +=
        "`rookie sweep --ladder`: one learner (model-based, epsilon 0.5, gamma 0.9, sweeping "
        "after each game the states that game visited, last first) on three representations of "
        "8x8 KRK against the random king, with the same games and seeds: positions x moves (no "
        "abstraction: flat tabular learning over 175,168 positions and their legal moves), "
        "positions x r-actions (the actions abstracted) and r-states x r-actions (the paper's). "
        "The orders are the priors: ties and unvisited states go to the hand-made strategy's "
        "first applicable r-action (hand-made), to a random order fixed by the seed (shuffled), "
        "or, over moves, to the move generator's first legal move (no order). The shield is the "
        "progress shield, built from the hand-made strategy's proof. The last rung, full sweeps, "
        "is rookie's default learner (`rookie train`). Each cell: the greedy policy's exact mean "
        "white moves over the starts it does not draw from for certain, mean over seeds [95% "
        "bootstrap interval over seeds], and its mean draw probability over all starts; a "
        "policy that draws from most starts has a small mean over the few it mates from, so read "
        "both.\n\n";
    render_tables(rows, budgets(rows), out);
    render_charts(rows, out);
}

}  // namespace rookie
