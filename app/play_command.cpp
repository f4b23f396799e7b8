// `rookie play`: a human against the engine in the console (play/console.hpp), on the 8x8 board
// or an n x n one (--size N, 3..16). Without --size, a --fen gives the board by its number of
// ranks; with it, the FEN must be of that size.

#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/refuse.hpp"
#include "board/fen.hpp"
#include "board/sized_notation.hpp"
#include "experiments/strategies.hpp"
#include "experiments/tablebase_source.hpp"
#include "play/console.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

// The number of ranks of a FEN's placement (its '/' plus one).
int fen_ranks(const std::string& fen) {
    const std::string placement = fen.substr(0, fen.find(' '));
    return 1 + static_cast<int>(std::count(placement.begin(), placement.end(), '/'));
}

// The board: --size, else the FEN's when it names one of 3..16, else 8 (whose parser then says
// what is wrong with the FEN).
int board_of(const PlayOptions& o) {
    if (o.size) return *o.size;
    const int ranks = o.fen.empty() ? 8 : fen_ranks(o.fen);
    return ranks >= sized::MinSize && ranks <= sized::MaxSize ? ranks : 8;
}

// Why the --fen cannot start a game on the n x n board, or empty. A FEN of another board named
// with --size 8 is told so as the n x n parser tells it for every other size.
std::string fen_error(const PlayOptions& o, int n) {
    if (o.fen.empty()) return "";
    const int ranks = fen_ranks(o.fen);
    if (n == 8 && o.size && ranks != 8 && ranks >= sized::MinSize && ranks <= sized::MaxSize)
        return fmt::format("placement: {} ranks; expected 8 (--size 8)", ranks);
    bool rook = false;
    if (n == 8) {
        const auto parsed = parse_fen(o.fen);
        if (!parsed) return parsed.error();
        rook = parsed->has_rook();
    } else {
        const auto parsed = sized::parse_fen(o.fen, n);
        if (!parsed) return parsed.error();
        rook = parsed->has_rook();
    }
    return rook ? "" : "the console plays K+R vs K with white owning the rook";
}

// The learned strategy's shield (none given: the context's default), or why it is refused.
// Every shield plays on every board.
Result<std::optional<ShieldMode>> shield_of(const PlayOptions& o) {
    if (!o.shield) return std::optional<ShieldMode>{};
    const auto mode = parse_shield(*o.shield);
    if (!mode) return Error{fmt::format("unknown shield '{}'", *o.shield)};
    const StrategyInfo* info = find_strategy(o.strategy);
    if (!info || !info->learned) return Error{"--shield applies to --strategy learned"};
    return std::optional<ShieldMode>{*mode};
}

template <class P, class Tablebase, class Context>
int run_console(const PlayOptions& o, const std::string& db, int n, const Tablebase& tb,
                Context& ctx) {
    const ConsoleOptions c{.human_white = o.as == "white",
                           .defender = o.defender,
                           .strategy = o.strategy,
                           .policy = o.policy,
                           .database = db,
                           .fen = o.fen,
                           .seed = o.seed,
                           .ascii = o.ascii,
                           .size = n};
    try {
        Console<P> console(c, tb, ctx, std::cout);
        console.run(std::cin);
    } catch (const DefenderRefused& e) {
        return fail("play", ExitCode::Data, e.what());
    }
    return code(ExitCode::Success);
}

}  // namespace

int run_play(const PlayOptions& o) {
    const int n = board_of(o);
    if (const std::string why = fen_error(o, n); !why.empty())
        return fail("play", ExitCode::Data, "bad FEN: " + why);
    const auto shield = shield_of(o);
    if (!shield) return fail("play", ExitCode::Usage, shield.error());
    if (o.defender != "tablebase" && (!o.defender.starts_with("policy:") || o.defender.size() == 7))
        return fail("play", ExitCode::Usage,
                    fmt::format("unknown defender '{}' (tablebase or policy:NAME)", o.defender));
    if (o.defender != "tablebase" && o.as != "white")
        return fail("play", ExitCode::Usage, "--defender applies to --as white");
    const auto path = store::database_path(o.db);
    if (n == 8) {
        const Tablebase tb = load_tablebase(path, true);
        StrategyContext ctx(tb);
        ctx.set_policy_source(path, o.policy);
        if (*shield) ctx.set_shield(**shield);
        return run_console<Position>(o, path.string(), n, tb, ctx);
    }
    const sized::SizedTablebase tb = load_sized_tablebase(path, n, true);
    const ShieldMode mode = shield->value_or(ShieldMode::Progress);
    if (o.strategy == "learned" && o.as == "black" && mode != ShieldMode::None)
        fmt::print(stderr,
                   "rookie play: the {} shield's {} computed over every start of {}x{} before "
                   "rookie's first move ({}; --shield none starts at once)\n",
                   to_string(mode), mode == ShieldMode::Budget ? "tables are" : "proof is", n, n,
                   mode == ShieldMode::Budget ? "5 s on 10x10, 3 minutes and 6 GB on 16x16"
                                              : "seconds on 10x10, minutes on 16x16");
    SizedStrategyContext ctx(tb);
    ctx.set_policy_source(path, o.policy);
    if (*shield) ctx.set_shield(**shield);
    return run_console<sized::Position>(o, path.string(), n, tb, ctx);
}

}  // namespace rookie
