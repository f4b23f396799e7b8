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
    std::string what = "all";  // perft | tablebase | relations | train | all
    int perft_depth = 8;
    int repeat = 1;
    bool stockfish = true;
    bool json = false;
};
int run_bench(const BenchOptions& options);

int run_demo();

int run_uci();

struct PlayOptions {
    std::string as = "white";
    std::string strategy = "tablebase";
    std::string policy;
    std::string fen;
    std::uint64_t seed = 1;
    bool ascii = false;
    std::optional<std::string> db;
};
int run_play(const PlayOptions& options);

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
    std::string domain = "krk";                // krk | grid | taxi
    std::optional<std::string> size, variant;  // grid, taxi: where to play (default: as learned)
    int paths = 0;                             // grid, taxi: example episodes to show
    std::string strategy = "tablebase";
    std::string policy;  // for strategy learned: a policy name, empty = the newest KRK policy
    std::string pgn;     // the paper's protocol: write the games to this PGN file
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
    std::string domain = "krk";  // krk | grid | taxi (--list only)
    std::string fen;
    bool list = false;
    bool markdown = false;
    std::optional<std::string> db;
    bool json = false;
    bool quiet = false;
};
int run_explain(const ExplainOptions& options);

struct TrainOptions {
    std::string domain = "krk";    // krk | grid | taxi
    std::optional<long> episodes;  // default: krk 5,000, grid 100, taxi 500
    std::uint64_t seed = 1;
    std::string name;  // default krk-<defender>-s<seed>, grid-<size>[-flat]-s<seed>,
                       // taxi-<variant>[-flat]-s<seed>; with --runs R: NAME-1 .. NAME-R
    std::string defender = "random";  // krk
    std::string size = "5x5";         // grid
    std::string variant = "classic";  // taxi
    std::string baseline = "none";    // grid, taxi: flat = one-step Q-learning, primitive view
    double alpha = 0.1, alpha_min = 0.0, epsilon = 0.1, lambda = 0.9, q0 = 0.0;
    std::optional<double> gamma;          // default: krk 0.9, grid and taxi 0.99
    std::optional<std::string> schedule;  // default: krk visits, grid and taxi constant
    bool one_step = false;
    int runs = 1;
    long checkpoint_every = 1000;
    std::optional<long> curve_every;  // default: krk 500, grid 1, taxi 10
    std::optional<std::string> db;
    bool resume = false;
    bool environment_given = false;  // --defender, --size, --variant or --baseline was given
    bool json = false;
    bool no_progress = false;
    bool quiet = false;
};
int run_train(const TrainOptions& options);

struct PoliciesOptions {
    std::optional<std::string> db;
    bool json = false;
};
int run_policies(const PoliciesOptions& options);

struct ReportOptions {
    std::string out = "reports/latest";
    std::optional<std::string> db;
    std::vector<std::string> policies;    // KRK policies to include (default: every one stored)
    std::vector<std::string> strategies;  // built-in strategies (default: all; manual always)
    std::uint64_t seed = 1;               // the paper's protocol and the example paths
    bool quiet = false;
};
int run_report(const ReportOptions& options);

struct RSpaceOptions {
    bool optimize = false;  // rspace optimize: policy iteration for the best r-space policy
    std::string defender = "random";
    std::string name;  // default best-<defender>
    int max_iterations = 40;
    std::optional<std::string> db;
    bool json = false;
    bool quiet = false;
};
int run_rspace(const RSpaceOptions& options);

}  // namespace rookie
