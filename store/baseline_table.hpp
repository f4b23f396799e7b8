#pragma once
// Runs of learners that live outside rookie's C++ learner, such as the Python DQN baseline
// (python/rookie/dqn.py): one row per run and its learning curve, each point the greedy
// policy's exact evaluation after a number of games (see docs/schema.md, version 7). The
// report reads them to put the baselines beside rQ-learning.

#include <optional>
#include <string>
#include <vector>

#include "store/database.hpp"

namespace rookie::store {

struct BaselinePoint {
    long long games = 0;
    double mean_white_moves = 0;  // exact, against the run's defender; NaN when it never mates
    double draw_probability = 0;  // exact, mean over the starts
    double seconds = 0;           // learning time up to this point, evaluations left out
    long long mates = 0;          // starts mated with certainty
    long long forced_draws = 0;   // starts from which the game may go on for ever
};

struct BaselineRun {
    std::string name;    // unique; a run of the same name is replaced
    std::string method;  // e.g. "dqn"
    std::string domain = "krk";
    std::string defender;  // "random" or "optimal"
    long long seed = 0;
    long long games = 0;   // games learned from
    double seconds = 0;    // learning time, evaluations left out
    std::string settings;  // JSON: network, batches, the learner's parameters
    std::string created_at;
    std::vector<BaselinePoint> curve;
};

/// Writes (or replaces) a run and its curve in one transaction.
void save_baseline(Database& db, const BaselineRun& run);
/// Every stored run with its curve, by method then name; empty for files older than version 7.
[[nodiscard]] std::vector<BaselineRun> read_baselines(Database& db);

}  // namespace rookie::store
