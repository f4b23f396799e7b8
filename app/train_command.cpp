// `rookie train`. It parses nothing itself (app/cli.cpp did), asks the training service
// (experiments/training.hpp) for the runs, draws its progress line, and renders the result as
// text or JSON (experiments/training_json.hpp).

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/interrupt.hpp"
#include "app/json.hpp"
#include "app/refuse.hpp"
#include "experiments/training_json.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

std::string bar(double fraction, int width) {
    const int filled = std::clamp(static_cast<int>(fraction * width + 0.5), 0, width);
    return std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.');
}

// The progress line: redrawn in place on a terminal, else one line every 5 s.
class Monitor {
  public:
    Monitor(const TrainOptions& o, const Training& t)
        : on_(!o.no_progress && !o.json && !o.quiet), tty_(isatty(STDERR_FILENO) != 0), t_(t) {}
    ~Monitor() {
        if (on_ && tty_ && drawn_) fmt::print(stderr, "\n");
    }
    Monitor(const Monitor&) = delete;
    Monitor& operator=(const Monitor&) = delete;

    void operator()(const TrainingProgress& p) {
        if (!on_) return;
        const double rate = p.seconds > 0 ? double(p.done) / p.seconds : 0;
        const std::string line = fmt::format(
            "{} {}/{} episodes  {:.0f}/s  mean {} (last {}) {:.2f}  r-states {}  ETA {:.0f} s",
            bar(p.target ? double(p.done) / double(p.target) : 1.0, 24), p.done + p.first,
            p.target + p.first, rate, t_.spec().unit, t_.curve_every(), p.recent_mean, p.rstates,
            rate > 0 ? double(p.target - p.done) / rate : 0);
        if (tty_) {
            fmt::print(stderr, "\r{}\x1b[K", line);
            drawn_ = true;
        } else if (std::chrono::duration<double>(Clock::now() - last_).count() >= 5) {
            fmt::print(stderr, "{}\n", line);
            last_ = Clock::now();
        }
    }

  private:
    bool on_, tty_, drawn_ = false;
    const Training& t_;
    Clock::time_point last_ = Clock::now();
};

void render_run(const Training& t, const RunResult& r) {
    const std::string_view unit = t.spec().unit;
    fmt::print("{}: {} episodes in {:.2f} s ({:.0f} episodes/s), {} {}, {} pairs\n", r.name,
               r.episodes, r.seconds, r.episodes_per_second, r.rstates,
               r.environment.flat ? "states" : "r-states", r.pairs);
    if (!r.final_mean)
        fmt::print("  {} per episode: no curve point yet (one every {} episodes)\n", unit,
                   t.curve_every());
    else
        fmt::print("  {} per episode, last {} episodes (exploring): {:.3f}\n", unit,
                   t.curve_every(), *r.final_mean);
    if (t.spec().id == DomainId::Krk)
        fmt::print("  exact against the random king: {:.4f} white moves, draw probability {:.6f}\n",
                   r.greedy.mean, 1 - r.greedy.success);
    else
        fmt::print(
            "  greedy policy ({} over {} {}): {:.4f} steps, optimum {:.4f}, success {:.4f}\n",
            r.greedy.method, r.greedy.starts, r.greedy.method == "exact" ? "starts" : "episodes",
            r.greedy.mean, r.greedy.optimal.value_or(0), r.greedy.success);
}

void render_text(const Training& t, const std::vector<RunResult>& results) {
    for (const auto& r : results) render_run(t, r);
    const CurveAcross c = t.curve_across();
    if (c.x.empty()) return;
    fmt::print(
        "\n{} per episode over the {} runs (the paper's figure {}):\n  {:>9} {:>8} {:>8} {:>8}\n",
        t.spec().unit, results.size(), t.spec().train.paper_figure, "episodes", "mean", "min",
        "max");
    for (std::size_t i = 0; i < c.x.size(); ++i)
        fmt::print("  {:>9} {:>8.3f} {:>8.3f} {:>8.3f}\n", c.x[i], c.mean[i], c.lo[i], c.hi[i]);
}

}  // namespace

int run_train(const TrainOptions& o) {
    // Bad flags are refused before the database is opened (or created).
    if (auto refused = check_training(o)) return refuse("train", *refused);
    const auto path = store::database_path(o.db);
    // Validate the database before the long part: a refused file fails now, untouched.
    store::Database db = store::open_for_writing(path);
    std::unique_ptr<Training> training;
    if (auto refused = prepare_training(o, db, training)) return refuse("train", *refused);

    // Ctrl-C (or SIGTERM) from here on: training stops at the next episode and checkpoints.
    const InterruptGuard guard;
    const bool quiet_notes = o.quiet || o.json;
    TaskContext context(path, quiet_notes);
    const auto start = Clock::now();
    try {
        training->make_task(context);
    } catch (const std::invalid_argument& e) {
        return refuse("train", {e.what()});
    }
    // Making the KRK task tabulates every position (about a second): say how long.
    const double took = std::chrono::duration<double>(Clock::now() - start).count();
    if (!quiet_notes && took >= 0.05)
        fmt::print(stderr, "rookie train: tabulated {} ({}) in {:.1f} s\n", training->spec().title,
                   training->runs()[0]->environment.label(), took);
    if (guard.interrupted())
        return refuse("train", {"interrupted before training started; nothing changed",
                                Refusal::Kind::Interrupted});
    {
        Monitor monitor(o, *training);
        training->run([] { return InterruptGuard::interrupted(); }, std::ref(monitor));
    }
    if (guard.interrupted()) {
        for (const auto& r : training->runs())
            fmt::print(stderr,
                       "rookie train: interrupted; '{}' checkpointed at {} episodes (--resume "
                       "continues)\n",
                       r->who.name, r->done.load());
        return guard.exit_code();
    }
    const auto results = training->results();
    if (o.json)
        print_json(training_json(*training, results));
    else
        render_text(*training, results);
    return code(ExitCode::Success);
}

}  // namespace rookie
