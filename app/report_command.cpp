// `rookie report`: the comparison report, Markdown with SVG plots and CSV data beside it.
//
// Everything in it is computed here from the database: the tablebase's figures against
// REFERENCE.md, every KRK strategy evaluated exactly (and by the paper's protocol), expected
// moves by starting DTM, learning curves of the stored policies, the r-space and where it
// loses against the optimum, and the grid and taxi experiments found among the policies.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/policy_source.hpp"
#include "app/small_domains.hpp"
#include "app/strategies.hpp"
#include "app/tablebase_source.hpp"
#include "board/fen.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "domains/taxi/taxi.hpp"
#include "plot/svg.hpp"
#include "ractions/ractions.hpp"
#include "relations/relations.hpp"
#include "store/rookie_db.hpp"
#include "tablebase/play.hpp"
#include "tablebase/reference.hpp"

namespace rookie {

namespace fs = std::filesystem;

namespace {

constexpr double PaperManual = 14.646, PaperLearned = 12.07, Optimum = 5.708;

std::string fixed(double v, int digits = 4) {
    return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : std::string("-");
}

// The report being written: files in one directory, the Markdown collected in memory.
class Writer {
  public:
    explicit Writer(fs::path dir) : dir_(std::move(dir)) {}
    void file(const std::string& name, const std::string& content) {
        std::ofstream out(dir_ / name, std::ios::binary);
        out << content;
        if (!out)
            throw std::runtime_error(fmt::format("cannot write '{}'", (dir_ / name).string()));
    }
    void svg(const std::string& name, const std::string& content, const std::string& alt) {
        file(name, content);
        md += fmt::format("![{}]({})\n\n", alt, name);
    }
    std::string md;

  private:
    fs::path dir_;
};

// "demo-visits-s2" -> "demo-visits"; "grid-5x5-s1-17" -> "grid-5x5-s1": the runs of one
// experiment differ in a trailing number.
std::string family_of(const std::string& name) {
    auto end = name.size();
    while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
    if (end == name.size() || end == 0) return name;
    if (name[end - 1] == '-') return name.substr(0, end - 1);
    if (end >= 2 && name[end - 1] == 's' && name[end - 2] == '-') return name.substr(0, end - 2);
    return name;
}

struct Family {
    std::string name;
    std::vector<store::StoredPolicy> runs;
};

std::vector<Family> families(std::vector<store::StoredPolicy> policies) {
    std::map<std::string, Family> by;
    for (auto& p : policies) {
        Family& f = by[family_of(p.info.name)];
        f.name = family_of(p.info.name);
        f.runs.push_back(std::move(p));
    }
    std::vector<Family> out;
    for (auto& [name, f] : by) {
        std::sort(f.runs.begin(), f.runs.end(),
                  [](const auto& a, const auto& b) { return a.info.seed < b.info.seed; });
        out.push_back(std::move(f));
    }
    return out;
}

// Per curve episode across runs: mean, min and max of a curve value.
struct Across {
    std::vector<double> x, mean, lo, hi;
};

template <class Get>
Across across(const Family& f, Get get) {
    std::map<long, std::vector<double>> at;
    for (const auto& r : f.runs)
        for (const auto& c : r.curve)
            if (const std::optional<double> v = get(c)) at[long(c.episode)].push_back(*v);
    Across out;
    for (const auto& [e, vs] : at) {
        if (vs.size() < f.runs.size()) continue;  // every run must have the point
        double sum = 0, lo = vs[0], hi = vs[0];
        for (double v : vs) sum += v, lo = std::min(lo, v), hi = std::max(hi, v);
        out.x.push_back(double(e));
        out.mean.push_back(sum / double(vs.size()));
        out.lo.push_back(lo);
        out.hi.push_back(hi);
    }
    return out;
}

std::optional<double> exploring(const store::CurveRow& c) {
    return c.mean_steps;
}
std::optional<double> greedy(const store::CurveRow& c) {
    return c.greedy_mean;
}

// The first curve episode from which the greedy policy stays within `tolerance` of `target`.
std::optional<long> settles(const store::StoredPolicy& p, double target, double tolerance) {
    std::optional<long> first;
    for (const auto& c : p.curve) {
        if (!c.greedy_mean) continue;
        if (*c.greedy_mean <= target * (1 + tolerance) + 1e-9) {
            if (!first) first = long(c.episode);
        } else {
            first.reset();
        }
    }
    return first;
}

std::string episodes_summary(const std::vector<std::optional<long>>& firsts) {
    std::vector<long> v;
    long missing = 0;
    for (const auto& f : firsts)
        if (f)
            v.push_back(*f);
        else
            ++missing;
    if (v.empty()) return "not reached";
    std::sort(v.begin(), v.end());
    std::string s = fmt::format("median {}, at most {}", v[v.size() / 2], v.back());
    if (missing) s += fmt::format(" ({} of {} runs never)", missing, firsts.size());
    return s;
}

// ---- KRK ------------------------------------------------------------------------------------

struct StrategyRow {
    std::string name, source;
    ExactEvaluation random, optimal;
    double dtm_optimal_share = 0;
    PlayedGames protocol;
    std::array<double, MaxDtm + 1> by_dtm{};  // mean expected moves by starting DTM
};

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

void tablebase_section(Writer& w, const Tablebase& tb) {
    const TablebaseStats s = compute_stats(tb);
    w.md += "## The tablebase\n\n";
    w.md += "Computed by retrograde analysis, checked against REFERENCE.md's published counts.\n\n";
    w.md += "| figure | rookie | reference |\n|---|---:|---:|\n";
    auto row = [&](const char* what, auto mine, auto ref) {
        w.md += fmt::format("| {} | {} | {} |\n", what, mine, ref);
    };
    row("legal positions, white to move", s.legal[0], reference::LegalWhite);
    row("legal positions, black to move", s.legal[1], reference::LegalBlack);
    row("symmetry classes, white to move", s.unique[0], reference::UniqueWhite);
    row("symmetry classes, black to move", s.unique[1], reference::UniqueBlack);
    row("black checkmated", s.mated, reference::Mated);
    row("black stalemated", s.stalemated, reference::Stalemated);
    row("draws, black to move", s.draws, reference::Draws);
    row("longest mate (white moves)", s.longest[0], reference::Longest);
    row("mean DTM, white to move", fixed(s.mean_white_dtm), fixed(reference::MeanWhiteDtm));
    w.md += "\n";
    std::string csv = "dtm,white,white_reference,black,black_reference\n";
    plot::BarChart chart{"Positions by depth to mate", "DTM (white moves)", "positions", {}, {}};
    plot::BarGroup wg{"white to move", {}, plot::colour(0)}, wr{"white, reference", {}, "#9ecae1"},
        bg{"black to move", {}, plot::colour(1)}, br{"black, reference", {}, "#fcae91"};
    long differences = 0;
    for (int d = 0; d <= MaxDtm; ++d) {
        csv +=
            fmt::format("{},{},{},{},{}\n", d, s.histogram[0][std::size_t(d)],
                        reference::WhiteHistogram[std::size_t(d)], s.histogram[1][std::size_t(d)],
                        reference::BlackHistogram[std::size_t(d)]);
        chart.categories.push_back(std::to_string(d));
        wg.values.push_back(double(s.histogram[0][std::size_t(d)]));
        wr.values.push_back(double(reference::WhiteHistogram[std::size_t(d)]));
        bg.values.push_back(double(s.histogram[1][std::size_t(d)]));
        br.values.push_back(double(reference::BlackHistogram[std::size_t(d)]));
        differences += s.histogram[0][std::size_t(d)] != reference::WhiteHistogram[std::size_t(d)];
        differences += s.histogram[1][std::size_t(d)] != reference::BlackHistogram[std::size_t(d)];
    }
    chart.groups = {wg, wr, bg, br};
    w.file("tablebase_histogram.csv", csv);
    w.svg("tablebase_histogram.svg", plot::render(chart), "DTM histograms");
    w.md += fmt::format(
        "The DTM histograms of both sides ([CSV](tablebase_histogram.csv)) differ from the "
        "reference in {} of 34 bins.\n\n",
        differences);
}

}  // namespace

int run_report(const ReportOptions& o) {
    const auto started = std::chrono::steady_clock::now();
    const fs::path out(o.out);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) {
        fmt::print(stderr, "rookie report: cannot create the directory '{}'\n", out.string());
        return code(ExitCode::Data);
    }
    const auto path = store::database_path(o.db);
    auto note = [&](std::string_view what) {
        if (!o.quiet)
            fmt::print(
                stderr, "rookie report: {} ({:.1f} s)\n", what,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    };
    // Every stored policy, by domain; a policy over another r-space is left out, with a note.
    std::vector<store::StoredPolicy> krk_policies, grid_policies, taxi_policies;
    {
        auto db = store::open_for_reading(path);
        if (db)
            for (const auto& row : store::list_policies(*db)) {
                if (row.rspace_hash != current_rspace_hash(row)) {
                    if (!o.quiet)
                        fmt::print(stderr,
                                   "rookie report: leaving out '{}': learned over another "
                                   "r-space\n",
                                   row.name);
                    continue;
                }
                auto p = store::load_policy(*db, row.name, row.domain);
                if (!p) continue;
                if (row.domain == "krk") {
                    if (o.policies.empty() || std::find(o.policies.begin(), o.policies.end(),
                                                        row.name) != o.policies.end())
                        krk_policies.push_back(std::move(*p));
                } else if (row.domain == "grid") {
                    grid_policies.push_back(std::move(*p));
                } else if (row.domain == "taxi") {
                    taxi_policies.push_back(std::move(*p));
                }
            }
    }
    for (const auto& name : o.policies)
        if (std::none_of(krk_policies.begin(), krk_policies.end(),
                         [&](const auto& p) { return p.info.name == name; })) {
            fmt::print(stderr, "rookie report: no KRK policy '{}' in '{}'\n", name, path.string());
            return code(ExitCode::Data);
        }
    std::sort(krk_policies.begin(), krk_policies.end(),
              [](const auto& a, const auto& b) { return a.info.name < b.info.name; });

    Writer w(out);
    w.md += "# rookie report\n\n";
    w.md += fmt::format(
        "Generated by `rookie report` from `{}`. Every KRK figure is exact over all 175,168 "
        "starts (white to move, the positions of the tablebase that are legal and not yet "
        "over) unless marked as the paper's protocol (100 random starts x 3 games). Plots are "
        "SVG; the data of each is in the CSV file beside it.\n\n",
        path.filename().string());

    const Tablebase tb = load_tablebase(path, true);
    tablebase_section(w, tb);
    note("tablebase");

    // ---- Strategies ----
    StrategyContext ctx(tb);
    const PositionGraph& graph = ctx.graph();
    const krk::KrkTables tables(graph, tb);
    std::vector<double> start_dtm(graph.white_count());
    for (std::uint32_t i = 0; i < graph.white_count(); ++i)
        start_dtm[i] = double(tb.probe(graph.white_position(i)).dtm.value_or(-1));

    std::vector<StrategyRow> rows;
    std::vector<learn::QTable> tables_of;  // the learned Q-tables, for the r-space section
    tables_of.reserve(krk_policies.size());
    auto wanted = [&](std::string_view name) {
        return o.strategies.empty() ||
               std::find(o.strategies.begin(), o.strategies.end(), name) != o.strategies.end();
    };
    auto evaluate = [&](const std::string& name, const std::string& source, const MovePolicy& p) {
        StrategyRow r;
        r.name = name;
        r.source = source;
        r.random = evaluate_exact(graph, p, Defender::Random);
        r.optimal = evaluate_exact(graph, p, Defender::Optimal);
        r.dtm_optimal_share = dtm_optimal_share(graph, tb, p);
        r.protocol = play_protocol(p, Defender::Random, tb, 100, 3, o.seed);
        std::array<double, MaxDtm + 1> sum{}, n{};
        for (std::uint32_t i = 0; i < graph.white_count(); ++i) {
            const double e = r.random.expected_moves[i];
            const int d = int(start_dtm[i]);
            if (d < 0 || !std::isfinite(e)) continue;
            sum[std::size_t(d)] += e;
            n[std::size_t(d)] += 1;
        }
        for (int d = 0; d <= MaxDtm; ++d)
            r.by_dtm[std::size_t(d)] =
                n[std::size_t(d)] ? sum[std::size_t(d)] / n[std::size_t(d)] : std::nan("");
        rows.push_back(std::move(r));
        note("evaluated " + name);
    };
    if (wanted("random")) evaluate("random", "uniform over the legal moves", random_policy());
    // The hand-made strategy is always there: the r-space section falls back on it.
    evaluate("manual", "the hand-made strategy (first applicable r-action)", krk::manual_policy());
    for (const auto& p : krk_policies) {
        tables_of.push_back(from_rows(p.q, p.info.q0));
        const std::string how =
            p.info.schedule == "policy-iteration"
                ? "best r-space policy (policy iteration)"
                : fmt::format("rQ-learning, {} episodes, alpha {} {}, seed {}", p.info.episodes,
                              p.info.schedule == "visits" ? "1/n" : fmt::format("{}", p.info.alpha),
                              p.info.traces ? "Q(lambda)" : "one-step", p.info.seed);
        evaluate("learned: " + p.info.name, how, krk::learned_policy(tables_of.back()));
    }
    if (wanted("tablebase"))
        evaluate("tablebase", "uniform over the DTM-optimal moves", tablebase_policy(tb));
    if (wanted("expectimax"))
        evaluate("expectimax", "optimal against the random king", ctx.expectimax().policy());

    w.md += "## KRK strategies\n\n";
    w.md +=
        "Against the random king (black uniform over its legal moves, the paper's opponent) "
        "and against the optimal defender (black maximises this strategy's expected moves, and "
        "draws when it can). *Looping starts*: starts from which the defender can keep the "
        "game from ever ending in mate; they are left out of that column's mean. *DTM-optimal*: "
        "the share of the strategy's move probability, averaged over all starts, on moves the "
        "tablebase rates best. The protocol column plays 100 random starts 3 times each "
        "(seed " +
        std::to_string(o.seed) + ").\n\n";
    w.md +=
        "| strategy | vs random king | draw probability | vs optimal defender: mean | largest "
        "| looping starts | DTM-optimal | protocol 100 x 3 |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    std::string csv =
        "strategy,source,mean_white_moves,draw_probability,optimal_defender_mean,optimal_"
        "defender_max,looping_starts,dtm_optimal_share,protocol_mean,protocol_mates\n";
    for (const auto& r : rows) {
        const bool all_loop = r.optimal.forced_draw_starts == r.optimal.starts;
        w.md += fmt::format(
            "| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.name, fixed(r.random.mean_white_moves),
            fixed(r.random.draw_probability_mean, 6),
            all_loop ? "-" : fixed(r.optimal.mean_white_moves),
            all_loop ? "-" : fixed(r.optimal.max_white_moves, 0), r.optimal.forced_draw_starts,
            fixed(r.dtm_optimal_share, 4), fixed(r.protocol.mean_white_moves, 2));
        csv += fmt::format(
            "\"{}\",\"{}\",{:.6f},{:.6f},{},{},{},{:.6f},{:.4f},{}\n", r.name, r.source,
            r.random.mean_white_moves, r.random.draw_probability_mean,
            all_loop ? std::string("") : fmt::format("{:.6f}", r.optimal.mean_white_moves),
            all_loop ? std::string("") : fmt::format("{:.0f}", r.optimal.max_white_moves),
            r.optimal.forced_draw_starts, r.dtm_optimal_share, r.protocol.mean_white_moves,
            r.protocol.mates);
    }
    w.md += fmt::format("| paper: hand-made strategy | | | | | | | {} |\n", PaperManual);
    w.md += fmt::format("| paper: rQ-learning, 5,000 games | | | | | | | {} |\n", PaperLearned);
    w.md += fmt::format("| REFERENCE: the optimum | {} | 0 | | | | | |\n\n", Optimum);
    w.md += "Sources: ";
    for (const auto& r : rows) w.md += fmt::format("*{}*: {}; ", r.name, r.source);
    w.md += "\n\n[CSV](strategies.csv)\n\n";
    w.file("strategies.csv", csv);

    // ---- By starting DTM ----
    {
        plot::LineChart chart{"Expected white moves by the start's depth to mate",
                              "DTM of the start (white moves against perfect defence)",
                              "expected white moves against the random king",
                              {},
                              {},
                              {},
                              0.0,
                              std::nullopt,
                              std::nullopt,
                              std::nullopt};
        std::string dcsv = "strategy";
        for (int d = 1; d <= MaxDtm; ++d) dcsv += fmt::format(",dtm{}", d);
        dcsv += "\n";
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (rows[i].name == "random") continue;  // off the scale (hundreds of moves)
            plot::Series s{rows[i].name, {}, {}, plot::colour(i), false, true, true};
            dcsv += "\"" + rows[i].name + "\"";
            for (int d = 1; d <= MaxDtm; ++d) {
                s.x.push_back(d);
                s.y.push_back(rows[i].by_dtm[std::size_t(d)]);
                dcsv += fmt::format(",{:.4f}", rows[i].by_dtm[std::size_t(d)]);
            }
            dcsv += "\n";
            chart.series.push_back(std::move(s));
        }
        plot::Series dtm{"DTM itself (perfect defence)", {}, {}, "#000000", true, false, true};
        for (int d = 1; d <= MaxDtm; ++d) dtm.x.push_back(d), dtm.y.push_back(d);
        chart.series.push_back(dtm);
        w.md += "## Expected moves by starting DTM\n\n";
        w.svg("by_dtm.svg", plot::render(chart), "expected moves by starting DTM");
        w.md +=
            "The random strategy is left out of the plot (it needs hundreds of moves); its "
            "row is in [by_dtm.csv](by_dtm.csv).\n\n";
        w.file("by_dtm.csv", dcsv);
    }

    // ---- Learning curves ----
    w.md += "## KRK learning curves\n\n";
    const auto krk_families = families(krk_policies);
    std::optional<double> best_rspace;
    for (const auto& r : rows)
        if (r.name == "learned: best-random") best_rspace = r.random.mean_white_moves;
    std::string lcsv = "family,policy,episode,mean_white_moves,greedy_exact_mean\n";
    int curves = 0;
    for (const auto& f : krk_families) {
        const Across ex = across(f, exploring), gr = across(f, greedy);
        for (const auto& r : f.runs)
            for (const auto& c : r.curve)
                lcsv += fmt::format("{},{},{},{:.4f},{}\n", f.name, r.info.name, c.episode,
                                    c.mean_steps,
                                    c.greedy_mean ? fmt::format("{:.6f}", *c.greedy_mean) : "");
        if (ex.x.empty()) continue;
        ++curves;
        plot::LineChart chart{fmt::format("{}: white moves per game ({} run{})", f.name,
                                          f.runs.size(), f.runs.size() == 1 ? "" : "s"),
                              "games",
                              "white moves per game",
                              {},
                              {},
                              {},
                              0.0,
                              std::nullopt,
                              0.0,
                              std::nullopt};
        chart.bands.push_back(
            {"min-max over runs (exploring)", ex.x, ex.lo, ex.hi, plot::colour(0)});
        chart.series.push_back(
            {"mean over runs, per 500 games (exploring)", ex.x, ex.mean, plot::colour(0)});
        if (!gr.x.empty())
            chart.series.push_back({"greedy policy, exact (mean over runs)", gr.x, gr.mean,
                                    plot::colour(1), false, true, true});
        chart.references.push_back({"paper: 12.07 after 5,000 games", PaperLearned, "#ff7f0e"});
        if (best_rspace)
            chart.references.push_back(
                {fmt::format("best r-space policy {:.3f}", *best_rspace), *best_rspace, "#2ca02c"});
        chart.references.push_back({"optimum 5.708", Optimum, "#000000"});
        const std::string file = "learning_" + f.name + ".svg";
        w.svg(file, plot::render(chart), "learning curve " + f.name);
    }
    if (!curves) w.md += "No KRK policy with a learning curve is stored.\n\n";
    {
        // The experiments side by side: each family's greedy policy, exact, at its checkpoints.
        plot::LineChart all{"KRK: the greedy policy's exact mean, experiments side by side",
                            "games",
                            "white moves against the random king (exact)",
                            {},
                            {},
                            {},
                            0.0,
                            std::nullopt,
                            0.0,
                            std::nullopt};
        std::size_t k = 0;
        for (const auto& f : krk_families) {
            const Across gr = across(f, greedy);
            if (gr.x.empty()) continue;
            all.bands.push_back({"", gr.x, gr.lo, gr.hi, plot::colour(k)});
            all.series.push_back({fmt::format("{} (mean of {})", f.name, f.runs.size()), gr.x,
                                  gr.mean, plot::colour(k), false, true, true});
            ++k;
        }
        if (k >= 2) {
            all.references.push_back({"paper: 12.07", PaperLearned, "#ff7f0e"});
            if (best_rspace)
                all.references.push_back({fmt::format("best r-space policy {:.3f}", *best_rspace),
                                          *best_rspace, "#2ca02c"});
            all.references.push_back({"optimum 5.708", Optimum, "#000000"});
            w.svg("learning_side_by_side.svg", plot::render(all), "learning curves side by side");
        }
    }
    w.md += "[CSV](learning_curves.csv)\n\n";
    w.file("learning_curves.csv", lcsv);
    note("learning curves");

    // ---- The r-space ----
    {
        const auto survey = krk::survey_rspace();
        w.md += "## The KRK r-space\n\n";
        // Representation loss and learning loss of each learned policy, against the best
        // r-space policy stored as best-random (rookie rspace optimize).
        const double optimum_value =
            evaluate_exact(graph, ctx.expectimax().policy(), Defender::Random).mean_white_moves;
        std::optional<std::size_t> best_index;
        for (std::size_t i = 0; i < krk_policies.size(); ++i)
            if (krk_policies[i].info.name == "best-random") best_index = i;
        if (best_index && krk_policies.size() > 1) {
            krk::RSpacePolicy best;
            for (const auto& q : krk_policies[*best_index].q)
                best[static_cast<krk::RState>(q.rstate)] = q.raction;
            w.md += fmt::format(
                "Where each learned policy's distance from the optimum ({:.4f}) comes from: the "
                "*representation loss* is the best r-space policy ({:.4f}, `best-random`) against "
                "the optimum, the *learning loss* the learned policy against the best r-space "
                "policy.\n\n| policy | exact mean | best r-space | optimum | representation loss "
                "| learning loss | r-states choosing otherwise | the costliest of them |\n"
                "|---|---:|---:|---:|---:|---:|---:|---|\n",
                optimum_value, *best_rspace);
            std::string gcsv = "policy,rstate,relations,chosen,best,visit_share,cost,example_fen\n";
            for (std::size_t i = 0; i < krk_policies.size(); ++i) {
                if (i == *best_index) continue;
                const learn::QTable& q = tables_of[i];
                const auto diffs = krk::compare_to_reference(
                    tables, [&](std::uint32_t x) { return krk::learned_choice(q, tables, x); },
                    best, Defender::Random);
                const double mean = rows[i + (wanted("random") ? 2 : 1)].random.mean_white_moves;
                std::string worst = "-";
                if (!diffs.empty())
                    worst = fmt::format("`{}` instead of `{}` ({:.4f} moves)",
                                        krk::raction_table()[std::size_t(diffs[0].chosen)].name,
                                        krk::raction_table()[std::size_t(diffs[0].reference)].name,
                                        diffs[0].cost);
                w.md += fmt::format(
                    "| {} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {:.4f} | {} | {} |\n",
                    krk_policies[i].info.name, mean, *best_rspace, optimum_value,
                    *best_rspace - optimum_value, mean - *best_rspace, diffs.size(), worst);
                for (const auto& d : diffs)
                    gcsv += fmt::format(
                        "{},{},\"{}\",{},{},{:.6f},{:.6f},\"{}\"\n", krk_policies[i].info.name,
                        d.rstate, krk::describe_rstate(d.rstate),
                        krk::raction_table()[std::size_t(d.chosen)].name,
                        krk::raction_table()[std::size_t(d.reference)].name, d.visit_share, d.cost,
                        to_fen(graph.white_position(d.example)));
            }
            w.file("learning_loss.csv", gcsv);
            w.md +=
                "\nEvery r-state where a learned policy chooses otherwise than the best one, with "
                "its share of the visits and its cost (they add up to the learning loss): "
                "[learning_loss.csv](learning_loss.csv).\n\n";
        }
        w.md += fmt::format(
            "| figure | rookie | paper |\n|---|---:|---:|\n| relations | {} | 26 |\n| r-actions "
            "| {} | 27 |\n| r-states over all starts | {} | 1,318 |\n| mean applicable r-actions "
            "per r-state | {:.2f} | 2.67 |\n| r-state/r-action pairs | {} | about 3,519 (1,318 x "
            "2.67) |\n| "
            "well-definedness violations | {} | - |\n\n",
            krk::RelationCount, krk::RActionCount, survey.rstates.size(), survey.mean_applicable,
            survey.pairs, survey.violations.size());
        // Where the best learned policy (or the hand-made one) loses against the optimum.
        std::size_t pick = 0, learned_index = 0;
        std::optional<std::size_t> pick_table;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (rows[i].name == "manual" && !pick_table) pick = i;
            if (!rows[i].name.starts_with("learned: ")) continue;
            if (rows[i].random.forced_draw_starts == 0 &&
                (!pick_table ||
                 rows[i].random.mean_white_moves < rows[pick].random.mean_white_moves)) {
                pick = i;
                pick_table = learned_index;
            }
            ++learned_index;
        }
        std::function<int(std::uint32_t)> choose;
        if (!pick_table) {
            choose = [&](std::uint32_t s) { return krk::rspace_choice(tables, {}, s); };
        } else {
            const learn::QTable& q = tables_of[*pick_table];
            choose = [&](std::uint32_t s) { return krk::learned_choice(q, tables, s); };
        }
        const auto losses = krk::losses_to_optimum(tables, choose, ctx.expectimax().values());
        const double optimum =
            evaluate_exact(graph, ctx.expectimax().policy(), Defender::Random).mean_white_moves;
        double total = 0;
        for (const auto& l : losses) total += l.cost;
        w.md += fmt::format(
            "Where *{}* ({:.4f} white moves) loses against the optimum ({:.4f}): per r-state, "
            "the share of its visits and the expected white moves per start lost there "
            "(visits x excess moves over the optimal values; they add up to {:.4f}).\n\n",
            rows[pick].name, rows[pick].random.mean_white_moves, optimum, total);
        w.md +=
            "| r-state (the relations that hold) | visits | moves lost | its r-action | example "
            "(white to move) |\n|---|---:|---:|---|---|\n";
        std::string rcsv = "rstate,relations,visit_share,cost,raction,example_fen\n";
        for (std::size_t i = 0; i < losses.size(); ++i) {
            const auto& l = losses[i];
            const std::string fen = to_fen(graph.white_position(l.example));
            const std::string names = krk::describe_rstate(l.rstate);
            const std::string action(krk::raction_table()[std::size_t(l.raction)].name);
            rcsv += fmt::format("{},\"{}\",{:.6f},{:.6f},{},\"{}\"\n", l.rstate, names,
                                l.visit_share, l.cost, action, fen);
            if (i < 12)
                w.md += fmt::format("| {} | {:.2f}% | {:.4f} | `{}` | `{}` |\n", names,
                                    100 * l.visit_share, l.cost, action, fen);
        }
        w.md += "\n[All r-states (CSV)](rstate_losses.csv)\n\n";
        w.file("rstate_losses.csv", rcsv);
    }
    note("r-space");

    // ---- Grid ----
    w.md += "## Grid world\n\n";
    {
        const auto fams = families(grid_policies);
        const Family* f = nullptr;  // the relational experiment with the most runs
        for (const auto& x : fams)
            if (!is_flat(x.runs[0].info) && (!f || x.runs.size() > f->runs.size())) f = &x;
        if (!f) {
            w.md += "No grid policy is stored (`rookie train --domain grid --runs 35`).\n\n";
        } else {
            const auto first = SmallDomain::make("grid", f->runs[0].info.defender, false);
            const double opt = first->evaluate(learn::QTable(), 1).optimal_steps;
            const Across ex = across(*f, exploring), gr = across(*f, greedy);
            plot::LineChart chart{
                fmt::format("Steps per trial on {} ({} runs, the paper's figure 3)",
                            f->runs[0].info.defender, f->runs.size()),
                "trial",
                "steps",
                {},
                {},
                {},
                0.0,
                std::nullopt,
                std::nullopt,
                std::nullopt};
            chart.bands.push_back({"min-max over runs", ex.x, ex.lo, ex.hi, plot::colour(0)});
            chart.series.push_back({"mean over runs (exploring)", ex.x, ex.mean, plot::colour(0)});
            if (!gr.x.empty())
                chart.series.push_back({"greedy policy (mean over runs)", gr.x, gr.mean,
                                        plot::colour(1), false, true, true});
            chart.references.push_back({fmt::format("optimum {:.3f}", opt), opt, "#000000"});
            w.svg("grid_steps.svg", plot::render(chart), "grid steps per trial");
            std::vector<std::optional<long>> firsts;
            for (const auto& r : f->runs) firsts.push_back(settles(r, opt, 0));
            std::map<double, double> greedy_at;  // greedy points may be sparser than the curve
            for (std::size_t i = 0; i < gr.x.size(); ++i) greedy_at[gr.x[i]] = gr.mean[i];
            std::string gcsv = "episode,mean,min,max,greedy_mean\n";
            for (std::size_t i = 0; i < ex.x.size(); ++i) {
                const auto g = greedy_at.find(ex.x[i]);
                gcsv += fmt::format("{},{:.4f},{:.4f},{:.4f},{}\n", ex.x[i], ex.mean[i], ex.lo[i],
                                    ex.hi[i],
                                    g == greedy_at.end() ? "" : fmt::format("{:.6f}", g->second));
            }
            w.file("grid_steps.csv", gcsv);
            // The first run's policy on 25 x 20, exactly and on six random paths (figure 4).
            const learn::QTable q = from_rows(f->runs[0].q, f->runs[0].info.q0);
            const auto big = SmallDomain::make("grid", "25x20", false);
            const SmallEvaluation e = big->evaluate(q, 1);
            learn::Rng rng(o.seed);
            const auto paths = big->paths(q, 6, rng);
            plot::GridPicture pic{
                fmt::format("Six paths on 25 x 20 with the policy learned on {} (figure 4)",
                            f->runs[0].info.defender),
                20,
                25,
                {},
                {},
                {}};
            for (std::size_t i = 0; i < paths.size(); ++i) {
                pic.paths.push_back(
                    {paths[i].cells, plot::colour(i),
                     fmt::format("path {}: {} steps", i + 1, paths[i].cells.size() - 1)});
                pic.marks.push_back({paths[i].goal[0], paths[i].goal[1], "G", plot::colour(i)});
            }
            w.md += fmt::format(
                "{} runs of {} trials on a {} grid, r-states {} and pairs {} (the paper: 2 and "
                "3). The greedy policy is optimal from trial {} on ([CSV](grid_steps.csv)). "
                "Applied without further learning to 25 x 20 (exact over all {} start/goal "
                "pairs): **{:.4f}** steps, optimum {:.4f}, success {:.4f}.\n\n",
                f->runs.size(), f->runs[0].info.episodes, f->runs[0].info.defender, q.rstates(),
                q.pairs(), episodes_summary(firsts), e.starts, e.mean_steps, e.optimal_steps,
                e.success_rate);
            w.svg("grid_paths.svg", plot::render(pic), "six paths on 25x20");
        }
    }
    note("grid");

    // ---- Taxi ----
    w.md += "## Taxi\n\n";
    {
        const auto fams = families(taxi_policies);
        const Family *rq = nullptr, *flat = nullptr, *aug = nullptr;
        for (const auto& x : fams) {
            const auto& info = x.runs[0].info;
            const bool is_flat_family = is_flat(info);
            if (info.defender == "classic" && !is_flat_family &&
                (!rq || x.runs.size() > rq->runs.size()))
                rq = &x;
            if (info.defender == "classic" && is_flat_family &&
                (!flat || x.runs.size() > flat->runs.size()))
                flat = &x;
            if (info.defender == "augmented" && !is_flat_family &&
                (!aug || x.runs.size() > aug->runs.size()))
                aug = &x;
        }
        if (!rq && !flat && !aug) {
            w.md += "No taxi policy is stored (`rookie train --domain taxi`).\n\n";
        } else {
            const double opt = SmallDomain::make("taxi", "classic", false)
                                   ->evaluate(learn::QTable(), 1)
                                   .optimal_steps;
            plot::LineChart chart{"Taxi (classic): the greedy policy's exact mean steps",
                                  "episodes",
                                  "mean steps over Taxi-v3's 300 starts",
                                  {},
                                  {},
                                  {},
                                  0.0,
                                  60.0,
                                  0.0,
                                  std::nullopt};
            std::string tcsv = "learner,episode,greedy_mean,greedy_min,greedy_max\n";
            w.md +=
                "| learner | runs | r-states | pairs | within 2% of the optimum from episode "
                "| optimal from episode | greedy mean at the end "
                "|\n|---|---:|---:|---:|---|---|---:|\n";
            std::size_t colour_index = 0;
            for (const Family* f : {rq, flat}) {
                if (!f) continue;
                const bool is_flat_family = f == flat;
                const Across gr = across(*f, greedy);
                const std::string label = is_flat_family ? "flat Q-learning" : "rQ-learning";
                chart.bands.push_back({"", gr.x, gr.lo, gr.hi, plot::colour(colour_index)});
                chart.series.push_back(
                    {label + " (mean over runs)", gr.x, gr.mean, plot::colour(colour_index)});
                ++colour_index;
                for (std::size_t i = 0; i < gr.x.size(); ++i)
                    tcsv += fmt::format("{},{},{:.4f},{:.4f},{:.4f}\n", label, gr.x[i], gr.mean[i],
                                        gr.lo[i], gr.hi[i]);
                std::vector<std::optional<long>> near, exact;
                std::size_t rstates = 0, pairs = 0;
                for (const auto& r : f->runs) {
                    near.push_back(settles(r, opt, 0.02));
                    exact.push_back(settles(r, opt, 0));
                    const learn::QTable q = from_rows(r.q, r.info.q0);
                    rstates = std::max(rstates, q.rstates());
                    pairs = std::max(pairs, q.pairs());
                }
                w.md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", label, f->runs.size(),
                                    rstates, pairs, episodes_summary(near), episodes_summary(exact),
                                    gr.mean.empty() ? "-" : fixed(gr.mean.back()));
            }
            w.md += fmt::format("| the paper's rQ-learning | 50 | 32 | 80 | | | |\n\n");
            chart.references.push_back({fmt::format("optimum {:.2f}", opt), opt, "#000000"});
            chart.references.push_back({"within 2%", opt * 1.02, "#999999"});
            w.svg("taxi_learning.svg", plot::render(chart), "taxi learning curves");
            if (rq && flat) {  // the first episodes, where rQ-learning does its learning
                chart.title += ", the first episodes";
                chart.x_max = double(rq->runs[0].info.episodes);
                w.svg("taxi_learning_start.svg", plot::render(chart),
                      "taxi learning curves, the first episodes");
            }
            w.md +=
                "The bands are the min-max over runs; r-states and pairs are the largest over "
                "runs (flat: states and state-action pairs). [CSV](taxi_learning.csv)\n\n";
            w.file("taxi_learning.csv", tcsv);
            if (aug) {
                const auto modified = SmallDomain::make("taxi", "modified", false);
                double worst_success = 1, sum = 0, optimum = 0;
                for (const auto& r : aug->runs) {
                    const SmallEvaluation e = modified->evaluate(from_rows(r.q, r.info.q0), 1);
                    worst_success = std::min(worst_success, e.success_rate);
                    sum += e.mean_steps;
                    optimum = e.optimal_steps;
                }
                w.md += fmt::format(
                    "**Transfer** ({} policies learned on `augmented` for {} episodes, played on "
                    "`modified` with no further learning, exact over its {} starts): mean {:.4f} "
                    "steps against the optimum {:.4f}; the worst policy succeeds from {:.2f}% of "
                    "the starts.\n\n",
                    aug->runs.size(), aug->runs[0].info.episodes,
                    modified->evaluate(learn::QTable(), 1).starts, sum / double(aug->runs.size()),
                    optimum, 100 * worst_success);
                const auto layout = taxi::modified();
                learn::Rng rng(o.seed);
                const learn::QTable q = from_rows(aug->runs[0].q, aug->runs[0].info.q0);
                const auto paths = modified->paths(q, 2, rng);
                plot::GridPicture pic{
                    "Two paths on the modified taxi with the augmented policy (figure 8)",
                    layout.rows,
                    layout.cols,
                    {},
                    {},
                    {}};
                for (const auto& wall : layout.walls)
                    for (int r = wall.top; r <= wall.bottom; ++r)
                        pic.walls.push_back({r, wall.col});
                for (std::size_t k = 0; k < layout.ranks.size(); ++k)
                    pic.marks.push_back({layout.ranks[k].row, layout.ranks[k].col,
                                         std::string(1, layout.rank_letters[k]), "#555555"});
                for (std::size_t i = 0; i < paths.size(); ++i)
                    pic.paths.push_back(
                        {paths[i].cells, plot::colour(i),
                         fmt::format("path {}: {} steps, {}", i + 1, paths[i].cells.size() - 1,
                                     paths[i].pickup_step < 0
                                         ? std::string("passenger never picked up")
                                         : fmt::format("passenger picked up at step {}",
                                                       paths[i].pickup_step))});
                w.svg("taxi_transfer.svg", plot::render(pic), "two paths on the modified taxi");
            }
        }
    }
    note("taxi");

    w.file("report.md", w.md);
    note(fmt::format("wrote {}", (out / "report.md").string()));
    return code(ExitCode::Success);
}

}  // namespace rookie
