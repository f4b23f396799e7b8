// `rookie sweep`: a grid of methods x priors x hyper-parameters x seeds, each run an
// independent `rookie train` process writing its own database in --db-dir. `-j N` runs them
// here, N at a time; `--print-jobs` prints one command line per run instead, for GNU parallel
// or a Slurm job array (docs/learner.md). A run whose database exists is left alone (so an
// interrupted sweep continues where it stopped); `rookie report --db-dir DIR` merges them.
// The plan and the running are the sweep service's (experiments/sweep.hpp); this file renders.

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/interrupt.hpp"
#include "experiments/ladder.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

int refuse(const Refusal& r) {
    fmt::print(stderr, "rookie sweep: {}\n", r.message);
    return code(r.kind == Refusal::Kind::Data ? ExitCode::Data : ExitCode::Usage);
}

// The databases left as they are: what each holds instead of the finished run.
void render_unfinished(const SweepPlan& plan, const SweepSurvey& survey) {
    for (const auto& [job, done] : survey.unfinished)
        fmt::print(
            stderr, "rookie sweep: {} {}: left as it is (remove it to run it again)\n",
            job->db.string(),
            done ? fmt::format("holds an unfinished run ({} of {} episodes)", *done, plan.episodes)
                 : fmt::format("does not hold the run '{}'", job->name));
}

// One line per run that ended (with --quiet, only for those that did not succeed).
void render_finished(const FinishedJob& f, bool quiet) {
    const int code = f.status.code;
    if (quiet && code == 0) return;
    fmt::print(stderr, "rookie sweep: [{}/{}] {} {} ({:.1f} s){}\n", f.finished, f.total,
               f.job->name,
               code == 0   ? "done"
               : f.stopped ? "stopped"
                           : "FAILED",
               f.seconds, code == 0 ? "" : fmt::format("; see {}", f.job->log.string()));
}

// The ablation ladder, in-process into DIR/ladder.db, one line per run done.
int run_ladder_sweep(const SweepOptions& o) {
    const LadderRequest r{.seeds = o.seeds,
                          .games = o.episodes.value_or(100'000),
                          .db = std::filesystem::path(o.db_dir) / "ladder.db",
                          .tablebase_db = store::database_path(std::nullopt),
                          .jobs = o.jobs,
                          .quiet = o.quiet,
                          .rungs = o.rungs};
    const InterruptGuard guard;
    LadderSummary s;
    if (auto refused = run_ladder(
            r, [] { return InterruptGuard::interrupted(); },
            [&o](const LadderRunDone& d) {
                if (!o.quiet)
                    fmt::print(stderr,
                               "rookie sweep: [{}/{}] {} done ({:.1f} s): {} moves, draws {:.4f}\n",
                               d.finished, d.total, d.name, d.seconds,
                               d.last_mean ? fmt::format("{:.3f}", *d.last_mean) : "no mate",
                               d.last_draw);
            },
            s))
        return refuse(*refused);
    if (guard.interrupted()) {
        fmt::print(stderr,
                   "rookie sweep: interrupted; {} ladder runs stored, the same command runs the "
                   "rest\n",
                   s.trained + s.skipped);
        return guard.exit_code();
    }
    fmt::print("{} ladder runs: {} trained, {} already done; stored in {}\n", s.runs, s.trained,
               s.skipped, r.db.string());
    return code(ExitCode::Success);
}

}  // namespace

int run_sweep(const SweepOptions& o) {
    if (o.ladder) return run_ladder_sweep(o);
    SweepPlan plan;
    if (auto refused = plan_sweep(o, plan)) return refuse(*refused);
    if (o.print_jobs) {
        for (const SweepJob& j : plan.jobs) fmt::print("{}\n", shell_command(j));
        return code(ExitCode::Success);
    }
    SweepSurvey survey;
    if (auto refused = survey_sweep(plan, survey)) return refuse(*refused);
    render_unfinished(plan, survey);

    const InterruptGuard guard;
    const int failed = run_sweep_jobs(
        plan, survey.todo, [] { return InterruptGuard::interrupted(); },
        [&o](const FinishedJob& f) { render_finished(f, o.quiet); });
    if (guard.interrupted()) {
        fmt::print(stderr,
                   "rookie sweep: interrupted; the runs stopped with a checkpoint in "
                   "their databases (rookie train --resume --db FILE finishes one)\n");
        return guard.exit_code();
    }
    fmt::print(
        "{} runs: {} trained, {} already done, {} left unfinished, {} failed; databases in "
        "{}\n",
        plan.jobs.size(), survey.todo.size() - std::size_t(failed), survey.finished,
        survey.unfinished.size(), failed, o.db_dir);
    return code(failed || !survey.unfinished.empty() ? ExitCode::Failure : ExitCode::Success);
}

}  // namespace rookie
