// `rookie perft`: move-path counts of a position, optionally divided by the first move.

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "board/fen.hpp"
#include "board/notation.hpp"
#include "board/perft.hpp"

namespace rookie {

int run_perft(const PerftOptions& options) {
    const auto parsed = parse_fen_oriented(options.fen);
    if (!parsed) {
        fmt::print(stderr, "rookie perft: bad FEN: {}\n", parsed.error());
        return code(ExitCode::Data);
    }
    // Counts are the same for the colour-flipped position; moves are printed as the user's.
    const Position& p = parsed->position;
    std::uint64_t total = 0;
    if (options.divide) {
        for (const auto& [move, nodes] : perft_divide(p, options.depth)) {
            fmt::print("{}: {}\n", to_uci(parsed->to_original(move)), nodes);
            total += nodes;
        }
        fmt::print("\n");
    } else {
        total = perft(p, options.depth);
    }
    fmt::print("Nodes searched: {}\n", total);
    return code(ExitCode::Success);
}

}  // namespace rookie
