// `rookie rspace ablate`: every relation and r-action of the KRK r-space left out in turn, the
// best r-space policy found and the default learner's exact figures without it, and the
// smallest set of relations found (experiments/rspace_ablation.hpp), as text or JSON.

#include <cmath>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/list_flags.hpp"
#include "app/refuse.hpp"
#include "experiments/rspace_ablation.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

std::string figure(double x) {
    return std::isfinite(x) ? fmt::format("{:.3f}", x) : "draws";
}

std::string cell(const SeedSummary& s) {
    return std::isfinite(s.mean) ? fmt::format("{:.3f} [{:.3f}, {:.3f}]", s.mean, s.lo, s.hi)
                                 : fmt::format("draws (worst {})", figure(s.worst));
}

void print_row(const AblationReport& r, const AblationRow& row) {
    std::string learned;
    for (const auto& s : row.summaries) learned += fmt::format("  {:>24}", cell(s));
    const double delta = row.best_found - r.full().best_found;
    const std::string draws =
        row.best_found_draws ? fmt::format(" (draws from {} starts)", row.best_found_draws) : "";
    fmt::print("  {:<13} {:<18} {:>5} {:>8} {:>+7.3f}{}{}\n", row.kind,
               row.removed.empty() ? "-" : row.removed, row.rstates, figure(row.best_found),
               std::isfinite(delta) ? delta : 0.0, learned, draws);
}

void print_text(const AblationReport& r) {
    fmt::print(
        "ablation of the r-space on the 8x8 board: exact mean white moves against the random "
        "king, learned over seeds {}..{} ({} seeds; mean [95% bootstrap interval])\n\n",
        r.seeds.front(), r.seeds.back(), r.seeds.size());
    std::string head;
    for (long g : r.games) head += fmt::format("  {:>24}", fmt::format("learned, {} games", g));
    fmt::print("  {:<13} {:<18} {:>5} {:>8} {:>7}{}\n", "left out", "", "rs", "best", "delta",
               head);
    for (const auto& row : r.rows)
        if (row.kind != "smallest set") print_row(r, row);
    if (r.kept.empty()) return;
    fmt::print(
        "\nsmallest set of relations found within {:.2f} of the full set's best found "
        "(greedy backward elimination; design, by exact evaluation): {} relations\n  kept: ",
        r.tolerance, r.kept.size());
    for (const auto& k : r.kept) fmt::print("{} ", k);
    fmt::print("\n");
    for (const auto& row : r.rows)
        if (row.kind == "smallest set") {
            AblationRow shown = row;
            shown.removed = fmt::format("{} left out", r.dropped.size());
            print_row(r, shown);
        }
    fmt::print("\n{:.0f} s in all\n", r.seconds);
}

}  // namespace

int run_rspace_ablate(const RSpaceOptions& o) {
    if (o.size != 8)
        return fail(
            "rspace ablate", ExitCode::Usage,
            fmt::format("the ablation is on the 8x8 board only, not {}x{}", o.size, o.size));
    const auto lists = parse_seeds_and_games("rspace ablate", o.ablate_seeds, o.ablate_games);
    if (!lists) return code(ExitCode::Usage);
    AblationOptions request{.database = store::database_path(o.db),
                            .seeds = lists->seeds,
                            .games = lists->games,
                            .relations = o.ablate_only != "ractions",
                            .ractions = o.ablate_only != "relations",
                            .parts = o.ablate_parts,
                            .max_iterations = o.max_iterations,
                            .smallest = !o.no_smallest && o.ablate_only != "ractions",
                            .tolerance = o.tolerance,
                            .threads = o.threads,
                            .quiet = o.quiet || o.json};
    const AblationProgress progress =
        o.quiet || o.json ? AblationProgress{} : [](const AblationRow& row) {
            fmt::print(stderr, "{} {}: best found {}, {:.1f} s\n", row.kind,
                       row.removed.empty() ? "-" : row.removed, figure(row.best_found),
                       row.seconds);
        };
    AblationReport r;
    if (const auto refusal = ablate_rspace(request, progress, r))
        return refuse("rspace ablate", *refusal);
    if (o.json)
        print_json(ablation_json(r));
    else
        print_text(r);
    return code(ExitCode::Success);
}

}  // namespace rookie
