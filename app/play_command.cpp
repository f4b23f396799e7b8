#include <iostream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/console.hpp"
#include "app/exit_code.hpp"
#include "app/strategies.hpp"
#include "app/tablebase_source.hpp"
#include "board/fen.hpp"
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
    const auto path = store::database_path(o.db);
    const Tablebase tb = load_tablebase(path, true);
    StrategyContext ctx(tb);
    ctx.set_policy_source(path, o.policy);
    ConsoleOptions c;
    c.human_white = o.as == "white";
    c.strategy = o.strategy;
    c.policy = o.policy;
    c.fen = o.fen;
    c.seed = o.seed;
    c.ascii = o.ascii;
    Console console(c, tb, ctx, std::cout);
    console.run(std::cin);
    return code(ExitCode::Success);
}

}  // namespace rookie
