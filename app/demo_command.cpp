#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/strategies.hpp"
#include "app/tablebase_source.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

// `rookie demo` grows with the project. Today: the tablebase built (or reused) in rookie.db,
// and the hand-made, tablebase and expectimax strategies evaluated exactly, beside the paper's
// and REFERENCE.md's figures. Still to come: rQ-learning runs, grid and taxi, the report.
int run_demo() {
    const auto path = store::database_path(std::nullopt);
    {
        auto db = store::open_for_writing(path);
        if (store::read_tablebase(db)) {
            fmt::print("tablebase: reusing the one stored in '{}'\n", path.string());
        } else {
            RetrogradeTimings t;
            const Tablebase tb = build_tablebase(&t);
            store::write_tablebase(db, tb.values(), t.classify + t.propagate + t.finish);
            fmt::print("tablebase: built in {:.1f} ms and stored in '{}'\n",
                       (t.classify + t.propagate + t.finish) * 1e3, path.string());
        }
    }
    const Tablebase tb = load_tablebase(path, false);
    StrategyContext ctx(tb);

    fmt::print("\nWhite moves to mate from all 175,168 KRK starts, evaluated exactly:\n\n");
    fmt::print("  {:<44} {:>10} {:>12}\n", "white's policy", "vs random", "vs optimal");
    fmt::print("  {:<44} {:>10} {:>12}\n", "paper: hand-made strategy (100 starts x 3)", "14.646",
               "-");
    fmt::print("  {:<44} {:>10} {:>12}\n", "paper: rQ-learning, 5,000 games", "12.07", "-");
    for (const char* name : {"manual", "tablebase", "expectimax"}) {
        const MovePolicy policy = *make_strategy(name, ctx);
        const auto random = evaluate_exact(ctx.graph(), policy, Defender::Random);
        const auto optimal = evaluate_exact(ctx.graph(), policy, Defender::Optimal);
        const std::string worst = optimal.forced_draw_starts
                                      ? fmt::format("{} draws", optimal.forced_draw_starts)
                                      : fmt::format("{:.4f}", optimal.mean_white_moves);
        fmt::print("  {:<44} {:>10.4f} {:>12}\n", fmt::format("rookie: {}", name),
                   random.mean_white_moves, worst);
    }
    fmt::print("  {:<44} {:>10} {:>12}\n", "REFERENCE: the optimum against the random king",
               "5.708", "");
    fmt::print(
        "\nStill to come in the demo: three rQ-learning runs of 5,000 games, the grid and taxi\n"
        "experiments, and the report in reports/demo/.\n"
        "Try: rookie tablebase probe '8/8/8/8/8/2k5/1R6/K7 w - - 0 1'\n");
    return code(ExitCode::Success);
}

}  // namespace rookie
