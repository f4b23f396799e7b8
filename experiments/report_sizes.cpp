// The report's "KRK board sizes" section: the policies learned on another board than 8x8 played
// on every n of the report's sizes, exactly over all starts, beside the hand-made strategy,
// DTM-optimal play, expectimax's optimum and a policy learned on n itself with as many games.

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "domains/krk/learned.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "plot/svg.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie {

namespace {

// At most this many transferred policies (by name), to bound the section's time.
constexpr std::size_t MaxTransferred = 3;

struct Learned {
    const store::StoredPolicy* policy = nullptr;
    learn::QTable q;
};

// One policy on one board: against the random king and the optimal defender.
struct Played {
    double random = NAN, random_draw = NAN, optimal = NAN;
    std::size_t optimal_forced_draws = 0;
};

struct SizeRow {
    int n = 0;
    std::size_t starts = 0;
    double optimum = NAN, tablebase = NAN;
    Played manual;
    std::vector<Played> transferred;    // as the transferred policies
    std::vector<std::string> native;    // the policy learned on n with the same games, per
    std::vector<Played> native_played;  // transferred policy ("" and NAN where none)
};

Played play(const sized::SizedGraph& g, const SizedMovePolicy& policy) {
    const ExactEvaluation r = evaluate_exact(g, policy, Defender::Random);
    const ExactEvaluation o = evaluate_exact(g, policy, Defender::Optimal);
    return {r.mean_white_moves, r.draw_probability_mean, o.mean_white_moves, o.forced_draw_starts};
}

std::string cell(double v, int digits = 3) {
    return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-";
}

// The n of the board a KRK policy learned on.
int board_of(const store::StoredPolicy& p) {
    const auto env = environment_of(p.info);
    return env ? env->board_size : 8;
}

// A policy learned on board n with the same number of games and method as `like`.
const store::StoredPolicy* native_policy(const std::vector<store::StoredPolicy>& all, int n,
                                         const store::StoredPolicy& like) {
    for (const auto& p : all)
        if (board_of(p) == n && p.info.episodes == like.info.episodes &&
            p.info.method == like.info.method && &p != &like)
            return &p;
    return nullptr;
}

// The section's figures: the transferred policies and one row per board size.
struct SizesSection {
    std::vector<Learned> moved;
    std::vector<SizeRow> rows;
};

SizeRow size_row(int n, const std::vector<Learned>& moved,
                 const std::vector<store::StoredPolicy>& all) {
    const sized::SizedTablebase tb = sized::build_sized_tablebase(n);
    const sized::SizedGraph g(tb);
    SizeRow row{.n = n, .starts = g.white_count()};
    const auto values = sized_expectimax_values(g);
    double sum = 0;
    for (double v : values) sum += v;
    row.optimum = values.empty() ? NAN : sum / double(values.size());
    row.tablebase =
        evaluate_exact(g, sized_tablebase_policy(tb), Defender::Random).mean_white_moves;
    row.manual = play(g, krk::sized_manual_policy());
    for (const auto& m : moved) {
        row.transferred.push_back(play(g, krk::sized_learned_policy(m.q)));
        const store::StoredPolicy* native = native_policy(all, n, *m.policy);
        row.native.push_back(native ? native->info.name : "");
        if (native) {
            const learn::QTable q = from_policy(*native);
            row.native_played.push_back(play(g, krk::sized_learned_policy(q)));
        } else {
            row.native_played.push_back({});
        }
    }
    return row;
}

// Nothing when no policy learned off 8x8 is stored and no sizes were asked for.
std::optional<SizesSection> compute_sizes(ReportInput& in) {
    SizesSection section;
    for (const auto& p : in.policies)
        if (board_of(p) != 8 && section.moved.size() < MaxTransferred)
            section.moved.push_back({&p, from_policy(p)});
    if (section.moved.empty() && in.sizes.empty()) return std::nullopt;
    std::vector<int> sizes = in.sizes;
    if (sizes.empty())
        for (int n = 4; n <= 10; ++n) sizes.push_back(n);
    for (int n : sizes) {
        section.rows.push_back(size_row(n, section.moved, in.policies));
        progress(in, fmt::format("board {}x{}", n, n));
    }
    return section;
}

void render_intro(const SizesSection& s, ReportOutput& out) {
    out.md += "## KRK board sizes\n\n";
    out.md += fmt::format(
        "Each policy plays on every n x n board of {}..{}, exactly over all starts, with no "
        "further learning: the r-states mean the same on every board (docs/relations.md). "
        "Mean white moves against the random king; against the optimal defender the learned "
        "policies play bare (`rookie eval --size N` plays them under the n x n shield): a mean "
        "where they "
        "mate from every start, else the number of starts from which that defender holds a "
        "draw (forced).\n\n",
        s.rows.front().n, s.rows.back().n);
    for (const auto& m : s.moved)
        out.md += fmt::format(
            "- `{}`: learned on {}x{} in {} games ({}, seed {}), {:.2f} s of "
            "learning\n",
            m.policy->info.name, board_of(*m.policy), board_of(*m.policy), m.policy->info.episodes,
            m.policy->info.method, m.policy->info.seed, m.policy->info.learning_seconds);
    if (!s.moved.empty()) out.md += "\n";
}

std::string forced_or_mean(std::size_t forced, double mean) {
    return forced ? fmt::format("{} forced", forced) : cell(mean);
}

// One board's row of the Markdown table and of the CSV.
void render_row(const SizeRow& r, std::string& md, std::string& csv) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} |", r.n, r.starts, cell(r.optimum),
                      cell(r.tablebase), cell(r.manual.random),
                      forced_or_mean(r.manual.optimal_forced_draws, r.manual.optimal));
    csv +=
        fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f},{}", r.n, r.starts, r.optimum, r.tablebase,
                    r.manual.random, r.manual.optimal, r.manual.optimal_forced_draws);
    for (std::size_t k = 0; k < r.transferred.size(); ++k) {
        const Played& t = r.transferred[k];
        const double native = r.native_played[k].random;
        md += fmt::format(" {}{} | {} | {} |", cell(t.random),
                          t.random_draw >= 5e-5 ? fmt::format(", draws {:.4f}", t.random_draw) : "",
                          forced_or_mean(t.optimal_forced_draws, t.optimal),
                          r.native[k].empty() ? "-" : cell(native) + " (`" + r.native[k] + "`)");
        csv += fmt::format(",{:.6f},{:.6f},{:.6f},{},{},{}", t.random, t.random_draw, t.optimal,
                           t.optimal_forced_draws, csv_text(r.native[k]),
                           std::isfinite(native) ? fmt::format("{:.6f}", native) : "");
    }
    md += "\n";
    csv += "\n";
}

void render_table(const SizesSection& s, ReportOutput& out) {
    std::string head =
        "| n | starts | optimum | tablebase | hand-made | hand-made, optimal defender |";
    std::string rule = "|---:|---:|---:|---:|---:|---:|";
    std::string csv = "n,starts,optimum,tablebase,manual_random,manual_optimal,manual_forced";
    for (const auto& m : s.moved) {
        head += fmt::format(" `{}` | `{}`, optimal defender | learned on n, same games |",
                            m.policy->info.name, m.policy->info.name);
        rule += "---:|---:|---:|";
        csv +=
            fmt::format(",{0}_random,{0}_draw,{0}_optimal,{0}_forced,native_policy,native_random",
                        m.policy->info.name);
    }
    out.md += head + "\n" + rule + "\n";
    csv += "\n";
    for (const auto& r : s.rows) render_row(r, out.md, csv);
    out.md += "\n" + out.csv("board_sizes.csv", csv) + "\n\n";
}

// Mean white moves against n, the random king.
void render_plot(const SizesSection& s, ReportOutput& out) {
    plot::LineChart chart{.title = "KRK on n x n: mean white moves against the random king (exact)",
                          .x_label = "board size n",
                          .y_label = "white moves (exact mean over all starts)",
                          .y_min = 0.0};
    auto series = [&](std::string label, auto value, std::size_t colour, bool dashed = false) {
        plot::Series line{.label = std::move(label),
                          .color = plot::colour(colour),
                          .dashed = dashed,
                          .markers = true};
        for (const auto& r : s.rows) {
            const double v = value(r);
            if (!std::isfinite(v)) continue;
            line.x.push_back(r.n);
            line.y.push_back(v);
        }
        if (!line.x.empty()) chart.series.push_back(std::move(line));
    };
    series(
        "expectimax optimum", [](const SizeRow& r) { return r.optimum; }, 0, true);
    series(
        "tablebase (DTM-optimal)", [](const SizeRow& r) { return r.tablebase; }, 1, true);
    series(
        "hand-made", [](const SizeRow& r) { return r.manual.random; }, 2);
    for (std::size_t k = 0; k < s.moved.size(); ++k) {
        const auto& info = s.moved[k].policy->info;
        const int n = board_of(*s.moved[k].policy);
        series(
            fmt::format("{} (learned on {}x{})", info.name, n, n),
            [k](const SizeRow& r) { return r.transferred[k].random; }, 3 + 2 * k);
        series(
            fmt::format("learned on n, {} games", info.episodes),
            [k](const SizeRow& r) { return r.native_played[k].random; }, 4 + 2 * k);
    }
    out.svg("board_sizes.svg", plot::render(chart), "mean white moves against the board size");
}

}  // namespace

void sizes_report(ReportInput& in, ReportOutput& out) {
    const auto section = compute_sizes(in);
    if (!section) return;
    render_intro(*section, out);
    render_table(*section, out);
    render_plot(*section, out);
}

}  // namespace rookie
