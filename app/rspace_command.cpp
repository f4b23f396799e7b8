// `rookie rspace`: the KRK r-space surveyed over every white-to-move position, `rookie
// rspace optimize`: the best r-space policy by policy iteration, stored as a policy, and
// `rookie rspace front`: the front of r-space policies no defender holds. Each makes one call
// of its service (experiments/rspace.hpp, rspace_front.hpp) and renders it.

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/refuse.hpp"
#include "experiments/rspace.hpp"
#include "ractions/ractions.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

// Each start and each iteration on stderr as the optimisation goes.
RSpaceProgress progress_on_stderr() {
    return {[](const std::string& start) { fmt::print(stderr, "start: {}\n", start); },
            [](const krk::OptimizeStep& s) {
                const std::string draws =
                    s.forced_draw_starts
                        ? fmt::format(" ({} forced-draw starts)", s.forced_draw_starts)
                        : "";
                fmt::print(stderr, "iteration {:>2}: {:.4f} white moves{}, {} r-states switched\n",
                           s.iteration, s.mean_white_moves, draws, s.changed);
            }};
}

int optimize(const RSpaceOptions& o) {
    const RSpaceOptimizeOptions request{.database = store::database_path(o.db),
                                        .size = o.size,
                                        .defender = o.defender,
                                        .name = o.name,
                                        .max_iterations = o.max_iterations,
                                        .from = o.from,
                                        .random_starts = o.random_starts,
                                        .seed = o.seed,
                                        .quiet = o.quiet || o.json,
                                        .force = o.force};
    RSpaceOptimization r;
    const RSpaceProgress progress = o.quiet || o.json ? RSpaceProgress{} : progress_on_stderr();
    if (const auto refusal = optimize_rspace_policy(request, progress, r))
        return refuse("rspace optimize", *refusal);
    if (o.json)
        print_json(optimization_json(r));
    else
        fmt::print("{}", optimization_text(r));
    return code(ExitCode::Success);
}

}  // namespace

int run_rspace_front(const RSpaceOptions& o) {
    namespace fs = std::filesystem;
    const fs::path plot(o.plot);  // a plot that cannot be written, refused before the work
    if (!o.plot.empty() && !fs::is_directory(plot.has_parent_path() ? plot.parent_path() : "."))
        return refuse("rspace front",
                      Refusal::usage(fmt::format("cannot write '{}': no such directory", o.plot)));
    RSpaceFrontOptions request = o.front_options;
    request.database = store::database_path(o.db);
    request.size = o.size;
    request.threads = o.threads;
    request.quiet = o.quiet || o.json;
    const FrontProgress progress = [](const std::string& start, const krk::FrontRun& run) {
        const krk::FrontPoint& p = run.best;
        fmt::print(stderr, "{}, weight {}: {:.3f} against the random king, {} ({} iterations)\n",
                   start, run.weight, p.random_mean,
                   p.held ? fmt::format("held on {} starts", p.held)
                          : fmt::format("{:.3f} against the optimal defender", p.optimal_mean),
                   run.result.steps.size());
    };
    RSpaceFrontReport r;
    if (const auto refusal = rspace_front(request, request.quiet ? FrontProgress{} : progress, r))
        return refuse("rspace front", *refusal);
    if (!o.plot.empty()) {
        std::ofstream out(plot, std::ios::binary);
        out << front_svg(r);
        if (!out)
            return refuse("rspace front", Refusal::data(fmt::format("cannot write '{}'", o.plot)));
    }
    if (o.json)
        print_json(front_json(r));
    else
        fmt::print("{}{}", front_text(r),
                   o.plot.empty() ? "" : fmt::format("the plot: '{}'\n", o.plot));
    return code(ExitCode::Success);
}

int run_rspace(const RSpaceOptions& o) {
    if (o.front) return run_rspace_front(o);
    if (o.optimize) return optimize(o);
    if (o.diagnose) return run_rspace_diagnose(o);
    if (o.ablate) return run_rspace_ablate(o);
    if (o.refine) return run_rspace_refine(o);
    if (o.scratch) return run_rspace_scratch(o);
    RSpaceReport r;
    if (const auto refusal = survey_rspace_report(o.size, r)) return refuse("rspace", *refusal);
    if (o.json)
        print_json(rspace_json(r));
    else
        fmt::print("{}", rspace_text(r));
    return code(ExitCode::Success);
}

}  // namespace rookie
