// `rookie selfplay`: white's learner and a defender that learns, in the same games, exact over
// seeds at each checkpoint (experiments/self_play.hpp), as text or JSON.

#include <cmath>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/list_flags.hpp"
#include "app/refuse.hpp"
#include "base/statistics.hpp"
#include "experiments/self_play.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

std::string interval(const SeedSummary& s, int digits) {
    return std::isfinite(s.mean) ? fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", s.mean, digits, s.lo,
                                               digits, s.hi, digits)
                                 : "draws";
}

template <class Get>
std::string range(const std::vector<SelfPlayRun>& runs, std::size_t c, Get get) {
    long lo = get(runs.front().points[c]), hi = lo;
    for (const auto& r : runs) {
        lo = std::min(lo, long(get(r.points[c])));
        hi = std::max(hi, long(get(r.points[c])));
    }
    return lo == hi ? fmt::format("{}", lo) : fmt::format("{}-{}", lo, hi);
}

void print_selfplay(const SelfPlayReport& r) {
    const auto& o = r.options;
    fmt::print(
        "self-play on {}x{}, schedule {}, white {} over the hand-made r-space, the defender "
        "over its {} (alpha {}, epsilon {}), seeds {}..{} ({}): exact over all starts\n\n",
        o.size, o.size, to_string(o.schedule), learn::to_string(o.method),
        krk::to_string(o.black.view), o.black.alpha, o.black.epsilon, o.seeds.front(),
        o.seeds.back(), o.seeds.size());
    if (o.schedule == SelfPlaySchedule::Defender)
        fmt::print(
            "  white learned {} games against the random king, then stayed as it was; the games "
            "below are the defender's\n\n",
            o.white_games);
    fmt::print("  {:>8}  {:>26}  {:>15}  {:>15}  {:>22}\n", "games", "white vs random king",
               "optimal holds", "learned holds", "share of optimal's");
    for (std::size_t c = 0; c < o.games.size(); ++c)
        fmt::print("  {:>8}  {:>26}  {:>15}  {:>15}  {:>22}\n", o.games[c],
                   interval(r.white_random[c], 3),
                   range(r.runs, c, [](const SelfPlayPoint& p) { return p.optimal_holds; }),
                   range(r.runs, c, [](const SelfPlayPoint& p) { return p.black_holds; }),
                   interval(r.black_share[c], 4));
    fmt::print(
        "\n  (white: mean white moves [95% bootstrap interval over the seeds], bare; holds: the "
        "starts a defender keeps from a sure mate, lowest-highest over the seeds)\n");
    fmt::print("  the hand-made strategy against the random king: {:.4f}\n", r.handmade);
    fmt::print(
        "  learning both sides: {:.0f} games a second (the first run, one core); {:.0f} s "
        "in all\n",
        r.games_per_second, r.seconds);
}

}  // namespace

int run_selfplay(const SelfPlayCliOptions& o) {
    const auto lists = parse_seeds_and_games("selfplay", o.seeds, o.games);
    if (!lists) return code(ExitCode::Usage);
    SelfPlayOptions request{.database = store::database_path(o.db),
                            .size = o.size,
                            .seeds = lists->seeds,
                            .games = lists->games,
                            .schedule = *parse_schedule_name(o.schedule),
                            .white_games = o.white_games,
                            .block = o.block,
                            .method = *learn::parse_method(o.method),
                            .draw_cost = o.draw_cost,
                            .black = {.view = o.view == "positions" ? krk::DefenderView::Positions
                                                                    : krk::DefenderView::Relations,
                                      .alpha = o.black_alpha,
                                      .epsilon = o.black_epsilon},
                            .threads = o.threads,
                            .quiet = o.quiet || o.json,
                            .name = o.name,
                            .force = o.force};
    if (o.gamma) {
        request.white = white_settings(request.method);
        request.white->gamma = *o.gamma;
    }
    SelfPlayReport r;
    if (const auto refusal = self_play(request, r)) return refuse("selfplay", *refusal);
    if (o.json)
        print_json(self_play_json(r));
    else
        print_selfplay(r);
    return code(ExitCode::Success);
}

}  // namespace rookie
