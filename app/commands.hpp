#pragma once
// The subcommands of `rookie`. main.cpp parses the command line (CLI11 lives there alone) and
// calls one of these; each returns the process exit code and writes results to stdout, errors
// as one line to stderr.

#include <string>

namespace rookie {

struct PerftOptions {
    std::string fen;
    int depth = 1;
    bool divide = false;
};
int run_perft(const PerftOptions& options);

struct BenchOptions {
    std::string what = "all";  // perft | all
    int perft_depth = 8;
    int repeat = 1;
    bool stockfish = true;
    bool json = false;
};
int run_bench(const BenchOptions& options);

int run_demo();

}  // namespace rookie
