// `rookie play`: a human against the engine in the console (app/console.hpp).

#include <iostream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/console.hpp"
#include "app/exit_code.hpp"
#include "board/fen.hpp"
#include "experiments/strategies.hpp"
#include "experiments/tablebase_source.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

int run_play(const PlayOptions& o) {
    if (!o.fen.empty()) {
        const auto parsed = parse_fen(o.fen);
        if (!parsed || !parsed->has_rook()) {
            fmt::print(
                stderr, "rookie play: bad FEN: {}\n",
                parsed ? "the console plays K+R vs K with white owning the rook" : parsed.error());
            return code(ExitCode::Data);
        }
    }
    std::optional<ShieldMode> shield;
    if (o.shield) {
        shield = parse_shield(*o.shield);
        const StrategyInfo* info = find_strategy(o.strategy);
        if (!shield || !info || !info->learned) {
            fmt::print(stderr, "rookie play: {}\n",
                       shield ? "--shield applies to --strategy learned"
                              : fmt::format("unknown shield '{}'", *o.shield));
            return code(ExitCode::Usage);
        }
    }
    const auto path = store::database_path(o.db);
    const Tablebase tb = load_tablebase(path, true);
    StrategyContext ctx(tb);
    ctx.set_policy_source(path, o.policy);
    if (shield) ctx.set_shield(*shield);
    const ConsoleOptions c{.human_white = o.as == "white",
                           .strategy = o.strategy,
                           .policy = o.policy,
                           .database = path.string(),
                           .fen = o.fen,
                           .seed = o.seed,
                           .ascii = o.ascii};
    Console console(c, tb, ctx, std::cout);
    console.run(std::cin);
    return code(ExitCode::Success);
}

}  // namespace rookie
