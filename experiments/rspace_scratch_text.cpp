// The text form of `rspace scratch`'s report (experiments/rspace_scratch.hpp).

#include <cmath>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "base/statistics.hpp"
#include "experiments/rspace_scratch.hpp"
#include "relations/pool.hpp"

namespace rookie {

namespace {

std::string scratch_cell(const SeedSummary& s) {
    return std::isfinite(s.mean) ? fmt::format("{:.3f} [{:.3f}, {:.3f}]", s.mean, s.lo, s.hi)
                                 : "draws";
}

double scratch_median(const std::vector<ScratchRun>& runs, const auto& get) {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(double(get(r)));
    return median(v);
}

// The top of a tree: its nodes' predicates to `depth` levels, indented, "no" before "yes".
void print_scratch_tree(std::string& s, const krk::PoolTree& t, krk::PoolTree::Key node, int depth,
                        int indent) {
    const auto it = t.nodes().find(node);
    if (it == t.nodes().end() || depth == 0) return;
    fmt::format_to(std::back_inserter(s), "  {:{}}{}?\n", "", indent,
                   krk::predicate_pool()[std::size_t(it->second)].name());
    for (const int side : {0, 1}) {
        const krk::PoolTree::Key child = 2 * node + krk::PoolTree::Key(side);
        const bool inner = t.nodes().count(child) > 0;
        fmt::format_to(std::back_inserter(s), "  {:{}}{}:{}\n", "", indent + 2, side ? "yes" : "no",
                       !inner      ? " a leaf"
                       : depth > 1 ? ""
                                   : " split further");
        print_scratch_tree(s, t, child, depth - 1, indent + 4);
    }
}

}  // namespace

std::string scratch_text(const ScratchReport& r) {
    std::string s;
    const auto& o = r.options;
    fmt::format_to(
        std::back_inserter(s),
        "learned from scratch on {}x{} (the candidate pool's predicates over afterstates; no "
        "hand-made relation, r-action or order), seeds {}..{} ({}): exact mean white moves "
        "against the random king [95% bootstrap interval]\n\n",
        o.size, o.size, o.seeds.front(), o.seeds.back(), o.seeds.size());
    fmt::format_to(std::back_inserter(s), "  {:>8}  {:>24}  {:>14}  {:>7}  {:>7}\n", "games",
                   "learned", "draw prob.", "leaves", "splits");
    for (std::size_t c = 0; c < o.games.size(); ++c)
        fmt::format_to(
            std::back_inserter(s), "  {:>8}  {:>24}  {:>14.6f}  {:>7.0f}  {:>7.0f}\n", o.games[c],
            scratch_cell(r.summary[c]),
            scratch_median(r.runs, [&](const auto& x) { return x.exact[c].draw_probability; }),
            scratch_median(r.runs, [&](const auto& x) { return x.leaves[c]; }),
            scratch_median(r.runs, [&](const auto& x) { return x.splits[c]; }));
    fmt::format_to(std::back_inserter(s), "  the hand-made strategy on {}x{}: {:.4f}\n", o.size,
                   o.size, r.handmade);
    fmt::format_to(
        std::back_inserter(s),
        "  the final policies, bare, against the optimal defender: it holds {:.0f} starts "
        "(median over the seeds) to a draw\n",
        scratch_median(r.runs, [](const auto& x) { return x.against_optimal.forced_draw_starts; }));
    for (std::size_t b = 0; b < o.play_on.size(); ++b)
        fmt::format_to(
            std::back_inserter(s),
            "\n  played on {}x{}: {} (draw prob., median {:.6f}); the hand-made strategy "
            "there: {:.4f}\n",
            o.play_on[b], o.play_on[b], scratch_cell(r.played_on_summary[b]),
            scratch_median(r.runs, [&](const auto& x) { return x.played_on[b].draw_probability; }),
            r.handmade_on[b]);
    fmt::format_to(std::back_inserter(s),
                   "\n  the first seed's tree, its first three levels (of {} splits):\n",
                   r.first.tree.splits());
    print_scratch_tree(s, r.first.tree, 1, 3, 2);
    fmt::format_to(
        std::back_inserter(s),
        "\n(draw probability, leaves reached and splits: medians over the seeds; learning CPU "
        "a run, median: {:.2f} s to {} games; {:.0f} s in all)\n",
        scratch_median(r.runs, [](const auto& x) { return x.cpu_seconds.back(); }), o.games.back(),
        r.seconds);
    return s;
}

}  // namespace rookie
