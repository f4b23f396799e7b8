// The report's taxi section: rQ-learning against the flat baseline on the classic taxi (the
// greedy policy's exact mean over the episodes, the paper's figure 6), and policies learned
// on the augmented taxi played on the modified one with no further learning (figure 8).

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "domains/taxi/taxi.hpp"
#include "experiments/analysis.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "plot/svg.hpp"

namespace rookie {

namespace {

// A taxi environment through the registry's parser.
Environment taxi_environment(std::string variant, bool flat) {
    const auto env =
        spec_of(DomainId::Taxi).parse_environment({.variant = std::move(variant), .flat = flat});
    return *env;
}

// The experiment's row of the learners' table, and its curve in the chart and the CSV.
std::string learner_row(const Experiment& e, const std::string& label, double optimum,
                        std::size_t colour, plot::LineChart& chart, std::string& csv) {
    const CurveAcross gr = across(e, CurveValue::Greedy);
    chart.bands.push_back({.x = gr.x, .lo = gr.lo, .hi = gr.hi, .color = plot::colour(colour)});
    chart.series.push_back({.label = label + " (mean over runs)",
                            .x = gr.x,
                            .y = gr.mean,
                            .color = plot::colour(colour)});
    for (std::size_t i = 0; i < gr.x.size(); ++i)
        csv += fmt::format("{},{},{:.4f},{:.4f},{:.4f}\n", csv_text(label), gr.x[i], gr.mean[i],
                           gr.lo[i], gr.hi[i]);
    std::vector<std::optional<long>> near, exact;
    std::size_t rstates = 0, pairs = 0;
    for (const auto& r : e.runs) {
        near.push_back(settles_within(r.curve, optimum, 0.02));
        exact.push_back(settles_within(r.curve, optimum, 0));
        const learn::QTable q = from_policy(r);
        rstates = std::max(rstates, q.rstates());
        pairs = std::max(pairs, q.pairs());
    }
    return fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", label, e.runs.size(), rstates,
                       pairs, to_text(summarize(near)), to_text(summarize(exact)),
                       gr.mean.empty() ? "-" : fixed(gr.mean.back()));
}

// A classic-taxi experiment's name in the learners' table: the learner, and its method where
// it is not that learner's usual one (rQ-learning: Q(lambda); the flat baseline: one-step).
std::string learner_label(const Experiment& e) {
    const auto& info = e.runs.front().info;
    const bool flat = is_flat(info);
    const std::string method = info.method.empty() ? (info.traces ? "qlambda" : "q") : info.method;
    std::string label = flat ? "flat Q-learning" : "rQ-learning";
    if (method != (flat ? "q" : "qlambda"))
        label += method == "q"         ? ", one-step"
                 : method == "qlambda" ? ", Q(lambda)"
                                       : ", model-based";
    return label;
}

// rQ-learning and the flat baseline on the classic taxi, each method stored (any may be
// missing): compared like for like, one-step and Q(lambda) on both sides.
void learning_curves(const ReportInput& in, const std::vector<const Experiment*>& learners,
                     ReportOutput& out) {
    TaskContext tasks(in.db, true);
    const double optimum = spec_of(DomainId::Taxi)
                               .make_task(taxi_environment("classic", false), tasks)
                               ->assess(learn::QTable())
                               .optimal.value_or(std::nan(""));
    plot::LineChart chart = learning_chart("Taxi (classic): the greedy policy's exact mean steps",
                                           "mean steps over Taxi-v3's 300 starts", "episodes");
    chart.y_max = 60.0;
    std::string csv = "learner,episode,greedy_mean,greedy_min,greedy_max\n";
    out.md +=
        "| learner | runs | r-states | pairs | within 2% of the optimum from episode "
        "| optimal from episode | greedy mean at the end "
        "|\n|---|---:|---:|---:|---|---|---:|\n";
    std::size_t colour = 0;
    std::map<std::string, int> uses;
    for (const Experiment* e : learners) ++uses[learner_label(*e)];
    for (const Experiment* e : learners) {
        std::string label = learner_label(*e);
        if (uses[label] > 1) label += " (" + e->name + ")";
        out.md += learner_row(*e, label, optimum, colour++, chart, csv);
    }
    out.md += "| the paper's rQ-learning | 50 | 32 | 80 | | | |\n\n";
    chart.references.push_back(
        {.label = fmt::format("optimum {:.2f}", optimum), .y = optimum, .color = "#000000"});
    chart.references.push_back({.label = "within 2%", .y = optimum * 1.02, .color = "#999999"});
    out.svg("taxi_learning.svg", plot::render(chart), "taxi learning curves");
    const auto relational = std::find_if(learners.begin(), learners.end(), [](const Experiment* e) {
        return !is_flat(e->runs.front().info);
    });
    const bool both = relational != learners.end() &&
                      std::any_of(learners.begin(), learners.end(), [](const Experiment* e) {
                          return is_flat(e->runs.front().info);
                      });
    if (both) {  // the first episodes, where rQ-learning does its learning
        chart.title += ", the first episodes";
        chart.x_max = double((*relational)->runs[0].info.episodes);
        out.svg("taxi_learning_start.svg", plot::render(chart),
                "taxi learning curves, the first episodes");
    }
    out.md +=
        "The bands are the min-max over runs; r-states and pairs are the largest over "
        "runs (flat: states and state-action pairs). " +
        out.csv("taxi_learning.csv", csv) + "\n\n";
}

// Paths on a taxi layout: its walls, its ranks by letter, and where the passenger got in.
plot::GridPicture paths_picture(std::string title, const taxi::Layout& layout,
                                const std::vector<Path>& paths) {
    plot::GridPicture pic{.title = std::move(title), .rows = layout.rows, .cols = layout.cols};
    for (const auto& wall : layout.walls)
        for (int r = wall.top; r <= wall.bottom; ++r)
            pic.walls.push_back({.row = r, .col = wall.col});
    for (std::size_t k = 0; k < layout.ranks.size(); ++k)
        pic.marks.push_back({.row = layout.ranks[k].row,
                             .col = layout.ranks[k].col,
                             .text = std::string(1, layout.rank_letters[k]),
                             .color = "#555555"});
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string pickup =
            paths[i].pickup_step < 0
                ? std::string("passenger never picked up")
                : fmt::format("passenger picked up at step {}", paths[i].pickup_step);
        pic.paths.push_back({.cells = paths[i].cells,
                             .color = plot::colour(i),
                             .label = fmt::format("path {}: {} steps, {}", i + 1,
                                                  paths[i].cells.size() - 1, pickup)});
    }
    return pic;
}

// The augmented experiment's policies on the modified taxi, with no further learning.
void transfer(const ReportInput& in, const Experiment& aug, ReportOutput& out) {
    TaskContext tasks(in.db, true);
    const Environment env = taxi_environment("modified", false);
    const auto task = spec_of(DomainId::Taxi).make_task(env, tasks);
    std::vector<double> means;
    double worst_success = 1;
    Assessment a;
    for (const auto& r : aug.runs) {
        a = task->assess(from_policy(r));
        worst_success = std::min(worst_success, a.success);
        means.push_back(a.mean);
    }
    out.md += fmt::format(
        "**Transfer** ({} policies learned on `augmented` for {} episodes, played on "
        "`modified` with no further learning, exact over its {} starts): mean {:.4f} "
        "steps against the optimum {:.4f}; the worst policy succeeds from {:.2f}% of "
        "the starts.\n\n",
        aug.runs.size(), aug.runs[0].info.episodes, a.starts, mean_of(means),
        a.optimal.value_or(std::nan("")), 100 * worst_success);
    learn::Rng rng(in.seed);
    const auto paths = task->paths(from_policy(aug.runs[0]), 2, rng);
    const auto pic =
        paths_picture("Two paths on the modified taxi with the augmented policy (figure 8)",
                      *taxi::layout_named(env.variant), paths);
    out.svg("taxi_transfer.svg", plot::render(pic), "two paths on the modified taxi");
}

}  // namespace

void taxi_report(ReportInput& in, ReportOutput& out) {
    out.md += "## Taxi\n\n";
    const auto experiments = group_by_experiment(in.policies);
    auto largest = [&](const Environment& wanted) {
        return largest_experiment(experiments,
                                  [&](const Environment& env) { return env == wanted; });
    };
    // Every classic experiment, the relational ones first (the largest of each kind first).
    std::vector<const Experiment*> classic;
    for (const bool flat : {false, true}) {
        std::vector<const Experiment*> kind;
        for (const auto& e : experiments)
            if (!e.runs.empty() && environment_of(e.runs[0].info) &&
                *environment_of(e.runs[0].info) == taxi_environment("classic", flat))
                kind.push_back(&e);
        std::stable_sort(kind.begin(), kind.end(), [](const Experiment* a, const Experiment* b) {
            return a->runs.size() > b->runs.size();
        });
        classic.insert(classic.end(), kind.begin(), kind.end());
    }
    const Experiment* aug = largest(taxi_environment("augmented", false));
    if (classic.empty() && !aug) {
        out.md += "No taxi policy is stored (`rookie train --domain taxi`).\n\n";
    } else {
        learning_curves(in, classic, out);
        if (aug) transfer(in, *aug, out);
    }
    progress(in, "taxi");
}

}  // namespace rookie
