// `rookie selfplay`: white's learner and a defender that learns, in the same games, exact over
// seeds at each checkpoint (experiments/self_play.hpp), as text or JSON.

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/list_flags.hpp"
#include "app/refuse.hpp"
#include "experiments/self_play.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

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
                            .gamma = o.gamma,
                            .black = {.view = o.view == "positions" ? krk::DefenderView::Positions
                                                                    : krk::DefenderView::Relations,
                                      .alpha = o.black_alpha,
                                      .epsilon = o.black_epsilon},
                            .threads = o.threads,
                            .quiet = o.quiet || o.json,
                            .name = o.name,
                            .force = o.force};
    SelfPlayReport r;
    if (const auto refusal = self_play(request, r)) return refuse("selfplay", *refusal);
    if (o.json)
        print_json(self_play_json(r));
    else
        fmt::print("{}", self_play_text(r));
    return code(ExitCode::Success);
}

}  // namespace rookie
