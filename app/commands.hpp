#pragma once
// The subcommands of `rookie`. cli.cpp parses the command line (CLI11 lives there alone) and
// calls one of these; each returns the process exit code and writes results to stdout, errors
// as one line to stderr.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/evaluation.hpp"
#include "experiments/registry.hpp"
#include "experiments/report.hpp"
#include "experiments/rspace_front.hpp"
#include "experiments/sweep.hpp"
#include "experiments/training.hpp"

namespace rookie {

struct PerftOptions {
    std::string fen;
    int depth = 1;
    bool divide = false;
};
int run_perft(const PerftOptions& options);

struct BenchOptions {
    std::string what = "all";  // perft | tablebase | relations | train | serve | all
    int perft_depth = 8;
    int repeat = 1;
    bool stockfish = true;
    bool json = false;
};
int run_bench(const BenchOptions& options);

struct DemoOptions {
    bool deep = false;  // --deep: also the deep-RL baseline (5 DQN runs through Python)
};
int run_demo(const DemoOptions& options);

int run_uci();

struct PlayOptions {
    std::string as = "white";
    std::string defender = "tablebase";  // --as white: tablebase (perfect) or policy:NAME
    std::string strategy = "tablebase";
    std::string policy;
    std::optional<std::string> shield;  // for strategy learned: progress (default), budget, none
    std::string fen;
    std::uint64_t seed = 1;
    bool ascii = false;
    std::optional<int> size;  // the n x n board, 3..16; unset: the --fen's size, else 8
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
    int size = 8;  // n of the n x n board; 8 is the 8x8 table and its own storage
};
int run_tablebase(const TablebaseOptions& options);

/// eval's options: what to evaluate (experiments/evaluation.hpp), and how to show it.
struct EvalOptions : EvaluationOptions {
    std::optional<std::string> db;
    bool json = false;
    bool quiet = false;
};
int run_eval(const EvalOptions& options);

struct ExplainOptions {
    std::string domain = "krk";  // krk | grid | taxi (--list only)
    std::string fen;
    int size = 8;  // KRK: the n x n board of the FEN
    bool list = false;
    bool markdown = false;
    std::optional<std::string> db;
    bool json = false;
    bool quiet = false;
};
int run_explain(const ExplainOptions& options);

/// train's options: what to learn (experiments/training.hpp), and how to show it.
struct TrainOptions : TrainingOptions {
    bool self_play = false;  // --self-play: a defender learns in the same games (selfplay_command)
    std::optional<std::string> db;
    bool json = false;
    bool no_progress = false;
    bool quiet = false;
};
int run_train(const TrainOptions& options);

/// sweep's options: the grid and where it goes (experiments/sweep.hpp), and how to show it.
struct SweepOptions : SweepRequest {
    bool ladder = false;  // the ablation ladder (experiments/ladder.hpp) instead of the grid
    std::vector<std::string> rungs;  // --ladder's rungs (empty: all)
    bool print_jobs = false;
    bool quiet = false;
};
int run_sweep(const SweepOptions& options);

struct PoliciesOptions {
    std::optional<std::string> db;
    bool json = false;
};
int run_policies(const PoliciesOptions& options);

/// serve's options (serve/server.hpp): where to listen and what to serve.
struct ServeOptions {
    std::string host = "127.0.0.1";
    int port = 8080;  // 0: any free port
    int threads = 8;
    std::optional<std::string> db;
    std::optional<std::string> static_dir;  // default: the repository's serve/static
    bool quiet = false;
};
int run_serve(const ServeOptions& options);

/// report's options: what to report (experiments/report.hpp), and whether to say progress.
struct ReportOptions : ReportRequest {
    bool quiet = false;
};
int run_report(const ReportOptions& options);

/// selfplay's options (experiments/self_play.hpp), and `train --self-play`'s.
struct SelfPlayCliOptions {
    int size = 8;
    std::string seeds = "101-110", games = "20000,100000";
    std::string schedule = "repair", method = "model", view = "relations", name;
    long white_games = 10000, block = 5000;
    double black_alpha = 0.1, black_epsilon = 0.1, draw_cost = 0;
    std::optional<double> gamma;
    unsigned threads = 0;
    std::optional<std::string> db;
    bool force = false, json = false, quiet = false;
};
int run_selfplay(const SelfPlayCliOptions& options);
/// `train --self-play`: one run of experiments/self_play.hpp, both sides stored.
int run_train_self_play(const TrainOptions& options);

struct RSpaceOptions {
    bool optimize = false;  // rspace optimize: policy iteration for the best r-space policy
    bool diagnose = false;  // rspace diagnose: where a policy loses, r-state by r-state
    bool ablate = false;    // rspace ablate: each relation and r-action left out in turn
    bool refine = false;    // rspace refine: the learner that splits r-states as it plays
    bool scratch = false;   // rspace scratch: the representation learned from the pool alone
    int size = 8;           // the n x n board, 3..16
    std::string defender = "random";
    std::string name;  // default best-<defender>
    int max_iterations = 40;
    std::vector<std::string> from;  // stored policies to start from (the hand-made start always)
    int random_starts = 0;
    std::uint64_t seed = 1;
    std::optional<std::string> db;
    bool json = false;
    bool quiet = false;
    bool force = false;  // replace a stored policy of that name
    std::string policy;  // diagnose: a stored policy or manual (default: the best found afresh)
    int pictures = 3;    // diagnose: the most aliased r-states drawn
    int top = 15;        // diagnose: the costliest r-states listed
    std::string out;     // diagnose: the pictures' directory (none: no pictures written)
    long estimate = 0;   // diagnose: games to estimate the aliasing from (0: none)
    std::string ablate_seeds = "101-110";     // ablate: the learner's seeds
    std::string ablate_games = "5000,20000";  // ablate: the checkpoints evaluated
    std::string ablate_only;                  // ablate: relations, ractions, or both
    long block = 1000;                        // refine: games between rounds of splits
    double split_threshold = 0.002;           // refine: moves per game a split must save
    int max_splits = 20;                      // refine: splits a round at most
    bool best_found = false;  // refine: the best policy found over each refined r-space
    std::vector<std::string> ablate_parts;  // ablate: or only these, by name
    bool no_smallest = false;               // ablate: skip the smallest-set search
    double tolerance = 0.1;                 // ablate: of the full set's best found
    unsigned threads = 0;                   // ablate: variants side by side (0: cores)
    std::vector<int> play_on;               // scratch: boards the final policies play on
    double epsilon = 0.1;                   // scratch: the learner's exploration
    long scratch_block = 500;               // scratch: games between rounds of splits
    int scratch_max_splits = 50;            // scratch: splits a round at most
    bool front = false;  // rspace front: the front of r-space policies no defender holds
    RSpaceFrontOptions front_options;  // its own settings (database, size, threads: the above)
    std::string plot;                  // front: the SVG plot's file (none: no plot)
};
int run_rspace(const RSpaceOptions& options);
int run_rspace_diagnose(const RSpaceOptions& options);
int run_rspace_ablate(const RSpaceOptions& options);
int run_rspace_refine(const RSpaceOptions& options);
int run_rspace_scratch(const RSpaceOptions& options);
int run_rspace_front(const RSpaceOptions& options);

}  // namespace rookie
