#pragma once
// The subcommands of `rookie`. main.cpp parses the command line (CLI11 lives there alone) and
// calls one of these; each returns the process exit code and writes results to stdout, errors
// as one line to stderr.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rookie {

struct PerftOptions {
    std::string fen;
    int depth = 1;
    bool divide = false;
};
int run_perft(const PerftOptions& options);

struct BenchOptions {
    std::string what = "all";  // perft | tablebase | relations | all
    int perft_depth = 8;
    int repeat = 1;
    bool stockfish = true;
    bool json = false;
};
int run_bench(const BenchOptions& options);

int run_demo();

struct TablebaseOptions {
    std::string action;  // build | probe | verify | stats
    std::optional<std::string> db;
    std::vector<std::string> fens;
    std::optional<std::string> gaviota;
    std::optional<std::string> krkopt;
    bool json = false;
    bool quiet = false;
};
int run_tablebase(const TablebaseOptions& options);

struct EvalOptions {
    std::string strategy = "tablebase";
    std::string defender = "random";
    int positions = 0;  // > 0: the paper's protocol; 0: exact over all starts
    int repeat = 3;
    std::uint64_t seed = 1;
    std::optional<std::string> db;
    bool json = false;
    bool quiet = false;
};
int run_eval(const EvalOptions& options);

struct ExplainOptions {
    std::string fen;
    bool list = false;
    bool markdown = false;
    std::optional<std::string> db;
    bool json = false;
    bool quiet = false;
};
int run_explain(const ExplainOptions& options);

struct RSpaceOptions {
    bool json = false;
};
int run_rspace(const RSpaceOptions& options);

}  // namespace rookie
