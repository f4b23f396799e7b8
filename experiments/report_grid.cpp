// The report's grid-world section: the relational experiment with the most runs, its steps
// per trial over the runs (the paper's figure 3), and its first run's policy applied without
// further learning to a 25 x 20 grid, exactly and on six random paths (figure 4).

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "experiments/analysis.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "plot/svg.hpp"

namespace rookie {

namespace {

// The chart and CSV of the experiment's steps per trial; returns when its runs' greedy
// policies become optimal, as text.
std::string steps_per_trial(const Experiment& e, const Environment& env, double optimum,
                            ReportOutput& out) {
    const CurveAcross ex = across(e, CurveValue::Exploring), gr = across(e, CurveValue::Greedy);
    plot::LineChart chart{.title = fmt::format("Steps per trial on {} ({} runs, the paper's "
                                               "figure 3)",
                                               env.label(), e.runs.size()),
                          .x_label = "trial",
                          .y_label = "steps",
                          .y_min = 0.0};
    add_runs(chart, ex, gr,
             {.band = "min-max over runs",
              .exploring = "mean over runs (exploring)",
              .greedy = "greedy policy (mean over runs)"});
    chart.references.push_back(
        {.label = fmt::format("optimum {:.3f}", optimum), .y = optimum, .color = "#000000"});
    out.svg("grid_steps.svg", plot::render(chart), "grid steps per trial");
    std::map<double, double> greedy_at;  // greedy points may be sparser than the curve
    for (std::size_t i = 0; i < gr.x.size(); ++i) greedy_at[gr.x[i]] = gr.mean[i];
    std::string csv = "episode,mean,min,max,greedy_mean\n";
    for (std::size_t i = 0; i < ex.x.size(); ++i) {
        const auto g = greedy_at.find(ex.x[i]);
        csv += fmt::format("{},{:.4f},{:.4f},{:.4f},{}\n", ex.x[i], ex.mean[i], ex.lo[i], ex.hi[i],
                           g == greedy_at.end() ? "" : fmt::format("{:.6f}", g->second));
    }
    out.file("grid_steps.csv", csv);
    std::vector<std::optional<long>> firsts;
    for (const auto& r : e.runs) firsts.push_back(settles_within(r.curve, optimum, 0));
    return to_text(summarize(firsts));
}

// Greedy paths on a grid, each with its goal.
plot::GridPicture paths_picture(std::string title, const Environment& env,
                                const std::vector<Path>& paths) {
    plot::GridPicture pic{.title = std::move(title), .rows = env.height, .cols = env.width};
    for (std::size_t i = 0; i < paths.size(); ++i) {
        pic.paths.push_back(
            {.cells = paths[i].cells,
             .color = plot::colour(i),
             .label = fmt::format("path {}: {} steps", i + 1, paths[i].cells.size() - 1)});
        pic.marks.push_back({.row = paths[i].goal[0],
                             .col = paths[i].goal[1],
                             .text = "G",
                             .color = plot::colour(i)});
    }
    return pic;
}

void experiment_section(const ReportInput& in, const Experiment& e, ReportOutput& out) {
    const DomainSpec& spec = spec_of(DomainId::Grid);
    TaskContext tasks(in.db, true);
    const Environment env = *environment_of(e.runs[0].info);
    const double optimum =
        spec.make_task(env, tasks)->assess(learn::QTable()).optimal.value_or(std::nan(""));
    const std::string settled = steps_per_trial(e, env, optimum, out);
    // The first run's policy on 25 x 20, exactly and on six random paths (figure 4).
    const auto large = spec.parse_environment({.size = "25x20"});
    const auto task = spec.make_task(*large, tasks);
    const learn::QTable q = from_policy(e.runs[0]);
    const Assessment a = task->assess(q);
    learn::Rng rng(in.seed);
    const auto paths = task->paths(q, 6, rng);
    out.md += fmt::format(
        "{} runs of {} trials on a {} grid, r-states {} and pairs {} (the paper: 2 and 3). The "
        "greedy policy is optimal from trial {} on ([CSV](grid_steps.csv)). Applied without "
        "further learning to 25 x 20 (exact over all {} start/goal pairs): **{:.4f}** steps, "
        "optimum {:.4f}, success {:.4f}.\n\n",
        e.runs.size(), e.runs[0].info.episodes, env.label(), q.rstates(), q.pairs(), settled,
        a.starts, a.mean, a.optimal.value_or(std::nan("")), a.success);
    const auto pic = paths_picture(
        fmt::format("Six paths on 25 x 20 with the policy learned on {} (figure 4)", env.label()),
        *large, paths);
    out.svg("grid_paths.svg", plot::render(pic), "six paths on 25x20");
}

}  // namespace

void grid_report(ReportInput& in, ReportOutput& out) {
    out.md += "## Grid world\n\n";
    const auto experiments = group_by_experiment(in.policies);
    const Experiment* e =
        largest_experiment(experiments, [](const Environment& env) { return !env.flat; });
    if (!e)
        out.md += "No grid policy is stored (`rookie train --domain grid --runs 35`).\n\n";
    else
        experiment_section(in, *e, out);
    progress(in, "grid");
}

}  // namespace rookie
