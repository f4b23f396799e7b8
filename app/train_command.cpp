// `rookie train` and `rookie policies`. Train: resolve the domain and environment through the
// registry, prepare each run (new or resumed from its checkpoint), learn on one thread per
// run with a progress monitor here, checkpoint to the database, and render the result as
// text or JSON.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "experiments/analysis.hpp"
#include "experiments/policies.hpp"
#include "learner/train.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> interrupted{false};
extern "C" void on_sigint(int) {
    interrupted = true;
}

// A refusal before anything was written: the message and the exit code.
struct Refusal {
    std::string message;
    ExitCode exit = ExitCode::Usage;
};

// One training run's state, shared with the progress monitor.
struct Run {
    PolicyIdentity who;
    Environment environment;  // a resumed run keeps the stored one
    learn::LearnerSettings settings;
    learn::QTable q;
    learn::Rng rng;
    long first = 0;  // episodes already trained (resume)
    std::atomic<long> done{0};
    std::atomic<double> recent_mean{0};
    std::atomic<std::size_t> rstates{0};
    std::vector<learn::CurvePoint> curve;
    std::vector<store::CurveRow> unsaved_curve;
    double seconds = 0;
    // Learning time, the exact evaluations at checkpoints left out: before this session (a
    // resumed run's stored figure), and this session's start and evaluations.
    double earlier_learning_seconds = 0;
    std::chrono::steady_clock::time_point started;
    double assess_seconds = 0;
};

// What `train` resolved from its options: the domain, where to learn, how long.
struct Plan {
    const DomainSpec* spec = nullptr;
    Environment environment;
    long episodes = 0, curve_every = 0;
};

learn::LearnerSettings settings_from(const TrainOptions& o, const DomainSpec& spec, bool flat,
                                     std::uint64_t seed) {
    learn::LearnerSettings s;
    s.alpha = o.alpha;
    s.alpha_min = o.alpha_min;
    s.schedule = !o.schedule               ? spec.train.schedule
                 : *o.schedule == "visits" ? learn::AlphaSchedule::Visits
                                           : learn::AlphaSchedule::Constant;
    s.gamma = o.gamma.value_or(spec.train.gamma);
    // The flat baseline is ordinary one-step Q-learning unless a method is asked for.
    s.method = o.method     ? *learn::parse_method(*o.method)
               : o.one_step ? learn::Method::OneStep
               : flat       ? learn::Method::OneStep
                            : spec.train.method;
    s.epsilon = o.epsilon.value_or(s.method == learn::Method::Model ? learn::ModelEpsilon : 0.1);
    s.lambda = o.lambda;
    s.q0 = o.q0;
    if (o.prior == "shuffled") s.order = shuffled_order(learn::MaxActions, seed);
    return s;
}

// The domain and environment, with the options of one domain given to another refused.
std::optional<Refusal> make_plan(const TrainOptions& o, Plan& plan) {
    plan.spec = find_domain(o.domain);
    if (!plan.spec) return Refusal{fmt::format("unknown domain '{}'", o.domain)};
    const DomainSpec& spec = *plan.spec;
    if (auto misplaced = misplaced_option(spec, o.given)) return Refusal{*misplaced};
    if (o.one_step && o.method && *o.method != "q")
        return Refusal{
            fmt::format("--one-step is --method q; it contradicts --method {}", *o.method)};
    if (o.environment.flat && !spec.flat_baseline)
        return Refusal{
            fmt::format("--baseline flat is for the grid and taxi domains, not {}", spec.name)};
    const auto env = spec.parse_environment(o.environment);
    if (!env) return Refusal{env.error()};
    plan.environment = *env;
    plan.episodes = o.episodes.value_or(spec.train.episodes);
    plan.curve_every = o.curve_every.value_or(spec.train.curve_every);
    return std::nullopt;
}

// A stored run to continue: refused when it learned elsewhere or over another r-space.
std::optional<Refusal> resume_run(const TrainOptions& o, const Plan& plan,
                                  const store::StoredPolicy& stored, Run& run) {
    const auto env = environment_of(stored.info);
    if (!env) return Refusal{env.error(), ExitCode::Data};
    if (env->domain != plan.environment.domain)
        return Refusal{fmt::format("policy '{}' is a {} policy, not {}", run.who.name,
                                   stored.info.domain, plan.spec->name)};
    // A resumed run keeps where it learned; asking for another place is a mistake.
    if (!o.given.empty() && !(*env == plan.environment))
        return Refusal{fmt::format(
            "policy '{}' learned in {}{}; --resume keeps that (drop the option or train another "
            "--name)",
            run.who.name, env->label(), env->flat ? " (flat)" : "")};
    const std::string hash = current_rspace_hash(stored.info);
    if (!current_rspace(stored.info))
        return Refusal{fmt::format("policy '{}' was learned over another r-space (version {}, "
                                   "this rookie's is {})",
                                   run.who.name, stored.info.rspace_hash, hash),
                       ExitCode::Data};
    if (!restore_rng(stored.info.rng_state, run.rng))
        return Refusal{
            fmt::format("policy '{}' has no generator state to resume from", run.who.name),
            ExitCode::Data};
    if (!o.experiment.empty() && o.experiment != stored.info.experiment)
        return Refusal{fmt::format("policy '{}' belongs to experiment '{}'; --resume keeps that",
                                   run.who.name, stored.info.experiment)};
    run.environment = *env;
    run.who.seed = stored.info.seed;
    run.who.experiment = stored.info.experiment;
    run.settings = settings_of(stored.info);
    if (run.settings.method == learn::Method::Model)
        return Refusal{
            fmt::format("policy '{}' learned with --method model, whose model is not "
                        "stored: train a new policy with more --episodes",
                        run.who.name)};
    run.q = from_policy(stored);
    run.first = stored.info.episodes;
    run.earlier_learning_seconds = stored.info.learning_seconds;
    for (const auto& c : stored.curve) run.curve.push_back(to_point(c));
    return std::nullopt;
}

// Every run, new or resumed; nothing is written yet.
std::optional<Refusal> prepare_runs(const TrainOptions& o, const Plan& plan, store::Database& db,
                                    std::vector<std::unique_ptr<Run>>& runs) {
    const std::string base =
        !o.name.empty() ? o.name : default_policy_name(plan.environment, o.seed);
    for (int i = 0; i < o.runs; ++i) {
        auto run = std::make_unique<Run>();
        run->who.name = o.runs == 1 ? base : fmt::format("{}-{}", base, i + 1);
        run->who.seed = o.seed + static_cast<std::uint64_t>(i);
        run->who.experiment = !o.experiment.empty() ? o.experiment
                              : o.runs > 1          ? base
                                                    : default_experiment(base);
        const auto existing = store::load_policy(db, run->who.name, std::string(plan.spec->name));
        if (existing && !o.resume)
            return Refusal{
                fmt::format("policy '{}' exists; use --resume to continue it or another --name",
                            run->who.name)};
        if (!existing && o.resume)
            return Refusal{fmt::format("no policy '{}' to resume", run->who.name)};
        if (existing) {
            if (auto refused = resume_run(o, plan, *existing, *run)) return refused;
        } else {
            run->environment = plan.environment;
            run->settings = settings_from(o, *plan.spec, plan.environment.flat, run->who.seed);
            run->q = learn::QTable(run->settings.q0, learn::ActionOrder(run->settings.order));
            run->rng.seed(run->who.seed);
        }
        run->done = run->first;
        // One task trains every run: resumed runs must have learned in one place.
        if (!runs.empty() && !(run->environment == runs[0]->environment))
            return Refusal{
                fmt::format("policies '{}' and '{}' learned in different places; "
                            "resume them one at a time",
                            runs[0]->who.name, run->who.name)};
        runs.push_back(std::move(run));
    }
    return std::nullopt;
}

std::string bar(double fraction, int width) {
    const int filled = std::clamp(static_cast<int>(fraction * width + 0.5), 0, width);
    return std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.');
}

// The runs learning on their threads, the checkpoints they write, and the monitor's line.
class Trainer {
  public:
    Trainer(const TrainOptions& o, const Plan& plan, const Task& task, store::Database& db)
        : o_(o), plan_(plan), task_(task), db_(db) {}

    void run_all(std::vector<std::unique_ptr<Run>>& runs) {
        std::vector<std::thread> threads;
        for (auto& r : runs) threads.emplace_back([this, &r] { guarded(*r); });
        monitor(runs);
        for (auto& t : threads) t.join();
        if (failure_) std::rethrow_exception(failure_);
    }

  private:
    void checkpoint(Run& r) {
        const std::lock_guard lock(db_mutex_);
        PolicyIdentity who = r.who;
        who.episodes = r.done.load();
        store::PolicyRow row =
            policy_row(who, r.environment, task_.rspace(), task_.rspace_hash(), r.settings);
        row.rng_state = rng_state(r.rng);
        row.learning_seconds = r.earlier_learning_seconds +
                               std::chrono::duration<double>(Clock::now() - r.started).count() -
                               r.assess_seconds;
        store::save_policy(db_, row, to_rows(r.q), r.unsaved_curve);
        r.unsaved_curve.clear();
    }

    void train(Run& r) {
        learn::TrainHooks hooks;
        hooks.curve_every = plan_.curve_every;
        // The greedy policy's evaluation: at every curve point where it is cheap, else at
        // checkpoints (a KRK evaluation costs about a second).
        hooks.assess_every = task_.cheap_assessment() ? plan_.curve_every : o_.checkpoint_every;
        hooks.assess = [&](learn::CurvePoint& c) {
            const auto begun = Clock::now();
            const Assessment a = task_.assess(r.q);
            r.assess_seconds += std::chrono::duration<double>(Clock::now() - begun).count();
            c.greedy_mean = a.mean;
            c.greedy_success = a.success;
        };
        hooks.on_curve = [&](const learn::CurvePoint& c) {
            r.curve.push_back(c);
            r.unsaved_curve.push_back(to_row(c));
            r.recent_mean = c.mean_steps;
        };
        hooks.on_episode = [&](long done, const learn::EpisodeResult&) {
            r.done = done;
            r.rstates = r.q.rstates();
        };
        hooks.checkpoint_every = o_.checkpoint_every;
        hooks.on_checkpoint = [&](long) { checkpoint(r); };
        hooks.should_stop = [&] { return interrupted.load() || stop_all_.load(); };
        const auto start = Clock::now();
        r.started = start;
        const auto result = task_.train(r.q, r.settings, r.rng, r.first, plan_.episodes, hooks);
        r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
        r.done = result.episodes_done;
        checkpoint(r);
    }

    // A failure in a run (a database error at a checkpoint, say) stops every run; run_all
    // rethrows it after the join.
    void guarded(Run& r) {
        try {
            train(r);
        } catch (...) {
            const std::lock_guard lock(failure_mutex_);
            if (!failure_) failure_ = std::current_exception();
            stop_all_ = true;
        }
    }

    void monitor(const std::vector<std::unique_ptr<Run>>& runs) {
        const bool tty = isatty(STDERR_FILENO) != 0;
        const bool progress = !o_.no_progress && !o_.json && !o_.quiet;
        const auto started = Clock::now();
        auto last_line = started;
        long total_target = 0, total_first = 0;
        for (const auto& r : runs) {
            total_target += std::max(0L, plan_.episodes - r->first);
            total_first += r->first;
        }
        for (bool running = true; running;) {
            running = false;
            long done = 0;
            for (const auto& r : runs) {
                done += r->done.load() - r->first;
                running |= r->done.load() < plan_.episodes && !interrupted && !stop_all_;
            }
            if (progress) {
                const double secs = std::chrono::duration<double>(Clock::now() - started).count();
                const double rate = secs > 0 ? double(done) / secs : 0;
                const std::string line = fmt::format(
                    "{} {}/{} episodes  {:.0f}/s  mean {} (last {}) {:.2f}  r-states {}  ETA "
                    "{:.0f} s",
                    bar(total_target ? double(done) / double(total_target) : 1.0, 24),
                    done + total_first, total_target + total_first, rate, plan_.spec->unit,
                    plan_.curve_every, runs[0]->recent_mean.load(), runs[0]->rstates.load(),
                    rate > 0 ? double(total_target - done) / rate : 0);
                if (tty) {
                    fmt::print(stderr, "\r{}\x1b[K", line);
                } else if (std::chrono::duration<double>(Clock::now() - last_line).count() >= 5) {
                    fmt::print(stderr, "{}\n", line);
                    last_line = Clock::now();
                }
            }
            if (running) std::this_thread::sleep_for(std::chrono::milliseconds(200));
        }
        if (progress && tty) fmt::print(stderr, "\n");
    }

    const TrainOptions& o_;
    const Plan& plan_;
    const Task& task_;
    store::Database& db_;
    std::mutex db_mutex_, failure_mutex_;
    std::exception_ptr failure_;
    std::atomic<bool> stop_all_{false};
};

// ---- the result, rendered as text or JSON ----

struct RunResult {
    std::string name;
    Environment environment;
    std::uint64_t seed = 0;
    long episodes = 0;
    double seconds = 0, episodes_per_second = 0;
    std::size_t rstates = 0, pairs = 0;
    std::optional<double> final_mean;  // the last curve point's steps (exploring)
    Assessment greedy;
};

struct TrainResult {
    const DomainSpec* spec = nullptr;
    long curve_every = 0;
    std::vector<RunResult> runs;
    CurveAcross curve;  // with several runs: the paper's learning-curve figure
};

TrainResult result_of(const Plan& plan, const Task& task,
                      const std::vector<std::unique_ptr<Run>>& runs) {
    TrainResult out{plan.spec, plan.curve_every, {}, {}};
    Experiment all;
    for (const auto& r : runs) {
        const long trained = r->done.load() - r->first;
        out.runs.push_back(
            {r->who.name, r->environment, r->who.seed, r->done.load(), r->seconds,
             r->seconds > 0 ? double(trained) / r->seconds : 0, r->q.rstates(), r->q.pairs(),
             r->curve.empty() ? std::nullopt : std::optional(r->curve.back().mean_steps),
             task.assess(r->q)});
        all.runs.push_back({{}, {}, to_rows(r->curve)});
    }
    if (runs.size() > 1) out.curve = across(all, CurveValue::Exploring);
    return out;
}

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

void render_json(const TrainResult& t) {
    if (t.runs.size() == 1) return print_json(to_json(t.runs[0], *t.spec));
    Json runs = Json::array(), curve = Json::array();
    for (const auto& r : t.runs) runs.push_back(to_json(r, *t.spec));
    for (std::size_t i = 0; i < t.curve.x.size(); ++i)
        curve.push_back({{"episode", static_cast<long>(t.curve.x[i])},
                         {"mean", t.curve.mean[i]},
                         {"min", t.curve.lo[i]},
                         {"max", t.curve.hi[i]}});
    print_json(Json{{"runs", runs}, {"curve", curve}});
}

void render_text(const TrainResult& t) {
    const std::string_view unit = t.spec->unit;
    for (const auto& r : t.runs) {
        fmt::print("{}: {} episodes in {:.2f} s ({:.0f} episodes/s), {} {}, {} pairs\n", r.name,
                   r.episodes, r.seconds, r.episodes_per_second, r.rstates,
                   r.environment.flat ? "states" : "r-states", r.pairs);
        if (!r.final_mean)
            fmt::print("  {} per episode: no curve point yet (one every {} episodes)\n", unit,
                       t.curve_every);
        else
            fmt::print("  {} per episode, last {} episodes (exploring): {:.3f}\n", unit,
                       t.curve_every, *r.final_mean);
        if (t.spec->id == DomainId::Krk)
            fmt::print(
                "  exact against the random king: {:.4f} white moves, draw probability "
                "{:.6f}\n",
                r.greedy.mean, 1 - r.greedy.success);
        else
            fmt::print(
                "  greedy policy ({} over {} {}): {:.4f} steps, optimum {:.4f}, success "
                "{:.4f}\n",
                r.greedy.method, r.greedy.starts,
                r.greedy.method == "exact" ? "starts" : "episodes", r.greedy.mean,
                r.greedy.optimal.value_or(0), r.greedy.success);
    }
    // With several runs, the paper's figures 3, 6 and 9: per block of episodes, the mean over
    // runs of the steps per episode, and the smallest and largest run.
    if (t.curve.x.empty()) return;
    fmt::print(
        "\n{} per episode over the {} runs (the paper's figure {}):\n  {:>9} {:>8} {:>8} "
        "{:>8}\n",
        unit, t.runs.size(), t.spec->train.paper_figure, "episodes", "mean", "min", "max");
    for (std::size_t i = 0; i < t.curve.x.size(); ++i)
        fmt::print("  {:>9} {:>8.3f} {:>8.3f} {:>8.3f}\n", t.curve.x[i], t.curve.mean[i],
                   t.curve.lo[i], t.curve.hi[i]);
}

int refuse(const Refusal& r) {
    fmt::print(stderr, "rookie train: {}\n", r.message);
    return code(r.exit);
}

}  // namespace

int run_train(const TrainOptions& o) {
    Plan plan;
    if (auto refused = make_plan(o, plan)) return refuse(*refused);
    const auto path = store::database_path(o.db);
    // Validate the database before the long part: a refused file fails now, untouched.
    store::Database db = store::open_for_writing(path);
    std::vector<std::unique_ptr<Run>> runs;
    if (auto refused = prepare_runs(o, plan, db, runs)) return refuse(*refused);

    // Ctrl-C from here on: training stops at the next episode and checkpoints.
    interrupted = false;
    const auto previous = std::signal(SIGINT, on_sigint);
    const bool quiet_notes = o.quiet || o.json;
    TaskContext context(path, quiet_notes);
    std::unique_ptr<Task> task;
    try {
        const auto start = Clock::now();
        task = plan.spec->make_task(runs[0]->environment, context);
        // Making the KRK task tabulates every position (about a second): say how long.
        if (!quiet_notes && std::chrono::duration<double>(Clock::now() - start).count() >= 0.05)
            fmt::print(stderr, "rookie train: tabulated {} ({}) in {:.1f} s\n", plan.spec->title,
                       runs[0]->environment.label(),
                       std::chrono::duration<double>(Clock::now() - start).count());
    } catch (const std::invalid_argument& e) {
        std::signal(SIGINT, previous);
        return refuse({e.what()});
    }
    if (interrupted) {
        std::signal(SIGINT, previous);
        return refuse(
            {"interrupted before training started; nothing changed", ExitCode::Interrupted});
    }
    Trainer trainer(o, plan, *task, db);
    try {
        trainer.run_all(runs);
    } catch (...) {
        std::signal(SIGINT, previous);
        throw;
    }
    std::signal(SIGINT, previous);
    if (interrupted) {
        for (const auto& r : runs)
            fmt::print(stderr,
                       "rookie train: interrupted; '{}' checkpointed at {} episodes (--resume "
                       "continues)\n",
                       r->who.name, r->done.load());
        return code(ExitCode::Interrupted);
    }
    const TrainResult result = result_of(plan, *task, runs);
    if (o.json)
        render_json(result);
    else
        render_text(result);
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
