// `rookie rspace scratch`: the representation learned from the candidate pool alone, exact
// over seeds, and played on other boards (experiments/rspace_scratch.hpp), as text or JSON.

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/list_flags.hpp"
#include "app/refuse.hpp"
#include "experiments/rspace_scratch.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

int run_rspace_scratch(const RSpaceOptions& o) {
    const auto lists = parse_seeds_and_games("rspace scratch", o.ablate_seeds, o.ablate_games);
    if (!lists) return code(ExitCode::Usage);
    ScratchOptions request{.database = store::database_path(o.db),
                           .size = o.size,
                           .play_on = o.play_on,
                           .seeds = lists->seeds,
                           .games = lists->games,
                           .threads = o.threads,
                           .quiet = o.quiet || o.json,
                           .name = o.name,
                           .force = o.force};
    request.settings.epsilon = o.epsilon;
    request.settings.block = o.scratch_block;
    request.settings.max_splits = o.scratch_max_splits;
    ScratchReport r;
    if (const auto refusal = learn_from_scratch(request, r))
        return refuse("rspace scratch", *refusal);
    if (o.json)
        print_json(scratch_json(r));
    else
        fmt::print("{}", scratch_text(r));
    if (!o.name.empty() && !o.json)
        fmt::print(
            "stored the first seed's final policy as '{}' (rookie eval --strategy scratch "
            "--policy {})\n",
            o.name, o.name);
    return code(ExitCode::Success);
}

}  // namespace rookie
