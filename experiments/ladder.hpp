#pragma once
// The ablation ladder (`rookie sweep --ladder`): what each ingredient of the relational
// abstraction buys, like for like. One learner, the model-based one of
// learner/model_learning.hpp, with the same settings, games and seeds on every rung:
//
//   positions x moves       no abstraction: flat tabular learning (domains/krk/ladder.hpp)
//   positions x r-actions   the actions abstracted, the states not
//   r-states x r-actions    the paper's r-space
//
// each with the hand-made order (ties and unvisited states to the hand-made strategy's first
// applicable r-action) and with a shuffled one (positions x moves has neither: its ties go to
// the move generator's order), each greedy policy evaluated exactly over all 175,168 starts
// against the random king at every checkpoint (1,000, 2,000, 5,000, 10,000, ... games), bare and
// under the progress shield (over moves: domains/krk/ladder.hpp's shielded_move_policy).
//
// After each game the learner sweeps the states that game visited, last first, on every rung
// (a full sweep per game over 175,168 positions would cost minutes per thousand games); one more
// row, "r-states x r-actions, full sweeps", is rookie's default learner, identical to
// `rookie train --seed S` on 8x8 against the random king.
//
// Each (rung, order, seed) is one run, stored when it is done as two baseline runs (bare and
// shielded; store/baseline_table.hpp) in one database; a run already stored with at least the
// games asked for is skipped, so an interrupted ladder continues where it stopped (the run in
// progress is learned again), and a run with more games replaces one with fewer. A run's
// learning seconds are its thread's CPU time, the exact evaluations left out and the model's
// publication (value iteration to convergence) at every checkpoint counted in.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/refusal.hpp"

namespace rookie {

struct LadderRequest {
    std::string seeds;                   // A-B or A,B,C (sweep --ladder passes its --seeds)
    long games = 100'000;                // the last checkpoint
    std::filesystem::path db;            // where the runs are stored (created when missing)
    std::filesystem::path tablebase_db;  // the tablebase's database (built in memory if absent)
    int jobs = 1;                        // runs at a time, each on a thread of its own
    bool quiet = false;
    std::vector<std::string> rungs;  // the rungs' keys to run (empty: every rung)
};

/// The rungs, each with its orders, in the table's order.
struct LadderRung {
    std::string key;    // "position-moves", "position-ractions", "rstate-ractions", "rstate-full"
    std::string title;  // "positions x moves", ...
    std::vector<std::string> orders;  // "none" (the move generator's), "handmade", "shuffled"
};
[[nodiscard]] const std::vector<LadderRung>& ladder_rungs();
/// Their keys, in order.
[[nodiscard]] std::vector<std::string> ladder_rung_keys();

/// The stored method of a run: "ladder/<rung>/<order>/<bare|shield>".
[[nodiscard]] std::string ladder_method(const LadderRung& rung, const std::string& order,
                                        bool shielded);

/// The checkpoints up to `games`: 1, 2 and 5 times the powers of ten from 1,000, and `games`.
[[nodiscard]] std::vector<long> ladder_checkpoints(long games);

struct LadderRunDone {
    std::string name;  // "ladder-<rung>-<order>-s<seed>"
    double seconds = 0;
    std::optional<double> last_mean;  // bare, at the last checkpoint (nullopt: it mates nowhere)
    double last_draw = 0;
    std::size_t finished = 0, total = 0;
};

struct LadderSummary {
    std::size_t runs = 0, trained = 0, skipped = 0;
    bool stopped = false;
};

/// Runs the ladder: refused for bad seeds, an unknown rung or games below 1,000; throws
/// StoreError when the
/// database cannot be written. `on_done` is called after each run is stored, under a lock, on
/// the thread that ran it.
[[nodiscard]] std::optional<Refusal> run_ladder(
    const LadderRequest& r, const std::function<bool()>& should_stop,
    const std::function<void(const LadderRunDone&)>& on_done, LadderSummary& out);

}  // namespace rookie
