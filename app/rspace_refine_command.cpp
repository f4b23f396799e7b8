// `rookie rspace refine`: the learner that splits r-states by pool predicates as it plays,
// beside the same learner over the hand-made r-space, exact over seeds
// (experiments/rspace_refine.hpp), as text or JSON.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/list_flags.hpp"
#include "app/refuse.hpp"
#include "base/statistics.hpp"
#include "experiments/rspace_refine.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

std::string refined_cell(const SeedSummary& s) {
    return std::isfinite(s.mean) ? fmt::format("{:.3f} [{:.3f}, {:.3f}]", s.mean, s.lo, s.hi)
                                 : "draws";
}

void print_text(const RefineReport& r) {
    const auto& o = r.options;
    fmt::print(
        "the r-space refined from played games (a round of splits every {} games, at least "
        "{} moves per game, at most {} a round), seeds {}..{} ({}): exact mean white moves "
        "against the random king [95% bootstrap interval]\n\n",
        o.block, o.threshold, o.max_splits, o.seeds.front(), o.seeds.back(), o.seeds.size());
    fmt::print("  {:>8}  {:>24}  {:>24}  {:>9}  {:>9}\n", "games", "refined", "hand-made r-space",
               "splits", "states");
    for (std::size_t c = 0; c < o.games.size(); ++c) {
        std::vector<double> splits, states;
        for (const auto& run : r.refined) {
            splits.push_back(double(run.splits[c]));
            states.push_back(double(run.states[c]));
        }
        fmt::print("  {:>8}  {:>24}  {:>24}  {:>9.0f}  {:>9.0f}\n", o.games[c],
                   refined_cell(r.refined_summary[c]), refined_cell(r.handmade_summary[c]),
                   median(splits), median(states));
    }
    if (o.best_found) {
        std::vector<double> best;
        for (const auto& run : r.refined) best.push_back(run.best_found);
        const SeedSummary s = summarize_seeds(best);
        fmt::print(
            "\n  best policy found over the final refined r-spaces (policy iteration, design): "
            "{}, the best seed {:.4f} (the hand-made r-space: 7.8965)\n",
            refined_cell(s), *std::min_element(best.begin(), best.end()));
    }
    std::vector<double> cpu, base;
    for (const auto& run : r.refined) cpu.push_back(run.cpu_seconds);
    for (const auto& run : r.handmade) base.push_back(run.cpu_seconds);
    fmt::print(
        "\n(splits and states: medians over the seeds; learning CPU a run, median: refined "
        "{:.2f} s, hand-made {:.2f} s; {:.0f} s in all)\n",
        median(cpu), median(base), r.seconds);
}

}  // namespace

int run_rspace_refine(const RSpaceOptions& o) {
    if (o.size != 8)
        return fail(
            "rspace refine", ExitCode::Usage,
            fmt::format("the refinement is on the 8x8 board only, not {}x{}", o.size, o.size));
    const auto lists = parse_seeds_and_games("rspace refine", o.ablate_seeds, o.ablate_games);
    if (!lists) return code(ExitCode::Usage);
    const RefineOptions request{.database = store::database_path(o.db),
                                .seeds = lists->seeds,
                                .games = lists->games,
                                .block = o.block,
                                .threshold = o.split_threshold,
                                .max_splits = o.max_splits,
                                .threads = o.threads,
                                .best_found = o.best_found,
                                .quiet = o.quiet || o.json};
    RefineReport r;
    if (const auto refusal = refine_rspace(request, r)) return refuse("rspace refine", *refusal);
    if (o.json)
        print_json(refine_json(r));
    else
        print_text(r);
    return code(ExitCode::Success);
}

}  // namespace rookie
