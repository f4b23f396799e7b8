// The text of `rookie selfplay` and `rookie train --self-play` (experiments/self_play.hpp).

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "experiments/self_play.hpp"

namespace rookie {

namespace {

std::string interval(const SeedSummary& s, int digits) {
    return std::isfinite(s.mean) ? fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", s.mean, digits, s.lo,
                                               digits, s.hi, digits)
                                 : "draws";
}

// "lo-hi" over the seeds of one checkpoint's figure (one number when they agree).
template <class Get>
std::string range(const std::vector<SelfPlayRun>& runs, std::size_t c, Get get) {
    long lo = get(runs.front().points[c]), hi = lo;
    for (const auto& r : runs) {
        lo = std::min(lo, long(get(r.points[c])));
        hi = std::max(hi, long(get(r.points[c])));
    }
    return lo == hi ? fmt::format("{}", lo) : fmt::format("{}-{}", lo, hi);
}

}  // namespace

std::string self_play_text(const SelfPlayReport& r) {
    const auto& o = r.options;
    std::string out = fmt::format(
        "self-play on {}x{}, schedule {}, white {} over the hand-made r-space, the defender "
        "over its {} (alpha {}, epsilon {}), seeds {}..{} ({}): exact over all starts\n\n",
        o.size, o.size, to_string(o.schedule), learn::to_string(o.method),
        krk::to_string(o.black.view), o.black.alpha, o.black.epsilon, o.seeds.front(),
        o.seeds.back(), o.seeds.size());
    auto to = std::back_inserter(out);
    if (o.schedule == SelfPlaySchedule::Defender)
        fmt::format_to(to,
                       "  white learned {} games against the random king, then stayed as it "
                       "was; the games below are the defender's\n\n",
                       o.white_games);
    const bool repair = o.schedule == SelfPlaySchedule::Repair;
    fmt::format_to(to, "  {:>8}  {:>26}  {:>15}  {:>15}  {:>22}{}\n", "games",
                   "white vs random king", "optimal holds", "learned holds", "share of optimal's",
                   repair ? "  reverted" : "");
    for (std::size_t c = 0; c < o.games.size(); ++c)
        fmt::format_to(
            to, "  {:>8}  {:>26}  {:>15}  {:>15}  {:>22}{}\n", o.games[c],
            interval(r.white_random[c], 3),
            range(r.runs, c, [](const SelfPlayPoint& p) { return p.optimal_holds; }),
            range(r.runs, c, [](const SelfPlayPoint& p) { return p.black_holds; }),
            interval(r.black_share[c], 4),
            repair
                ? fmt::format("  {:>8}",
                              range(r.runs, c, [](const SelfPlayPoint& p) { return p.reverted; }))
                : "");
    fmt::format_to(to,
                   "\n  (white: mean white moves [95% bootstrap interval over the seeds], bare; "
                   "holds: the starts a defender keeps from a sure mate, lowest-highest over the "
                   "seeds; learned: the defender over black's relations{})\n",
                   repair ? "; reverted: r-states sent back to the hand-made order" : "");
    fmt::format_to(to, "  the hand-made strategy against the random king: {:.4f}\n", r.handmade);
    fmt::format_to(
        to,
        "  the first run: {:.0f} games a second over its last {} games, one core; "
        "{:.0f} s in all\n",
        r.games_per_second,
        o.games.size() > 1 ? o.games.back() - o.games[o.games.size() - 2] : o.games.back(),
        r.seconds);
    return out;
}

std::string self_play_run_text(const SelfPlayReport& r) {
    const SelfPlayPoint& p = r.runs.front().points.back();
    const auto& o = r.options;
    std::string out = fmt::format(
        "{}: {} games of self-play on {}x{} in {:.2f} s of CPU ({:.0f} games/s)\n", o.name, p.games,
        o.size, o.size, p.cpu_seconds, p.cpu_seconds > 0 ? double(p.games) / p.cpu_seconds : 0.0);
    auto to = std::back_inserter(out);
    fmt::format_to(to,
                   "  white, bare, exact against the random king: {:.4f} white moves, draw "
                   "probability {:.6f}\n",
                   p.white_random, p.white_random_draw);
    fmt::format_to(to, "  starts held against white: by the optimal defender {}, by {}-black {}\n",
                   p.optimal_holds, o.name, p.black_holds);
    fmt::format_to(to,
                   "stored white as '{}' (eval --strategy learned --policy {} --shield none) and "
                   "the defender as '{}-black' (eval --defender policy:{}-black)\n",
                   o.name, o.name, o.name, o.name);
    return out;
}

}  // namespace rookie
