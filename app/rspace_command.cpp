// `rookie rspace`: the KRK r-space surveyed over every white-to-move position, and `rookie
// rspace optimize`: the best r-space policy by policy iteration, stored as a policy. The
// command makes one call of the r-space service (experiments/rspace.hpp) and renders it.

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

void print_text(const RSpaceReport& r) {
    const auto& sv = r.survey;
    const bool paper = sv.size == 8;  // the paper's figures are the 8x8 board's
    fmt::print(
        "r-space of the {} relations and {} r-actions over {} white-to-move positions of the "
        "{}x{} board\n\n",
        krk::RelationCount, krk::RActionCount, sv.positions, sv.size, sv.size);
    fmt::print("  {:<42} {:>8} {:>8}\n", "", "rookie", paper ? "paper" : "");
    fmt::print("  {:<42} {:>8} {:>8}\n", "r-states", sv.rstates.size(), paper ? "1318" : "");
    fmt::print("  {:<42} {:>8.2f} {:>8}\n", "applicable r-actions per r-state", sv.mean_applicable,
               paper ? "2.67" : "");
    fmt::print("  {:<42} {:>8} {:>8}\n", "r-state/r-action pairs", sv.pairs, "-");
    fmt::print("  {:<42} {:>8} {:>8}\n", "pairs violating well-definedness", sv.violations.size(),
               "-");
    fmt::print("\nhand-made strategy, positions where each r-action fires:\n");
    for (int k = 0; k < krk::RActionCount; ++k)
        if (const long n = sv.manual_use[static_cast<std::size_t>(k)])
            fmt::print("  {:<18} {:>7}\n", raction_name(k), n);
    fmt::print(
        "\nwell-definedness: r-actions applicable in an r-state where some position has no "
        "move\n");
    for (const auto& g : r.by_raction)
        fmt::print("  {:<18} {:>4} r-states, {:>6} positions, e.g. {}\n", raction_name(g.raction),
                   g.rstates, g.positions, g.example);
    if (r.by_raction.empty()) fmt::print("  none\n");
}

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

void print_text(const RSpaceOptimization& r) {
    fmt::print(
        "best r-space policy on the {}x{} board against the {} defender: {:.4f} white moves "
        "(exact), {} forced-draw starts\n",
        r.size, r.size, to_string(r.defender), r.best.mean_white_moves, r.best.forced_draw_starts);
    for (const auto& st : r.starts)
        fmt::print("  from {}: {:.4f} after {} iterations ({} dampings), ended by {}{}\n", st.start,
                   st.result.best_mean, st.result.steps.size(), st.result.dampings,
                   ending_name(st.result.ending), r.reached_best(st) ? "  <- the best found" : "");
    fmt::print(
        "  the best found, by {} of {} starts ({:.1f} s in all); stored as policy '{}' in "
        "'{}'\n",
        r.starts_reaching_best(), r.starts.size(), r.seconds, r.name, r.database);
    fmt::print("  play it with: rookie eval{} --strategy learned --policy {}\n",
               r.size == 8 ? "" : fmt::format(" --size {}", r.size), r.name);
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
        print_text(r);
    return code(ExitCode::Success);
}

}  // namespace

int run_rspace(const RSpaceOptions& o) {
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
        print_text(r);
    return code(ExitCode::Success);
}

}  // namespace rookie
