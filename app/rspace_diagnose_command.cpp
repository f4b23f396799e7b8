// `rookie rspace diagnose`: where a policy over the r-space loses against the optimum, r-state
// by r-state, and how much of it the r-space imposes (experiments/rspace.hpp's diagnosis),
// rendered as text or JSON, the most aliased r-states drawn as SVG boards in --out.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/refuse.hpp"
#include "experiments/rspace.hpp"
#include "relations/relations.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

namespace fs = std::filesystem;

void print_text(const RSpaceDiagnosisReport& r, int top) {
    const auto& d = r.diagnosis;
    fmt::print("diagnosis of the r-space on the {}x{} board under {}\n\n", r.size, r.size,
               r.subject);
    fmt::print("  {:<44} {:>9.4f}\n", "exact mean white moves (random king)", r.exact_mean);
    fmt::print("  {:<44} {:>9.4f}\n", "optimum (expectimax)", r.optimum);
    fmt::print("  {:<44} {:>9.4f}\n", "gap", r.gap());
    fmt::print("  {:<44} {:>9.4f}  (off the gap by {:.1e})\n", "sum of the r-states' costs", d.cost,
               r.residual());
    fmt::print("  {:<44} {:>9.4f}\n", "  vocabulary (the r-actions' moves)", d.vocabulary);
    fmt::print("  {:<44} {:>9.4f}\n", "    coverage (no optimal move offered)", d.coverage);
    fmt::print("  {:<44} {:>9.4f}\n", "    instantiation (moves played at random)",
               d.instantiation);
    fmt::print("  {:<44} {:>9.4f}\n", "  aliasing (one r-action per r-state)", d.aliasing);
    fmt::print("  {:<44} {:>9.4f}\n", "  choice (the policy's, not the best single)", d.choice);
    fmt::print("  {:<44} {:>5} of {}\n", "aliased r-states (a start the best misses)",
               d.rstates_aliased, d.rstates.size());
    if (r.forced_draw_starts)
        fmt::print(
            "  the policy draws from {} starts: its mean is over the others, and the costs do "
            "not add up to the gap\n",
            r.forced_draw_starts);
    if (const auto& e = r.estimate)
        fmt::print(
            "  estimated from {} played games (seed {}, {} moves): aliasing {:.4f} per game; "
            "rank correlation with the exact {}, {} of the exact 10 most aliased in the "
            "estimate's 10\n",
            e->games, e->seed, e->estimate.moves, e->estimate.aliasing,
            std::isfinite(e->rank_correlation) ? fmt::format("{:.2f}", e->rank_correlation)
                                               : std::string("undefined"),
            e->top10_overlap);
    fmt::print("\nthe costliest r-states (moves per start; the relations that hold):\n");
    fmt::print("  {:>8} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7}  {:<16} {:<16} {:>9}  relations\n",
               "r-state", "visits", "cost", "vocab", "alias", "est.", "choice", "plays",
               "best single", "unserved");
    for (std::size_t i = 0; i < d.rstates.size() && int(i) < top; ++i) {
        const auto& s = d.rstates[i];
        const krk::EstimatedAliasing* e = r.estimate ? r.estimate->of(s.rstate) : nullptr;
        fmt::print(
            "  {:>8} {:>6.2f}% {:>7.4f} {:>7.4f} {:>7.4f} {:>7} {:>7.4f}  {:<16} {:<16} {:>9}  "
            "{}\n",
            s.rstate, 100 * s.visit_share, s.cost, s.vocabulary, s.aliasing,
            e ? fmt::format("{:.4f}", e->aliasing) : "-", s.choice, krk::raction_name(s.raction),
            krk::raction_name(s.best_single), fmt::format("{}/{}", s.unserved, s.positions),
            krk::describe_rstate(s.rstate));
    }
    if (!r.pairs.empty()) fmt::print("\nthe most aliased r-states, two starts each:\n");
    for (const auto& p : r.pairs) {
        const auto& s = d.rstates[p.index];
        fmt::print("  r-state {} ({:.4f} moves): {} serves {} ({:.3f}; {} {:.3f})\n", s.rstate,
                   s.aliasing, krk::raction_name(s.best_single), p.served_fen, p.served_single,
                   krk::raction_name(s.needed), p.served_needed);
        fmt::print("  {:>{}}  but {} needs {} ({:.3f} against {:.3f})\n", "",
                   fmt::formatted_size("r-state {}", s.rstate), p.unserved_fen,
                   krk::raction_name(s.needed), p.unserved_needed, p.unserved_single);
    }
}

// The pictures' directory, made before the long part; returns a refusal's message, or "".
std::string make_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        return fmt::format("cannot create the directory '{}'", dir.string());
    return "";
}

// The pictures, one file each; returns a refusal's message, or "".
std::string write_pictures(const RSpaceDiagnosisReport& r, const fs::path& dir) {
    for (std::size_t i = 0; i < r.pairs.size(); ++i) {
        const auto& s = r.diagnosis.rstates[r.pairs[i].index];
        const fs::path file = dir / fmt::format("aliased-{}-rstate-{}.svg", i + 1, s.rstate);
        std::ofstream out(file, std::ios::binary);
        out << r.pairs[i].svg;
        if (!out) return fmt::format("cannot write '{}'", file.string());
    }
    return "";
}

}  // namespace

int run_rspace_diagnose(const RSpaceOptions& o) {
    const RSpaceDiagnoseOptions request{.database = store::database_path(o.db),
                                        .size = o.size,
                                        .policy = o.policy,
                                        .pictures = o.pictures,
                                        .quiet = o.quiet || o.json,
                                        .estimate_games = o.estimate,
                                        .estimate_seed = o.seed};
    std::error_code ec;  // an --out that cannot be a directory, refused before the work
    if (!o.out.empty() && fs::exists(o.out, ec) && !fs::is_directory(o.out, ec))
        return fail("rspace diagnose", ExitCode::Data,
                    fmt::format("cannot create the directory '{}'", o.out));
    RSpaceDiagnosisReport r;
    if (const auto refusal = diagnose_rspace_policy(request, r))
        return refuse("rspace diagnose", *refusal);
    if (!o.out.empty()) {
        std::string why = make_directory(o.out);
        if (why.empty()) why = write_pictures(r, o.out);
        if (!why.empty()) return fail("rspace diagnose", ExitCode::Data, why);
    }
    if (o.json) {
        print_json(diagnosis_json(r));
    } else {
        print_text(r, o.top);
        if (!o.out.empty() && !r.pairs.empty())
            fmt::print("\n{} pictures written to '{}'\n", r.pairs.size(), o.out);
    }
    return code(ExitCode::Success);
}

}  // namespace rookie
