// The report's KRK sections: the tablebase against docs/reference.md, every strategy evaluated
// exactly over all starts (and by the paper's protocol), expected moves by starting DTM, the
// learning curves of the stored experiments, and the r-space with where each policy loses.
//
// The strategies are evaluated once (krk_report); the by-DTM plot, the learning curves'
// reference lines and the r-space sections read those rows.

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "board/fen.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/analysis.hpp"
#include "experiments/paper.hpp"
#include "experiments/policies.hpp"
#include "experiments/probe.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "experiments/rspace.hpp"
#include "experiments/strategies.hpp"
#include "plot/svg.hpp"
#include "ractions/ractions.hpp"
#include "relations/relations.hpp"
#include "tablebase/play.hpp"
#include "tablebase/reference.hpp"

namespace rookie {

using krk::raction_name;

constexpr int DiagnosisPictures = 3;  // the most aliased r-states drawn in the report

namespace {

// Experiments of this many runs or more have only their first seed in the strategies table
// (the methods section shows every seed, from their stored checkpoints).
constexpr std::size_t ManySeeds = 2;

// One row of the strategies table: a built-in strategy or a stored policy, evaluated.
struct StrategyRow {
    std::string name, source;
    std::string_view strategy;                    // the built-in's name; "learned" for a policy
    const store::StoredPolicy* policy = nullptr;  // a learned row's policy
    std::optional<learn::QTable> q;               // and its Q-table
    bool shielded = false;                        // a learned row under the progress shield
    ExactEvaluation random, optimal;
    double dtm_optimal_share = 0;
    PlayedGames protocol;
    std::array<double, MaxDtm + 1> by_dtm{};  // mean expected moves by starting DTM
};

// What the KRK sections share, computed once.
struct KrkFigures {
    StrategyContext& ctx;
    std::vector<StrategyRow> rows;  // in the table's order
    std::vector<Experiment> experiments;
    std::optional<double> best_rspace;  // the best r-space policy's mean (BestRandomPolicy)

    [[nodiscard]] const StrategyRow* row_of(const store::StoredPolicy& p) const {
        for (const auto& r : rows)
            if (r.policy == &p && !r.shielded) return &r;
        return nullptr;
    }
    // The optimum against the random king: the expectimax row's mean when the table has it,
    // else the context's (either way expectimax is evaluated exactly once).
    [[nodiscard]] double optimum() const {
        for (const auto& r : rows)
            if (r.strategy == "expectimax") return r.random.mean_white_moves;
        return ctx.optimum();
    }
};

// ---- the tablebase ----

void tablebase_histogram(const TablebaseStats& s, ReportOutput& out) {
    std::string csv = "dtm,white,white_reference,black,black_reference\n";
    plot::BarChart chart{.title = "Positions by depth to mate",
                         .x_label = "DTM (white moves)",
                         .y_label = "positions"};
    plot::BarGroup wg{.label = "white to move", .color = plot::colour(0)},
        wr{.label = "white, reference", .color = "#9ecae1"},
        bg{.label = "black to move", .color = plot::colour(1)},
        br{.label = "black, reference", .color = "#fcae91"};
    long differences = 0;
    for (std::size_t d = 0; d <= std::size_t(MaxDtm); ++d) {
        const long white = s.histogram[0][d], black = s.histogram[1][d];
        const long white_ref = reference::WhiteHistogram[d],
                   black_ref = reference::BlackHistogram[d];
        csv += fmt::format("{},{},{},{},{}\n", d, white, white_ref, black, black_ref);
        chart.categories.push_back(std::to_string(d));
        wg.values.push_back(double(white));
        wr.values.push_back(double(white_ref));
        bg.values.push_back(double(black));
        br.values.push_back(double(black_ref));
        differences += (white != white_ref) + (black != black_ref);
    }
    chart.groups = {wg, wr, bg, br};
    out.svg("tablebase_histogram.svg", plot::render(chart), "DTM histograms");
    out.md += fmt::format(
        "The DTM histograms of both sides ({}) differ from the reference in {} of 34 bins.\n\n",
        out.csv("tablebase_histogram.csv", csv), differences);
}

void tablebase_section(const Tablebase& tb, ReportOutput& out) {
    const TablebaseStats s = compute_stats(tb);
    out.md += "## The tablebase\n\n";
    out.md +=
        "Computed by retrograde analysis, checked against docs/reference.md's published "
        "counts.\n\n";
    out.md += "| figure | rookie | reference |\n|---|---:|---:|\n";
    for (const auto& r : reference_counts(s))
        out.md += fmt::format("| {} | {} | {} |\n", r.figure, r.rookie, r.reference);
    out.md += fmt::format("| mean DTM, white to move | {} | {} |\n", fixed(s.mean_white_dtm),
                          fixed(reference::MeanWhiteDtm));
    out.md += "\n";
    tablebase_histogram(s, out);
}

// ---- evaluating the strategies ----

// The share of the policy's move probability, averaged over all starts, on DTM-optimal moves.
double dtm_optimal_share(const PositionGraph& g, const Tablebase& tb, const MovePolicy& policy) {
    double sum = 0;
    MoveDistribution dist;
    for (std::uint32_t w = 0; w < g.white_count(); ++w) {
        const Position& p = g.white_position(w);
        dist.clear();
        policy(p, dist);
        const MoveList best = tb.best_moves(p);
        double on = 0, total = 0;
        for (const auto& wm : dist) {
            total += wm.weight;
            for (Move m : best)
                if (m == wm.move) on += wm.weight;
        }
        if (total > 0) sum += on / total;
    }
    return sum / g.white_count();
}

// The mean expected moves of the starts of each DTM (NaN where no start has a finite one).
std::array<double, MaxDtm + 1> mean_by_dtm(const ExactEvaluation& e, const std::vector<int>& dtm) {
    std::array<double, MaxDtm + 1> sum{}, n{}, out{};
    for (std::size_t i = 0; i < dtm.size(); ++i) {
        const double moves = e.expected_moves[i];
        if (dtm[i] < 0 || !std::isfinite(moves)) continue;
        sum[std::size_t(dtm[i])] += moves;
        n[std::size_t(dtm[i])] += 1;
    }
    for (std::size_t d = 0; d <= std::size_t(MaxDtm); ++d)
        out[d] = n[d] > 0 ? sum[d] / n[d] : std::nan("");
    return out;
}

// Evaluates the row's policy exactly against both defenders and by the paper's protocol; a
// shielded row through the shield's own exact evaluation (its policy has no memory).
void evaluate_row(StrategyRow& r, const MovePolicy& policy, StrategyContext& ctx,
                  const std::vector<int>& start_dtm, std::uint64_t seed,
                  const krk::Shield* shield = nullptr) {
    const PositionGraph& graph = ctx.graph();
    r.random = shield ? krk::evaluate_shielded(*shield, Defender::Random)
                      : evaluate_exact(graph, policy, Defender::Random);
    r.optimal = shield ? krk::evaluate_shielded(*shield, Defender::Optimal)
                       : evaluate_exact(graph, policy, Defender::Optimal);
    r.dtm_optimal_share = dtm_optimal_share(graph, ctx.tablebase(), policy);
    r.protocol = play_protocol(policy, Defender::Random, ctx.tablebase(), 100, 3, seed);
    r.by_dtm = mean_by_dtm(r.random, start_dtm);
}

std::string learned_source(const store::PolicyRow& p) {
    if (p.schedule == PolicyIterationSchedule) return "best r-space policy (policy iteration)";
    return fmt::format("rQ-learning, {} episodes, alpha {} {}, seed {}", p.episodes,
                       p.schedule == "visits" ? "1/n" : fmt::format("{}", p.alpha),
                       p.traces ? "Q(lambda)" : "one-step", p.seed);
}

// The built-in strategies in the table, around the learned rows; `always`: whatever
// --strategy asks for (the r-space section falls back on the hand-made strategy).
struct BuiltIn {
    std::string_view name, source;
    bool always = false;
};
constexpr std::array<BuiltIn, 2> Before = {
    {{"random", "uniform over the legal moves"},
     {"manual", "the hand-made strategy (first applicable r-action)", true}}};
constexpr std::array<BuiltIn, 2> After = {{{"tablebase", "uniform over the DTM-optimal moves"},
                                           {"expectimax", "optimal against the random king"}}};

// Every row of the strategies table, evaluated: the built-ins asked for and every policy.
std::vector<StrategyRow> evaluate_strategies(const ReportInput& in, StrategyContext& ctx) {
    const PositionGraph& graph = ctx.graph();
    std::vector<int> start_dtm(graph.white_count());
    for (std::uint32_t i = 0; i < graph.white_count(); ++i)
        start_dtm[i] = ctx.tablebase().probe(graph.white_position(i)).dtm.value_or(-1);
    std::vector<StrategyRow> rows;
    auto built_in = [&](const BuiltIn& b) {
        if (!b.always && !in.strategies.empty() &&
            std::find(in.strategies.begin(), in.strategies.end(), b.name) == in.strategies.end())
            return;
        StrategyRow r{
            .name = std::string(b.name), .source = std::string(b.source), .strategy = b.name};
        evaluate_row(r, *make_strategy(b.name, ctx), ctx, start_dtm, in.seed);
        rows.push_back(std::move(r));
        progress(in, "evaluated " + rows.back().name);
    };
    for (const BuiltIn& b : Before) built_in(b);
    // An experiment of several seeds is there through its first seed.
    std::map<std::string, std::size_t> runs;
    for (const auto& p : in.policies) ++runs[p.info.experiment];
    std::map<std::string, bool> shown;
    for (const auto& p : in.policies) {
        if (runs[p.info.experiment] >= ManySeeds && std::exchange(shown[p.info.experiment], true))
            continue;
        StrategyRow r{.name = "learned: " + p.info.name,
                      .source = learned_source(p.info),
                      .strategy = "learned",
                      .policy = &p,
                      .q = from_policy(p)};
        evaluate_row(r, krk::learned_policy(*r.q, ctx.tables()), ctx, start_dtm, in.seed);
        // The same Q-table as rookie plays it by default: under the progress shield.
        StrategyRow guarded{.name = r.name + " (shield)",
                            .source = "the same under the progress shield",
                            .strategy = "learned",
                            .policy = &p,
                            .q = r.q,
                            .shielded = true};
        const krk::Shield shield(ctx.tables(), ctx.certificate(),
                                 krk::learned_choices(*guarded.q, ctx.tables()));
        krk::ShieldedGame game(shield, krk::ShieldMemory::None);
        const MovePolicy play = [&game](const Position& pos, MoveDistribution& out) {
            game.moves(pos, out);
        };
        evaluate_row(guarded, play, ctx, start_dtm, in.seed, &shield);
        rows.push_back(std::move(r));
        rows.push_back(std::move(guarded));
        progress(in, "evaluated " + rows.back().name);
    }
    for (const BuiltIn& b : After) built_in(b);
    return rows;
}

// ---- the strategies table and expected moves by DTM ----

void strategies_section(const ReportInput& in, const KrkFigures& fig, ReportOutput& out) {
    out.md += "## KRK strategies\n\n";
    out.md += fmt::format(
        "Against the random king (black uniform over its legal moves, the paper's opponent) "
        "and against the optimal defender (black maximises this strategy's expected moves, and "
        "draws when it can). *Looping starts*: starts from which the defender can keep the "
        "game from ever ending in mate; the mean and the largest beside them are over the "
        "other starts only (*mated starts*), and a dash marks a strategy that every start "
        "loops. Rows marked *(shield)* play the learned Q-table under the progress shield "
        "(docs/learner.md), as `rookie eval`, `play` and `uci` do by default: each move "
        "brings the hand-made strategy's proven bound down, so no start loops and no game "
        "lasts more than {} moves. *DTM-optimal*: "
        "the share of the strategy's move probability, averaged over all starts, on moves the "
        "tablebase rates best. The protocol column plays 100 random starts 3 times each "
        "(seed {}).\n\n",
        fig.ctx.certificate().max_bound(), in.seed);
    out.md +=
        "| strategy | vs random king | draw probability | vs optimal defender: mean over "
        "mated starts | largest | looping starts | DTM-optimal | protocol 100 x 3 |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    std::string csv =
        "strategy,source,mean_white_moves,draw_probability,optimal_defender_mean_over_mated,"
        "optimal_defender_max_over_mated,looping_starts,dtm_optimal_share,protocol_mean,protocol_"
        "mates\n";
    for (const auto& r : fig.rows) {
        const bool all_loop = r.optimal.forced_draw_starts == r.optimal.starts;
        out.md += fmt::format(
            "| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.name, fixed(r.random.mean_white_moves),
            fixed(r.random.draw_probability_mean, 6),
            all_loop ? "-" : fixed(r.optimal.mean_white_moves),
            all_loop ? "-" : fixed(r.optimal.max_white_moves, 0), r.optimal.forced_draw_starts,
            fixed(r.dtm_optimal_share, 4), fixed(r.protocol.mean_white_moves, 2));
        csv += fmt::format(
            "{},{},{:.6f},{:.6f},{},{},{},{:.6f},{:.4f},{}\n", csv_text(r.name), csv_text(r.source),
            r.random.mean_white_moves, r.random.draw_probability_mean,
            all_loop ? std::string("") : fmt::format("{:.6f}", r.optimal.mean_white_moves),
            all_loop ? std::string("") : fmt::format("{:.0f}", r.optimal.max_white_moves),
            r.optimal.forced_draw_starts, r.dtm_optimal_share, r.protocol.mean_white_moves,
            r.protocol.mates);
    }
    out.md += fmt::format("| paper: hand-made strategy | | | | | | | {} |\n", paper::HandMade);
    out.md += fmt::format("| paper: rQ-learning, 5,000 games | | | | | | | {} |\n", paper::Learned);
    out.md +=
        fmt::format("| docs/reference.md: the optimum | {} | 0 | | | | | |\n\n", paper::Optimum);
    out.md += "Sources: ";
    for (const auto& r : fig.rows) out.md += fmt::format("*{}*: {}; ", r.name, r.source);
    out.md += "\n\n" + out.csv("strategies.csv", csv) + "\n\n";
}

void by_dtm_section(const KrkFigures& fig, ReportOutput& out) {
    plot::LineChart chart{.title = "Expected white moves by the start's depth to mate",
                          .x_label = "DTM of the start (white moves against perfect defence)",
                          .y_label = "expected white moves against the random king",
                          .y_min = 0.0};
    std::string csv = "strategy";
    for (int d = 1; d <= MaxDtm; ++d) csv += fmt::format(",dtm{}", d);
    csv += "\n";
    for (std::size_t i = 0; i < fig.rows.size(); ++i) {
        const StrategyRow& r = fig.rows[i];
        if (r.strategy == "random") continue;  // off the scale (hundreds of moves)
        plot::Series s{.label = r.name, .color = plot::colour(i), .markers = true};
        csv += csv_text(r.name);
        for (int d = 1; d <= MaxDtm; ++d) {
            s.x.push_back(d);
            s.y.push_back(r.by_dtm[std::size_t(d)]);
            csv += fmt::format(",{:.4f}", r.by_dtm[std::size_t(d)]);
        }
        csv += "\n";
        chart.series.push_back(std::move(s));
    }
    plot::Series dtm{.label = "DTM itself (perfect defence)", .color = "#000000", .dashed = true};
    for (int d = 1; d <= MaxDtm; ++d) dtm.x.push_back(d), dtm.y.push_back(d);
    chart.series.push_back(dtm);
    out.md += "## Expected moves by starting DTM\n\n";
    out.svg("by_dtm.svg", plot::render(chart), "expected moves by starting DTM");
    out.md +=
        "The random strategy is left out of the plot (it needs hundreds of moves); its "
        "row is in [by_dtm.csv](by_dtm.csv).\n\n";
    out.file("by_dtm.csv", csv);
}

// ---- learning curves ----

// The paper's figure, the best r-space policy (where stored) and the optimum.
void add_references(plot::LineChart& chart, const KrkFigures& fig, std::string paper) {
    chart.references.push_back(
        {.label = std::move(paper), .y = paper::Learned, .color = "#ff7f0e"});
    if (fig.best_rspace)
        chart.references.push_back(
            {.label = fmt::format("best r-space policy {:.3f}", *fig.best_rspace),
             .y = *fig.best_rspace,
             .color = "#2ca02c"});
    chart.references.push_back({.label = "optimum 5.708", .y = paper::Optimum, .color = "#000000"});
}

// One experiment's curve over its runs; false when it has none.
bool experiment_chart(const Experiment& e, const KrkFigures& fig, ReportOutput& out) {
    const CurveAcross ex = across(e, CurveValue::Exploring), gr = across(e, CurveValue::Greedy);
    if (ex.x.empty()) return false;
    plot::LineChart chart =
        learning_chart(fmt::format("{}: white moves per game ({} run{})", e.name, e.runs.size(),
                                   e.runs.size() == 1 ? "" : "s"),
                       "white moves per game");
    add_runs(chart, ex, gr,
             {.band = "min-max over runs (exploring)",
              .exploring = "mean over runs, per 500 games (exploring)",
              .greedy = "greedy policy, exact (mean over runs)"});
    add_references(chart, fig, "paper: 12.07 after 5,000 games");
    out.svg(file_name(out, "learning_" + e.name, "svg"), plot::render(chart),
            "learning curve " + e.name);
    return true;
}

// The experiments side by side: each one's greedy policy, exact, at its checkpoints.
void side_by_side(const KrkFigures& fig, ReportOutput& out) {
    plot::LineChart all =
        learning_chart("KRK: the greedy policy's exact mean, experiments side by side",
                       "white moves against the random king (exact)");
    std::size_t k = 0;
    for (const auto& e : fig.experiments) {
        const CurveAcross gr = across(e, CurveValue::Greedy);
        if (gr.x.empty()) continue;
        all.bands.push_back({.x = gr.x, .lo = gr.lo, .hi = gr.hi, .color = plot::colour(k)});
        all.series.push_back({.label = fmt::format("{} (mean of {})", e.name, e.runs.size()),
                              .x = gr.x,
                              .y = gr.mean,
                              .color = plot::colour(k),
                              .markers = true});
        ++k;
    }
    if (k < 2) return;
    add_references(all, fig, "paper: 12.07");
    out.svg("learning_side_by_side.svg", plot::render(all), "learning curves side by side");
}

void learning_section(const KrkFigures& fig, ReportOutput& out) {
    out.md += "## KRK learning curves\n\n";
    std::string csv = "experiment,policy,episode,mean_white_moves,greedy_exact_mean\n";
    int curves = 0;
    for (const auto& e : fig.experiments) {
        for (const auto& r : e.runs)
            for (const auto& c : r.curve)
                csv += fmt::format("{},{},{},{:.4f},{}\n", csv_text(e.name), csv_text(r.info.name),
                                   c.episode, c.mean_steps,
                                   c.greedy_mean ? fmt::format("{:.6f}", *c.greedy_mean) : "");
        curves += experiment_chart(e, fig, out);
    }
    if (!curves) out.md += "No KRK policy with a learning curve is stored.\n\n";
    side_by_side(fig, out);
    out.md += out.csv("learning_curves.csv", csv) + "\n\n";
}

// ---- methods over seeds ----

// An experiment's exact checkpoints over its runs: each episode every run has, its values.
std::map<long, std::vector<double>> checkpoints(const Experiment& e) {
    std::map<long, std::vector<double>> at;
    for (const auto& r : e.runs)
        for (const auto& c : r.curve)
            if (c.greedy_mean) at[long(c.episode)].push_back(*c.greedy_mean);
    std::erase_if(at, [&](const auto& kv) { return kv.second.size() < e.runs.size(); });
    return at;
}

std::string method_label(const store::PolicyRow& p) {
    return fmt::format("{}, {} prior", p.method.empty() ? "qlambda" : p.method,
                       p.prior.starts_with("shuffled") ? "shuffled" : "hand-made");
}

// The methods table's row: the summary over seeds at 1k, 2k, 5k and 20k games.
std::string summary_row(const Experiment& e, const std::map<long, SeedSummary>& summary) {
    std::string row =
        fmt::format("| {} | {} | {} |", e.name, method_label(e.runs.front().info), e.runs.size());
    for (const long games : {1000L, 2000L, 5000L, 20000L}) {
        const auto it = summary.find(games);
        row += it == summary.end()
                   ? " - |"
                   : fmt::format(" {:.3f} [{:.3f}, {:.3f}]; IQM {:.3f}; worst {:.3f} |",
                                 it->second.mean, it->second.lo, it->second.hi, it->second.iqm,
                                 it->second.worst);
    }
    return row + "\n";
}

// The games-to-mark table's row: the paper's marks, the median over seeds.
std::string reach_row(const Experiment& e) {
    std::string row = fmt::format("| {} |", e.name);
    for (const double mark : paper::Marks) {
        std::vector<std::optional<long>> games;
        for (const auto& r : e.runs) games.push_back(games_to_mark(r.curve, mark));
        row += " " + to_text(reaching(games)) + " |";
    }
    return row + "\n";
}

struct MethodsOut {
    plot::LineChart chart =
        learning_chart("KRK: the greedy policy's exact mean over seeds, by method",
                       "white moves against the random king (exact)");
    std::string csv = "experiment,method,prior,episode,runs,mean,ci_lo,ci_hi,iqm,worst\n";
    std::string table =
        "| experiment | method | runs | 1,000 | 2,000 | 5,000 | 20,000 |\n"
        "|---|---|---:|---|---|---|---|\n";
    std::string reach = "| experiment | 12.07 | 10 | 9 | 8 |\n|---|---|---|---|---|\n";
};

// One experiment: its mean over seeds with the 95% interval as a band, and its rows.
void add_method(const Experiment& e, std::size_t colour, MethodsOut& m) {
    plot::Band band{.x = {}, .lo = {}, .hi = {}, .color = plot::colour(colour)};
    plot::Series mean{.label = fmt::format("{} ({} seeds)", e.name, e.runs.size()),
                      .x = {},
                      .y = {},
                      .color = plot::colour(colour),
                      .markers = true};
    const auto& info = e.runs.front().info;
    std::map<long, SeedSummary> summary;
    for (const auto& [episode, values] : checkpoints(e)) {
        const SeedSummary s = summarize_seeds(values);
        summary[episode] = s;
        band.x.push_back(double(episode));
        band.lo.push_back(s.lo);
        band.hi.push_back(s.hi);
        mean.x.push_back(double(episode));
        mean.y.push_back(s.mean);
        m.csv += fmt::format("{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n",
                             csv_text(e.name), csv_text(info.method),
                             info.prior.starts_with("shuffled") ? "shuffled" : "handmade", episode,
                             s.n, s.mean, s.lo, s.hi, s.iqm, s.worst);
    }
    m.chart.bands.push_back(std::move(band));
    m.chart.series.push_back(std::move(mean));
    m.table += summary_row(e, summary);
    m.reach += reach_row(e);
}

// Every experiment of two or more runs with exact checkpoints, as an RL paper reports them:
// the mean over seeds with its 95% bootstrap interval at every checkpoint (plot, bands), the
// interquartile mean and the worst seed at 1k, 2k, 5k and 20k games, and the games each run
// needed to reach 12.07 (the paper), 10, 9 and 8 white moves.
void methods_section(const KrkFigures& fig, ReportOutput& out) {
    std::vector<const Experiment*> shown;
    for (const auto& e : fig.experiments)
        if (e.runs.size() >= 2 && !checkpoints(e).empty()) shown.push_back(&e);
    out.md += "## KRK methods over seeds\n\n";
    if (shown.empty()) {
        out.md +=
            "No experiment of two or more runs with exact checkpoints is stored (`rookie "
            "sweep` makes them; `rookie report --db-dir DIR` merges their databases).\n\n";
        return;
    }
    out.md +=
        "Each experiment's runs differ only in their seed. Values are the greedy policy's "
        "exact mean white moves against the random king at the runs' checkpoints: the mean "
        "over seeds [95% bootstrap interval over seeds], the interquartile mean (IQM) and the "
        "worst seed. The prior is the order ties and unvisited r-states follow: hand-made "
        "(the hand-made strategy's) or shuffled (a random order per seed). Every policy also "
        "falls back on the hand-made strategy's rule that `any_move` is played only when "
        "nothing else is offered.\n\n";
    MethodsOut m;
    for (std::size_t k = 0; k < shown.size(); ++k) add_method(*shown[k], k, m);
    add_references(m.chart, fig, "paper: 12.07 after 5,000 games");
    out.svg("methods_over_seeds.svg", plot::render(m.chart),
            "methods over seeds, 95% bootstrap bands");
    out.md += m.table + "\n";
    out.md +=
        "Games until the greedy policy is at or below each figure and draws from at most 0.1% "
        "of the starts (the first checkpoint that is; the median over seeds, a seed that never "
        "gets there counted as slower than every other):\n\n" +
        m.reach + "\n" + out.csv("methods_over_seeds.csv", m.csv) + "\n\n";
}

// ---- the r-space ----

// Each learned policy's loss split against the best r-space policy (`rookie rspace optimize`).
void loss_split(const ReportInput& in, const KrkFigures& fig, ReportOutput& out) {
    const store::StoredPolicy* best_policy = nullptr;
    for (const auto& p : in.policies)
        if (p.info.name == BestRandomPolicy) best_policy = &p;
    if (!best_policy || !fig.best_rspace || in.policies.size() < 2) return;
    krk::RSpacePolicy best;
    for (const auto& q : best_policy->q) best[static_cast<krk::RState>(q.rstate)] = q.raction;
    const krk::KrkTables& tables = fig.ctx.tables();
    LossSplit split{.optimum = fig.optimum(), .rspace_best = *fig.best_rspace};
    out.md += fmt::format(
        "Where each learned policy's distance from the optimum ({:.4f}) comes from: the "
        "*representation loss* is the best r-space policy found ({:.4f}, `{}`, by policy "
        "iteration: the best found, not a bound, so both losses are estimates) against the "
        "optimum, the *learning loss* the learned policy against it.\n\n| policy "
        "| exact mean | best r-space | optimum | representation loss | learning loss | "
        "r-states choosing otherwise | the costliest of them |\n"
        "|---|---:|---:|---:|---:|---:|---:|---|\n",
        split.optimum, split.rspace_best, BestRandomPolicy);
    std::string csv = "policy,rstate,relations,chosen,best,visit_share,cost,example_fen\n";
    for (const auto& p : in.policies) {
        const StrategyRow* row = fig.row_of(p);
        if (&p == best_policy || !row) continue;
        const learn::QTable& q = *row->q;
        const auto diffs = krk::compare_to_reference(
            tables, [&](std::uint32_t x) { return krk::learned_choice(q, tables, x); }, best,
            Defender::Random);
        split.policy = row->random.mean_white_moves;
        std::string worst = "-";
        if (!diffs.empty())
            worst =
                fmt::format("`{}` instead of `{}` ({:.4f} moves)", raction_name(diffs[0].chosen),
                            raction_name(diffs[0].reference), diffs[0].cost);
        out.md += fmt::format("| {} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {} | {} |\n",
                              p.info.name, split.policy, split.rspace_best, split.optimum,
                              split.representation(), split.learning(), diffs.size(), worst);
        for (const auto& d : diffs)
            csv += fmt::format("{},{},{},{},{},{:.6f},{:.6f},{}\n", csv_text(p.info.name), d.rstate,
                               csv_text(krk::describe_rstate(d.rstate)),
                               csv_text(raction_name(d.chosen)),
                               csv_text(raction_name(d.reference)), d.visit_share, d.cost,
                               csv_text(to_fen(fig.ctx.graph().white_position(d.example))));
    }
    out.file("learning_loss.csv", csv);
    out.md +=
        "\nEvery r-state where a learned policy chooses otherwise than the best one, with "
        "its share of the visits and its cost (they add up to the learning loss): "
        "[learning_loss.csv](learning_loss.csv).\n\n";
}

void survey_table(ReportOutput& out) {
    const auto survey = krk::survey_rspace();
    out.md += fmt::format(
        "| figure | rookie | paper |\n|---|---:|---:|\n| relations | {} | 26 |\n| r-actions "
        "| {} | 27 |\n| r-states over all starts | {} | 1,318 |\n| mean applicable r-actions "
        "per r-state | {:.2f} | 2.67 |\n| r-state/r-action pairs | {} | about 3,519 (1,318 x "
        "2.67) |\n| well-definedness violations | {} | - |\n\n",
        krk::RelationCount, krk::RActionCount, survey.rstates.size(), survey.mean_applicable,
        survey.pairs, survey.violations.size());
}

// The best learned policy that never loops (the lowest mean, the first of equals), else the
// hand-made strategy: the one whose losses against the optimum the report shows.
const StrategyRow* loss_subject(const KrkFigures& fig) {
    const StrategyRow* manual = nullptr;
    const StrategyRow* best = nullptr;
    for (const auto& r : fig.rows) {
        if (r.strategy == "manual") manual = &r;
        if (r.policy && !r.shielded && r.random.forced_draw_starts == 0 &&
            (!best || r.random.mean_white_moves < best->random.mean_white_moves))
            best = &r;
    }
    return best ? best : manual;
}

// The diagnosis's costliest r-states as a table, and every one in rstate_losses.csv.
void diagnosis_table(const KrkFigures& fig, const RSpaceDiagnosisReport& r, ReportOutput& out) {
    const krk::RSpaceDiagnosis& d = r.diagnosis;
    out.md +=
        "| r-state (the relations that hold) | visits | moves lost | vocabulary | aliasing | "
        "choice | its r-action | best single | starts it misses | example (white to move) "
        "|\n|---|---:|---:|---:|---:|---:|---|---|---:|---|\n";
    std::string csv =
        "rstate,relations,positions,visit_share,cost,vocabulary,aliasing,choice,raction,"
        "best_single,unserved,unserved_example_fen,served_example_fen\n";
    for (std::size_t i = 0; i < d.rstates.size(); ++i) {
        const auto& l = d.rstates[i];
        const auto& [unserved, served] = r.examples[i];
        const std::string names = krk::describe_rstate(l.rstate);
        const std::string example =
            unserved.empty() ? to_fen(fig.ctx.graph().white_position(0)) : unserved;
        csv += fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{},{},{},{}\n", l.rstate,
                           csv_text(names), l.positions, l.visit_share, l.cost, l.vocabulary,
                           l.aliasing, l.choice, csv_text(raction_name(l.raction)),
                           csv_text(raction_name(l.best_single)), l.unserved, csv_text(unserved),
                           csv_text(served));
        if (i < 12)
            out.md += fmt::format(
                "| {} | {:.2f}% | {:.4f} | {:.4f} | {:.4f} | {:.4f} | `{}` | `{}` | {} of {} | {} "
                "|\n",
                names, 100 * l.visit_share, l.cost, l.vocabulary, l.aliasing, l.choice,
                raction_name(l.raction), raction_name(l.best_single), l.unserved, l.positions,
                unserved.empty() ? "-" : fmt::format("`{}`", unserved));
    }
    out.md += "\n[All r-states (CSV)](rstate_losses.csv)\n\n";
    out.file("rstate_losses.csv", csv);
}

// The diagnosis of the r-space under the subject (`rookie rspace diagnose`): where it loses
// against the optimum, per r-state, split into vocabulary, aliasing and choice, with the most
// aliased r-states drawn.
void diagnosis(const KrkFigures& fig, ReportOutput& out) {
    const StrategyRow* subject = loss_subject(fig);
    if (!subject) return;  // no manual row: --strategy left it out
    const StrategyRow& pick = *subject;
    const krk::KrkTables& tables = fig.ctx.tables();
    std::function<int(std::uint32_t)> choose = [&](std::uint32_t s) {
        return krk::rspace_choice(tables, {}, s);
    };
    if (const learn::QTable* q = pick.q ? &pick.q.value() : nullptr)
        choose = [q, &tables](std::uint32_t s) { return krk::learned_choice(*q, tables, s); };
    const RSpaceDiagnosisReport r =
        diagnose_on(tables, choose, fig.ctx.expectimax().values(), DiagnosisPictures);
    const krk::RSpaceDiagnosis& d = r.diagnosis;
    out.md += fmt::format(
        "Where *{}* ({:.4f} white moves) loses against the optimum ({:.4f}), r-state by r-state "
        "(`rookie rspace diagnose`): for each start, the policy's visits times its excess "
        "moves over the optimal values. The costs add up to {:.4f} ({:.1e} off the gap) and "
        "split three ways: **vocabulary** {:.4f}, the r-actions' moves (of which coverage "
        "{:.4f}: no offered r-action has an optimal move, and instantiation {:.4f}: an "
        "r-action's moves are played at random), "
        "**aliasing** {:.4f} (the one r-action that serves an r-state best against the best in "
        "each of its positions, at this policy's visits) and **choice** {:.4f} "
        "(the policy's r-action against that one). {} of the {} r-states are aliased: their "
        "best single r-action is not among the best in {} starts.\n\n",
        pick.name, pick.random.mean_white_moves, fig.optimum(), d.cost,
        d.cost - (pick.random.mean_white_moves - fig.optimum()), d.vocabulary, d.coverage,
        d.instantiation, d.aliasing, d.choice, d.rstates_aliased, d.rstates.size(),
        d.unserved_starts);
    diagnosis_table(fig, r, out);
    if (r.pairs.empty()) return;
    out.md +=
        "The most aliased r-states, two starts each: one that needs another r-action (green "
        "arrows) than the r-state's best single one (blue), and one that r-action does not "
        "serve (where there is one, a start the best single one serves), with the expected "
        "white moves after each and the optimum.\n\n";
    for (std::size_t i = 0; i < r.pairs.size(); ++i)
        out.svg(fmt::format("aliased_{}.svg", i + 1), r.pairs[i].svg,
                fmt::format("r-state {}, two starts that need different r-actions",
                            d.rstates[r.pairs[i].index].rstate));
}

void rspace_section(const ReportInput& in, const KrkFigures& fig, ReportOutput& out) {
    out.md += "## The KRK r-space\n\n";
    loss_split(in, fig, out);
    survey_table(out);
    diagnosis(fig, out);
}

}  // namespace

void krk_report(ReportInput& in, ReportOutput& out) {
    assert(in.krk && "the KRK sections need the tablebase and its tables");
    StrategyContext& ctx = *in.krk;
    tablebase_section(ctx.tablebase(), out);
    progress(in, "tablebase");
    KrkFigures fig{.ctx = ctx, .rows = evaluate_strategies(in, ctx)};
    for (const auto& r : fig.rows)
        if (r.policy && !r.shielded && r.policy->info.name == BestRandomPolicy)
            fig.best_rspace = r.random.mean_white_moves;
    fig.experiments = group_by_experiment(in.policies);
    strategies_section(in, fig, out);
    by_dtm_section(fig, out);
    learning_section(fig, out);
    methods_section(fig, out);
    progress(in, "learning curves");
    rspace_section(in, fig, out);
    progress(in, "r-space");
}

}  // namespace rookie
