#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"

namespace rookie {

// `rookie demo` grows with the project: until the tablebase, learner and report exist it says
// what it will run and shows the commands that work today.
int run_demo() {
    fmt::print(
        "rookie demo: the paper's experiments end to end.\n"
        "\n"
        "When complete it will: build or reuse the KRK tablebase in rookie.db, evaluate the\n"
        "hand-made strategy exactly, train three rQ-learning runs of 5,000 games, run the grid "
        "and\n"
        "taxi experiments, write reports/demo/report.md and print a summary beside the paper's\n"
        "figures.\n"
        "\n"
        "Available now:\n"
        "  rookie perft FEN DEPTH [--divide]   Stockfish-compatible perft counts\n"
        "  rookie bench perft                  perft speed against Stockfish\n"
        "\n"
        "A taste, perft 6 of the first REFERENCE position:\n");
    PerftOptions perft;
    perft.fen = "8/8/8/4k3/8/8/8/R3K3 w - - 0 1";
    perft.depth = 6;
    return run_perft(perft);
}

}  // namespace rookie
