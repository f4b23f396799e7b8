// `rookie train --self-play`: one run of self-play (experiments/self_play.hpp), white's learner
// with train's settings and a defender that learns in the same games, both stored: white as
// --name, the defender as NAME-black. It stores at the end (no checkpoints, no --resume yet).

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/refuse.hpp"
#include "experiments/registry.hpp"
#include "experiments/self_play.hpp"
#include "experiments/training.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

// Why these train options cannot go with --self-play, if they cannot.
std::optional<Refusal> check_self_play(const TrainOptions& o) {
    if (o.domain != "krk") return Refusal::usage("--self-play is KRK's (--domain krk)");
    for (const std::string& flag : o.given)
        if (flag == "--defender" || flag == "--baseline" || flag == "--variant")
            return Refusal::usage(fmt::format("{} does not go with --self-play", flag));
    if (o.runs != 1) return Refusal::usage("--self-play learns one run (rookie selfplay: seeds)");
    if (o.resume) return Refusal::usage("--self-play does not resume yet");
    return std::nullopt;
}

void render(const SelfPlayReport& r) {
    const SelfPlayRun& run = r.runs.front();
    const SelfPlayPoint& p = run.points.back();
    const auto& o = r.options;
    fmt::print("{}: {} games of self-play on {}x{} in {:.2f} s of CPU ({:.0f} games/s)\n", o.name,
               p.games, o.size, o.size, p.cpu_seconds,
               p.cpu_seconds > 0 ? double(p.games) / p.cpu_seconds : 0.0);
    fmt::print(
        "  white, bare, exact against the random king: {:.4f} white moves, draw "
        "probability {:.6f}\n",
        p.white_random, p.white_random_draw);
    fmt::print("  starts held against white: by the optimal defender {}, by {}-black {}\n",
               p.optimal_holds, o.name, p.black_holds);
    fmt::print(
        "stored white as '{}' (eval --strategy learned --policy {}) and the defender as "
        "'{}-black' (eval --defender policy:{}-black)\n",
        o.name, o.name, o.name, o.name);
}

}  // namespace

int run_train_self_play(const TrainOptions& o) {
    if (auto refused = check_self_play(o)) return refuse("train", *refused);
    const DomainSpec& spec = *find_domain("krk");
    const auto env = spec.parse_environment(o.environment);
    if (!env) return refuse("train", Refusal::usage(env.error()));
    SelfPlayOptions request{.database = store::database_path(o.db),
                            .size = env->board_size,
                            .seeds = {o.seed},
                            .games = {o.episodes.value_or(spec.train.episodes)},
                            .white = settings_from(o, spec, false, o.seed),
                            .threads = 1,
                            .quiet = o.quiet || o.json,
                            .name = !o.name.empty() ? o.name
                                    : env->board_size == 8
                                        ? fmt::format("krk-selfplay-s{}", o.seed)
                                        : fmt::format("krk-selfplay-{}x{}-s{}", env->board_size,
                                                      env->board_size, o.seed)};
    request.method = request.white->method;
    SelfPlayReport r;
    if (const auto refusal = self_play(request, r)) return refuse("train", *refusal);
    if (o.json)
        print_json(self_play_json(r));
    else
        render(r);
    return code(ExitCode::Success);
}

}  // namespace rookie
