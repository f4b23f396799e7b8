// `rookie train` and `rookie policies`. Train parses nothing itself (app/cli.cpp did), asks
// the training service (experiments/training.hpp) for the runs, draws its progress line, and
// renders the result as text or JSON.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/interrupt.hpp"
#include "app/json.hpp"
#include "experiments/analysis.hpp"
#include "experiments/policies.hpp"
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

Json to_json(const RunResult& r, const DomainSpec& spec) {
    const bool krk = spec.id == DomainId::Krk;
    Json j = {{"name", r.name},
              {"domain", spec.name},
              {"environment", r.environment.label()},
              {"flat", r.environment.flat},
              {"seed", r.seed},
              {"episodes", r.episodes},
              {"seconds", r.seconds},
              {"episodes_per_second", r.episodes_per_second},
              {"r_states", r.rstates},
              {"pairs", r.pairs},
              {krk ? "final_mean_white_moves" : "final_mean_steps", r.final_mean.value_or(0)}};
    if (krk) {
        j["exact_mean_white_moves"] = r.greedy.mean;
        j["exact_draw_probability"] = 1 - r.greedy.success;
    } else {
        j["mean_steps"] = r.greedy.mean;
        j["optimal_steps"] = value_or_null(r.greedy.optimal);
        j["success_rate"] = r.greedy.success;
        j["method"] = r.greedy.method;
    }
    return j;
}

// With several runs, the paper's figures 3, 6 and 9: per block of episodes, the mean over
// runs of the steps per episode, and the smallest and largest run.
CurveAcross curve_over_runs(const Training& t) {
    if (t.runs().size() < 2) return {};
    Experiment all;
    for (const auto& r : t.runs()) all.runs.push_back({{}, {}, to_rows(r->curve), {}});
    return across(all, CurveValue::Exploring);
}

void render_json(const Training& t, const std::vector<RunResult>& results) {
    if (results.size() == 1) return print_json(to_json(results[0], t.spec()));
    Json runs = Json::array(), curve = Json::array();
    for (const auto& r : results) runs.push_back(to_json(r, t.spec()));
    const CurveAcross c = curve_over_runs(t);
    for (std::size_t i = 0; i < c.x.size(); ++i)
        curve.push_back({{"episode", static_cast<long>(c.x[i])},
                         {"mean", c.mean[i]},
                         {"min", c.lo[i]},
                         {"max", c.hi[i]}});
    print_json(Json{{"runs", runs}, {"curve", curve}});
}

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
    const CurveAcross c = curve_over_runs(t);
    if (c.x.empty()) return;
    fmt::print(
        "\n{} per episode over the {} runs (the paper's figure {}):\n  {:>9} {:>8} {:>8} {:>8}\n",
        t.spec().unit, results.size(), t.spec().train.paper_figure, "episodes", "mean", "min",
        "max");
    for (std::size_t i = 0; i < c.x.size(); ++i)
        fmt::print("  {:>9} {:>8.3f} {:>8.3f} {:>8.3f}\n", c.x[i], c.mean[i], c.lo[i], c.hi[i]);
}

int refuse(const Refusal& r) {
    fmt::print(stderr, "rookie train: {}\n", r.message);
    switch (r.kind) {
        case Refusal::Kind::Usage:
            return code(ExitCode::Usage);
        case Refusal::Kind::Data:
            return code(ExitCode::Data);
        case Refusal::Kind::Interrupted:
            break;
    }
    return InterruptGuard::exit_code();
}

}  // namespace

int run_train(const TrainOptions& o) {
    // Bad flags are refused before the database is opened (or created).
    if (auto refused = check_training(o)) return refuse(*refused);
    const auto path = store::database_path(o.db);
    // Validate the database before the long part: a refused file fails now, untouched.
    store::Database db = store::open_for_writing(path);
    std::unique_ptr<Training> training;
    if (auto refused = prepare_training(o, db, training)) return refuse(*refused);

    // Ctrl-C (or SIGTERM) from here on: training stops at the next episode and checkpoints.
    const InterruptGuard guard;
    const bool quiet_notes = o.quiet || o.json;
    TaskContext context(path, quiet_notes);
    const auto start = Clock::now();
    try {
        training->make_task(context);
    } catch (const std::invalid_argument& e) {
        return refuse({e.what()});
    }
    // Making the KRK task tabulates every position (about a second): say how long.
    const double took = std::chrono::duration<double>(Clock::now() - start).count();
    if (!quiet_notes && took >= 0.05)
        fmt::print(stderr, "rookie train: tabulated {} ({}) in {:.1f} s\n", training->spec().title,
                   training->runs()[0]->environment.label(), took);
    if (guard.interrupted())
        return refuse(
            {"interrupted before training started; nothing changed", Refusal::Kind::Interrupted});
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
        render_json(*training, results);
    else
        render_text(*training, results);
    return code(ExitCode::Success);
}

// ---- policies ----

namespace {

Json to_json(const store::PolicyRow& r) {
    const auto env = environment_of(r);
    return {{"name", r.name},
            {"domain", r.domain},
            {"episodes", r.episodes},
            {"environment", env ? env->label() : std::string()},
            {"experiment", r.experiment},
            {"seed", r.seed},
            {"alpha", r.alpha},
            {"gamma", r.gamma},
            {"epsilon", r.epsilon},
            {"lambda", r.lambda},
            {"traces", r.traces},
            {"method", r.method},
            {"prior", r.prior.starts_with("shuffled") ? "shuffled" : r.prior},
            {"rspace_hash", r.rspace_hash},
            {"current_rspace", current_rspace(r)},
            {"updated_at", r.updated_at}};
}

void render_text(const std::vector<store::PolicyRow>& rows) {
    fmt::print("{:<28} {:<6} {:>9} {:<9} {:>6} {:<32} {}\n", "name", "domain", "episodes",
               "trained in", "seed", "settings", "updated");
    for (const auto& r : rows) {
        const auto env = environment_of(r);
        fmt::print("{:<28} {:<6} {:>9} {:<9} {:>6} {:<32} {}{}\n", r.name, r.domain, r.episodes,
                   env ? env->label() : "?", r.seed,
                   fmt::format("{} a={} g={} e={} l={}{}", r.method, r.alpha, r.gamma, r.epsilon,
                               r.lambda, r.prior.starts_with("shuffled") ? " shuffled" : ""),
                   r.updated_at, current_rspace(r) ? "" : "  (other r-space: refused)");
    }
}

}  // namespace

int run_policies(const PoliciesOptions& o) {
    const auto path = store::database_path(o.db);
    auto db = store::open_for_reading(path);
    const auto rows = db ? store::list_policies(*db) : std::vector<store::PolicyRow>{};
    if (o.json) {
        Json list = Json::array();
        for (const auto& r : rows) list.push_back(to_json(r));
        print_json(list);
    } else if (rows.empty()) {
        fmt::print("no policies in '{}'\n", path.string());
    } else {
        render_text(rows);
    }
    return code(ExitCode::Success);
}

}  // namespace rookie
