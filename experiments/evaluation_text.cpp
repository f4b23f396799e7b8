#include "experiments/evaluation_text.hpp"

#include <iterator>

#include <fmt/format.h>

#include "ractions/ractions.hpp"

namespace rookie {

using krk::raction_name;

namespace {

void append_text(std::string& out, const LossReport& l) {
    auto to = std::back_inserter(out);
    fmt::format_to(to, "  policy             {}\n  the optimum        {:.4f} (expectimax)\n",
                   l.policy, l.optimum);
    if (!l.split) {
        out +=
            "  best r-space policy unknown (run 'rookie rspace optimize' to split the "
            "loss)\n";
        return;
    }
    fmt::format_to(to,
                   "  best r-space policy found {:.4f} (an estimate: representation loss {:.4f}, "
                   "learning loss {:.4f})\n",
                   l.split->rspace_best, l.split->representation(), l.split->learning());
    if (l.differences.empty()) return;
    fmt::format_to(to, "  where the learned choices cost most ({} r-states differ):\n",
                   l.differences.size());
    for (std::size_t i = 0; i < l.differences.size() && i < 5; ++i) {
        const auto& d = l.differences[i];
        fmt::format_to(to, "    costs {:.4f}: {} instead of {} in [{}]\n", d.cost,
                       raction_name(d.chosen), raction_name(d.reference),
                       krk::describe_rstate(d.rstate));
    }
}

// What played: the strategy, and a learned one's policy and shield.
std::string played(const KrkExactResult& r) {
    if (r.policy.empty()) return r.strategy;
    return r.strategy + fmt::format(" (policy {}, shield {})", r.policy,
                                    r.shield ? to_string(r.shield->mode) : "none");
}

void append_figures(std::string& out, const ExactEvaluation& e) {
    auto to = std::back_inserter(out);
    fmt::format_to(to, "  mean white moves   {:.4f}  (sd {:.3f} over {})\n", e.mean_white_moves,
                   e.sd_white_moves,
                   e.forced_draw_starts
                       ? fmt::format("the {} mated starts: {} forced-draw starts left out",
                                     e.starts - e.forced_draw_starts, e.forced_draw_starts)
                       : std::string("starts"));
    fmt::format_to(to, "  largest expected   {:.3f}\n", e.max_white_moves);
    fmt::format_to(to, "  draw probability   {:.6f}\n", e.draw_probability_mean);
    fmt::format_to(to, "  starts mated surely {}\n", e.mates);
    fmt::format_to(to, "  forced-draw starts {}\n", e.forced_draw_starts);
}

std::string path_text(const Path& p, std::size_t i) {
    std::string cells;
    for (const auto& c : p.cells) cells += fmt::format(" ({},{})", c[0], c[1]);
    std::string passenger;
    if (p.passenger)
        passenger =
            fmt::format(", passenger at ({},{}) {}", (*p.passenger)[0], (*p.passenger)[1],
                        p.pickup_step < 0 ? std::string("never picked up")
                                          : fmt::format("picked up at step {}", p.pickup_step));
    return fmt::format("  path {}: {} steps, {}, goal ({},{}){}:{}\n", i + 1, p.cells.size() - 1,
                       p.success ? "reached" : "not reached", p.goal[0], p.goal[1], passenger,
                       cells);
}

// "on the 6x6 board: " before the first line off the 8x8 board.
std::string board_prefix(int size) {
    return size != 8 ? fmt::format("on the {}x{} board: ", size, size) : "";
}

}  // namespace

std::string evaluation_text(const KrkExactResult& r) {
    const ExactEvaluation& e = r.e;
    std::string out = board_prefix(r.size);
    auto to = std::back_inserter(out);
    if (r.fixed)
        fmt::format_to(to,
                       "strategy {} against the learned defender {} (it learned against {}), "
                       "exact over all {} starts\n",
                       played(r), r.fixed->name, r.fixed->opponent, e.starts);
    else
        fmt::format_to(to, "strategy {} against the {} defender, exact over all {} starts\n",
                       played(r), to_string(r.defender), e.starts);
    append_figures(out, e);
    if (r.fixed)
        fmt::format_to(to,
                       "  it holds           {} starts (no sure mate); the optimal defender "
                       "holds {}\n",
                       e.forced_draw_starts, r.fixed->optimal_holds);
    if (r.shield)
        fmt::format_to(to,
                       "  shield             {}: no game lasts more than {} moves (the hand-made "
                       "proof's cap)\n",
                       to_string(r.shield->mode), r.shield->bound_max);
    if (r.shield && r.shield->overrides_per_game) {
        fmt::format_to(to,
                       "  learned r-action set aside in {:.3f} moves per game ({:.2f} s, one "
                       "exact pass)\n",
                       *r.shield->overrides_per_game, r.seconds);
    } else {
        fmt::format_to(to, "  value iteration    at most {} sweeps a component, {} ({:.2f} s)\n",
                       e.sweeps, e.converged ? "converged" : "NOT converged", r.seconds);
    }
    if (r.losses) append_text(out, *r.losses);
    return out;
}

std::string evaluation_text(const KrkProtocolResult& r) {
    const PlayedFigures& g = r.games;
    std::string out = board_prefix(r.size);
    auto to = std::back_inserter(out);
    fmt::format_to(to, "strategy {} against the {} defender, {} starts x {} (seed {})\n",
                   r.strategy, to_string(r.defender), r.positions, r.repeat, r.seed);
    fmt::format_to(to, "  games              {}\n", g.games);
    fmt::format_to(to, "  mates              {}\n", g.mates);
    fmt::format_to(to, "  mean white moves   {:.3f}  (sd {:.3f})\n", g.mean_white_moves,
                   g.sd_white_moves);
    fmt::format_to(to, "  longest game       {}\n", g.max_white_moves);
    fmt::format_to(to, "  draws              {:.4f}\n", g.draw_fraction);
    return out;
}

std::string evaluation_text(const GreedyResult& r) {
    const std::string_view domain = r.spec->name;
    std::string out;
    auto to = std::back_inserter(out);
    fmt::format_to(to, "policy {} ({} {}{}, {} episodes) on {} {}\n", r.policy.name, domain,
                   r.learned_on.label(), r.learned_on.flat ? ", flat" : "", r.policy.episodes,
                   domain, r.played_on.label());
    fmt::format_to(to, "  {:<18} {} over {} {} ({:.3f} s)\n", "evaluated", r.a.method, r.a.starts,
                   r.a.method == "exact" ? "starts" : "episodes", r.seconds);
    fmt::format_to(to, "  {:<18} {:.4f}\n", "mean steps", r.a.mean);
    fmt::format_to(to, "  {:<18} {:.4f}\n", "optimal steps", r.a.optimal.value_or(0));
    fmt::format_to(to, "  {:<18} {:.4f}\n", "success rate", r.a.success);
    fmt::format_to(to, "  {:<18} {:.2f}\n", "worst start", r.a.worst);
    fmt::format_to(to, "  {:<18} {} {}, {} pairs\n", "learned", r.rstates,
                   r.learned_on.flat ? "states" : "r-states", r.pairs);
    for (std::size_t i = 0; i < r.paths.size(); ++i) out += path_text(r.paths[i], i);
    return out;
}

}  // namespace rookie
