// The text forms of the r-space survey and of `rspace optimize`'s result (experiments/rspace.hpp).

#include <iterator>
#include <string>

#include <fmt/format.h>

#include "experiments/rspace.hpp"

namespace rookie {

std::string rspace_text(const RSpaceReport& r) {
    std::string s;
    const auto out = std::back_inserter(s);
    const auto& sv = r.survey;
    const bool paper = sv.size == 8;  // the paper's figures are the 8x8 board's
    fmt::format_to(
        out,
        "r-space of the {} relations and {} r-actions over {} white-to-move positions of the "
        "{}x{} board\n\n",
        krk::RelationCount, krk::RActionCount, sv.positions, sv.size, sv.size);
    fmt::format_to(out, "  {:<42} {:>8} {:>8}\n", "", "rookie", paper ? "paper" : "");
    fmt::format_to(out, "  {:<42} {:>8} {:>8}\n", "r-states", sv.rstates.size(),
                   paper ? "1318" : "");
    fmt::format_to(out, "  {:<42} {:>8.2f} {:>8}\n", "applicable r-actions per r-state",
                   sv.mean_applicable, paper ? "2.67" : "");
    fmt::format_to(out, "  {:<42} {:>8} {:>8}\n", "r-state/r-action pairs", sv.pairs, "-");
    fmt::format_to(out, "  {:<42} {:>8} {:>8}\n", "pairs violating well-definedness",
                   sv.violations.size(), "-");
    fmt::format_to(out, "\nhand-made strategy, positions where each r-action fires:\n");
    for (int k = 0; k < krk::RActionCount; ++k)
        if (const long n = sv.manual_use[static_cast<std::size_t>(k)])
            fmt::format_to(out, "  {:<18} {:>7}\n", raction_name(k), n);
    fmt::format_to(
        out,
        "\nwell-definedness: r-actions applicable in an r-state where some position has no "
        "move\n");
    for (const auto& g : r.by_raction)
        fmt::format_to(out, "  {:<18} {:>4} r-states, {:>6} positions, e.g. {}\n",
                       raction_name(g.raction), g.rstates, g.positions, g.example);
    if (r.by_raction.empty()) fmt::format_to(out, "  none\n");
    return s;
}

std::string optimization_text(const RSpaceOptimization& r) {
    std::string s;
    const auto out = std::back_inserter(s);
    fmt::format_to(
        out,
        "best r-space policy on the {}x{} board against the {} defender: {:.4f} white moves "
        "(exact), {} forced-draw starts\n",
        r.size, r.size, to_string(r.defender), r.best.mean_white_moves, r.best.forced_draw_starts);
    for (const auto& st : r.starts)
        fmt::format_to(out, "  from {}: {:.4f} after {} iterations ({} dampings), ended by {}{}\n",
                       st.start, st.result.best_mean, st.result.steps.size(), st.result.dampings,
                       ending_name(st.result.ending),
                       r.reached_best(st) ? "  <- the best found" : "");
    fmt::format_to(
        out,
        "  the best found, by {} of {} starts ({:.1f} s in all); stored as policy '{}' in "
        "'{}'\n",
        r.starts_reaching_best(), r.starts.size(), r.seconds, r.name, r.database);
    fmt::format_to(out, "  play it with: rookie eval{} --strategy learned --policy {}\n",
                   r.size == 8 ? "" : fmt::format(" --size {}", r.size), r.name);
    return s;
}

}  // namespace rookie
