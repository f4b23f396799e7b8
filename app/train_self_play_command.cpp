// `rookie train --self-play`: one run of self-play (experiments/self_play.hpp), white's learner
// with train's settings and a defender that learns in the same games, both stored: white as
// --name, the defender as NAME-black. It stores at the end (no checkpoints, no --resume yet).

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/refuse.hpp"
#include "experiments/self_play.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

int run_train_self_play(const TrainOptions& o) {
    SelfPlayOptions request;
    if (auto refused = train_self_play_request(o, store::database_path(o.db), request))
        return refuse("train", *refused);
    request.quiet = o.quiet || o.json;
    SelfPlayReport r;
    if (const auto refusal = self_play(request, r)) return refuse("train", *refusal);
    if (o.json)
        print_json(self_play_json(r));
    else
        fmt::print("{}", self_play_run_text(r));
    return code(ExitCode::Success);
}

}  // namespace rookie
