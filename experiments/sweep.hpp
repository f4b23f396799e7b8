#pragma once
// The sweep service: a grid of training runs (methods x priors x hyper-parameters x seeds),
// each an independent `rookie train` process writing its own database in a directory, so that
// the runs can go anywhere (here N at a time, GNU parallel, a Slurm job array) and
// `rookie report --db-dir DIR` merges them. `rookie sweep` parses, calls, and renders:
//
//   SweepPlan plan;
//   plan_sweep(request, plan);                  // the jobs, or a refusal; nothing touched
//   SweepSurvey s;
//   survey_sweep(plan, s);                      // creates the directory; what is there already
//   run_sweep_jobs(plan, s.todo, stop, done);   // the rest as child processes, `jobs` at a time
//
// A database that is there is never touched: a finished run is skipped, anything else (an
// interrupted run, another file) is left for the user to remove. Stopped, the service starts no
// more runs; the children got the signal too (base/child_process.hpp's signal_children), and
// checkpoint before they exit, so their databases are kept for `rookie train --resume`.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "base/child_process.hpp"
#include "experiments/refusal.hpp"
#include "experiments/registry.hpp"
#include "experiments/training.hpp"

namespace rookie {

/// What a caller asks of the sweep: `rookie sweep`'s options, less how it shows the runs.
struct SweepRequest {
    std::string domain = "krk";
    std::vector<std::string> methods;  // default: the domain's
    std::vector<std::string> priors{"handmade"};
    std::vector<std::string> params;       // NAME=V1,V2,... (a train option's values)
    std::string seeds = "1-3";             // A-B or A,B,C
    std::optional<long> episodes;          // default: the domain's
    std::optional<long> checkpoint_every;  // default: train's
    std::optional<long> curve_every;       // default: train's
    std::optional<std::string> defender, size, variant, baseline;  // passed to every run
    std::string db_dir = "runs";
    int jobs = 1;  // runs at a time
};

/// One run of the grid: the `rookie train` command line that makes it, and its files.
struct SweepJob {
    std::string name, experiment;
    std::vector<std::string> argv;
    std::filesystem::path db, log;
};

/// Every run of the grid, in order: method, prior, each parameter's values, seed.
struct SweepPlan {
    const DomainSpec* spec = nullptr;
    std::vector<SweepJob> jobs;
    long episodes = 0;  // each run's, for telling a finished database from an unfinished one
    std::filesystem::path db_dir;
    int parallel = 1;
};

/// The plan `r` asks for, into `out`; refused (Usage) for an unknown domain, bad seeds, a bad
/// --param, or an environment option the domain does not take. Nothing is touched.
[[nodiscard]] std::optional<Refusal> plan_sweep(const SweepRequest& r, SweepPlan& out);

/// A job's command line for a shell (each argument quoted where it needs it).
[[nodiscard]] std::string shell_command(const SweepJob& job);

/// A job whose database is there but does not hold the finished run.
struct UnfinishedJob {
    const SweepJob* job;
    std::optional<long> episodes;  // the run's episodes, or nullopt: the file holds no such run
};

/// What the directory holds before the sweep runs; it points into the plan's jobs, so the plan
/// must outlive it.
struct SweepSurvey {
    std::vector<const SweepJob*> todo;  // no database yet
    std::size_t finished = 0;           // a database with the run done: skipped
    std::vector<UnfinishedJob> unfinished;
};

/// Creates the plan's directory (refused, Data, when it cannot) and sorts the jobs by what is
/// there, into `out`.
[[nodiscard]] std::optional<Refusal> survey_sweep(const SweepPlan& plan, SweepSurvey& out);

/// A run that ended, for a progress line.
struct FinishedJob {
    const SweepJob* job;
    std::size_t finished, total;  // it is the finished-th of total
    ExitStatus status;
    bool stopped;  // ended by the sweep's stop (its checkpoint kept), not failed
    double seconds;
};

/// Runs `todo` as child processes, plan.parallel at a time, each one's output in its log,
/// until done or `should_stop` (polled every 50 ms) says so; calls `on_finished` as each one
/// ends. A failed run's database is removed, so that no half-written file is taken for a
/// result. Returns the number that failed.
int run_sweep_jobs(const SweepPlan& plan, const std::vector<const SweepJob*>& todo,
                   const std::function<bool()>& should_stop,
                   const std::function<void(const FinishedJob&)>& on_finished);

}  // namespace rookie
