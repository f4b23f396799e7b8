#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/policy_source.hpp"
#include "app/small_domains.hpp"
#include "app/tablebase_source.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "learner/train.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> interrupted{false};
extern "C" void on_sigint(int) {
    interrupted = true;
}

std::string rng_text(const learn::Rng& rng) {
    std::ostringstream s;
    s << rng;
    return s.str();
}

// What a run learns: the domain, the environment it learns in (KRK's defender, the grid's
// size, the taxi's variant) and whether over the flat view.
struct Target {
    std::string domain, environment;
    bool flat = false;
};

// A run's last words: lines for the console and fields for its JSON object.
struct RunReport {
    std::string text, json;
};

// The domain-specific half of `train`: the r-space, one run's learning, the greedy policy's
// evaluation at curve points and at the end. `train` and `assess` run on the runs' threads.
class Trainer {
  public:
    virtual ~Trainer() = default;
    [[nodiscard]] virtual std::string rspace(const Target& t) const = 0;
    [[nodiscard]] virtual std::string rspace_hash(const Target& t) const = 0;
    [[nodiscard]] virtual const char* unit() const = 0;  // what a step is called
    virtual void prepare(const std::filesystem::path&, bool) {}
    virtual learn::TrainResult train(const Target& t, learn::QTable& q,
                                     const learn::LearnerSettings& set, learn::Rng& rng, long first,
                                     long last, const learn::TrainHooks& hooks) = 0;
    virtual void assess(const Target& t, const learn::QTable& q, learn::CurvePoint& c) = 0;
    virtual RunReport report(const Target& t, const learn::QTable& q) = 0;
};

class KrkTrainer final : public Trainer {
  public:
    std::string rspace(const Target&) const override { return krk::rspace_names(); }
    std::string rspace_hash(const Target&) const override { return krk::rspace_hash(); }
    const char* unit() const override { return "white moves"; }
    void prepare(const std::filesystem::path& path, bool quiet) override {
        tb_ = std::make_unique<Tablebase>(load_tablebase(path, quiet));
        const auto start = Clock::now();
        graph_ = std::make_unique<PositionGraph>(*tb_);
        tables_ = std::make_unique<krk::KrkTables>(*graph_, *tb_);
        if (!quiet)
            fmt::print(stderr,
                       "rookie train: tabulated r-states and r-actions of {} positions in {:.1f} "
                       "s\n",
                       graph_->white_count(),
                       std::chrono::duration<double>(Clock::now() - start).count());
    }
    learn::TrainResult train(const Target& t, learn::QTable& q, const learn::LearnerSettings& set,
                             learn::Rng& rng, long first, long last,
                             const learn::TrainHooks& hooks) override {
        krk::KrkTableDomain domain(
            t.environment == "optimal" ? Defender::Optimal : Defender::Random, *tables_);
        return learn::train(domain, q, set, rng, first, last, hooks);
    }
    void assess(const Target&, const learn::QTable& q, learn::CurvePoint& c) override {
        const auto e = evaluate_exact(*graph_, krk::learned_policy(q), Defender::Random);
        c.greedy_mean = e.mean_white_moves;
        c.greedy_success = 1 - e.draw_probability_mean;
    }
    RunReport report(const Target&, const learn::QTable& q) override {
        const auto e = evaluate_exact(*graph_, krk::learned_policy(q), Defender::Random);
        return {fmt::format("  exact against the random king: {:.4f} white moves, draw probability "
                            "{:.6f}\n",
                            e.mean_white_moves, e.draw_probability_mean),
                fmt::format(",\"exact_mean_white_moves\":{:.6f},\"exact_draw_probability\":{:.6f}",
                            e.mean_white_moves, e.draw_probability_mean)};
    }

  private:
    std::unique_ptr<Tablebase> tb_;
    std::unique_ptr<PositionGraph> graph_;
    std::unique_ptr<krk::KrkTables> tables_;
};

class SmallTrainer final : public Trainer {
  public:
    std::string rspace(const Target& t) const override { return make(t)->rspace(); }
    std::string rspace_hash(const Target& t) const override { return make(t)->rspace_hash(); }
    const char* unit() const override { return "steps"; }
    learn::TrainResult train(const Target& t, learn::QTable& q, const learn::LearnerSettings& set,
                             learn::Rng& rng, long first, long last,
                             const learn::TrainHooks& hooks) override {
        return make(t)->train(q, set, rng, first, last, hooks);
    }
    void assess(const Target& t, const learn::QTable& q, learn::CurvePoint& c) override {
        const SmallEvaluation e = evaluate(t, q);
        c.greedy_mean = e.mean_steps;
        c.greedy_success = e.success_rate;
    }
    RunReport report(const Target& t, const learn::QTable& q) override {
        const SmallEvaluation e = evaluate(t, q);
        return {
            fmt::format("  greedy policy ({} over {} {}): {:.4f} steps, optimum {:.4f}, "
                        "success {:.4f}\n",
                        e.method, e.starts, e.method == "exact" ? "starts" : "episodes",
                        e.mean_steps, e.optimal_steps, e.success_rate),
            fmt::format(",\"mean_steps\":{:.6f},\"optimal_steps\":{:.6f},\"success_rate\":{:.6f},"
                        "\"method\":\"{}\"",
                        e.mean_steps, e.optimal_steps, e.success_rate, e.method)};
    }

  private:
    static std::unique_ptr<SmallDomain> make(const Target& t) {
        return SmallDomain::make(t.domain, t.environment, t.flat);
    }
    // An exact evaluation of a large grid takes up to half a gigabyte: one at a time, however
    // many runs train in parallel.
    SmallEvaluation evaluate(const Target& t, const learn::QTable& q) {
        const auto d = make(t);
        if (d->state_count() <= 300'000) return d->evaluate(q, 1);
        std::lock_guard lock(large_);
        return d->evaluate(q, 1);
    }
    std::mutex large_;
};

// One training run's state, shared with the progress monitor.
struct Run {
    std::string name;
    Target target;  // a resumed run keeps the stored one
    std::uint64_t seed = 0;
    learn::LearnerSettings settings;
    learn::QTable q;
    learn::Rng rng;
    long first = 0;  // episodes already trained (resume)
    std::atomic<long> done{0};
    std::atomic<double> recent_mean{0};
    std::atomic<std::size_t> rstates{0};
    std::vector<learn::CurvePoint> curve;
    std::vector<store::CurveRow> unsaved_curve;
    bool stopped = false;
    double seconds = 0;
};

learn::LearnerSettings settings_from(const TrainOptions& o, bool krk, bool flat) {
    learn::LearnerSettings s;
    s.alpha = o.alpha;
    s.alpha_min = o.alpha_min;
    const std::string schedule = o.schedule.value_or(krk ? "visits" : "constant");
    s.schedule =
        schedule == "visits" ? learn::AlphaSchedule::Visits : learn::AlphaSchedule::Constant;
    s.gamma = o.gamma.value_or(krk ? 0.9 : 0.99);
    s.epsilon = o.epsilon;
    s.lambda = o.lambda;
    s.traces = !o.one_step && !flat;  // the flat baseline is ordinary one-step Q-learning
    s.q0 = o.q0;
    return s;
}

std::string bar(double fraction, int width) {
    const int filled = static_cast<int>(fraction * width + 0.5);
    return std::string(std::size_t(std::clamp(filled, 0, width)), '#') +
           std::string(std::size_t(width - std::clamp(filled, 0, width)), '.');
}

store::CurveRow curve_row(const learn::CurvePoint& c) {
    return {c.episode,   c.mean_steps,   c.sd_steps,    c.min_steps,
            c.max_steps, c.success_rate, c.greedy_mean, c.greedy_success};
}

}  // namespace

int run_train(const TrainOptions& o) {
    const bool krk = o.domain == "krk";
    const bool flat = o.baseline == "flat";
    if (krk && flat) {
        fmt::print(stderr, "rookie train: --baseline flat is for the grid and taxi domains\n");
        return code(ExitCode::Usage);
    }
    Target wanted{o.domain, krk ? o.defender : o.domain == "grid" ? o.size : o.variant, flat};
    std::unique_ptr<Trainer> trainer;
    if (krk) {
        trainer = std::make_unique<KrkTrainer>();
    } else {
        try {
            wanted.environment =
                SmallDomain::make(o.domain, wanted.environment, flat)->environment();
        } catch (const std::invalid_argument& e) {
            fmt::print(stderr, "rookie train: {}\n", e.what());
            return code(ExitCode::Usage);
        }
        trainer = std::make_unique<SmallTrainer>();
    }
    const long episodes = o.episodes.value_or(krk ? 5000 : o.domain == "grid" ? 100 : 500);
    const long curve_every = o.curve_every.value_or(krk ? 500 : o.domain == "grid" ? 1 : 10);

    const auto path = store::database_path(o.db);
    // Validate the database before the long part: a refused file fails now, untouched.
    store::Database db = store::open_for_writing(path);

    std::vector<std::unique_ptr<Run>> runs;
    const std::string base = !o.name.empty() ? o.name
                             : krk           ? fmt::format("krk-{}-s{}", o.defender, o.seed)
                                   : fmt::format("{}-{}{}-s{}", o.domain, wanted.environment,
                                                 flat ? "-flat" : "", o.seed);
    for (int i = 0; i < o.runs; ++i) {
        auto run = std::make_unique<Run>();
        run->name = o.runs == 1 ? base : fmt::format("{}-{}", base, i + 1);
        run->seed = o.seed + static_cast<std::uint64_t>(i);
        const auto existing = store::load_policy(db, run->name, o.domain);
        if (existing && !o.resume) {
            fmt::print(
                stderr,
                "rookie train: policy '{}' exists; use --resume to continue it or another --name\n",
                run->name);
            return code(ExitCode::Usage);
        }
        if (!existing && o.resume) {
            fmt::print(stderr, "rookie train: no policy '{}' to resume\n", run->name);
            return code(ExitCode::Usage);
        }
        if (existing) {
            if (existing->info.domain != o.domain) {
                fmt::print(stderr, "rookie train: policy '{}' is a {} policy, not {}\n", run->name,
                           existing->info.domain, o.domain);
                return code(ExitCode::Usage);
            }
            run->target = {o.domain, existing->info.defender, is_flat(existing->info)};
            // A resumed run keeps where it learned; asking for another place is a mistake.
            if (o.environment_given && (run->target.environment != wanted.environment ||
                                        run->target.flat != wanted.flat)) {
                fmt::print(stderr,
                           "rookie train: policy '{}' learned in {}{}; --resume keeps that (drop "
                           "the option or train another --name)\n",
                           run->name, run->target.environment, run->target.flat ? " (flat)" : "");
                return code(ExitCode::Usage);
            }
            const std::string hash = current_rspace_hash(existing->info);
            if (existing->info.rspace_hash != hash) {
                fmt::print(stderr,
                           "rookie train: policy '{}' was learned over another r-space (version "
                           "{}, this rookie's is {})\n",
                           run->name, existing->info.rspace_hash, hash);
                return code(ExitCode::Data);
            }
            run->settings = settings_of(existing->info);
            run->q = from_rows(existing->q, run->settings.q0);
            run->seed = existing->info.seed;
            std::istringstream state(existing->info.rng_state);
            state >> run->rng;
            run->first = existing->info.episodes;
            for (const auto& c : existing->curve)
                run->curve.push_back({c.episode, c.mean_steps, c.sd_steps, c.min_steps, c.max_steps,
                                      c.success_rate, c.greedy_mean, c.greedy_success});
        } else {
            run->target = wanted;
            run->settings = settings_from(o, krk, flat);
            run->q = learn::QTable(run->settings.q0);
            run->rng.seed(run->seed);
        }
        run->done = run->first;
        runs.push_back(std::move(run));
    }

    // Ctrl-C from here on: training stops at the next episode and checkpoints.
    interrupted = false;
    const auto previous = std::signal(SIGINT, on_sigint);
    const bool quiet_notes = o.quiet || o.json;
    trainer->prepare(path, quiet_notes);

    if (interrupted) {
        std::signal(SIGINT, previous);
        fmt::print(stderr, "rookie train: interrupted before training started; nothing changed\n");
        return code(ExitCode::Interrupted);
    }
    std::mutex db_mutex;

    auto checkpoint = [&](Run& r) {
        std::lock_guard lock(db_mutex);
        store::PolicyRow row = policy_row(r.name, r.target.domain, trainer->rspace(r.target),
                                          trainer->rspace_hash(r.target), r.settings,
                                          r.target.environment, r.seed, r.done.load());
        row.rng_state = rng_text(r.rng);
        store::save_policy(db, row, to_rows(r.q), r.unsaved_curve);
        r.unsaved_curve.clear();
    };

    std::atomic<bool> stop_all{false};
    auto train_run = [&](Run& r) {
        learn::TrainHooks hooks;
        hooks.curve_every = curve_every;
        // The greedy policy's evaluation: at every curve point of a small domain, at
        // checkpoints for KRK and for grids too large to evaluate in milliseconds (a KRK
        // evaluation costs about a second).
        const bool cheap =
            !krk && SmallDomain::make(r.target.domain, r.target.environment, r.target.flat)
                            ->state_count() <= 300'000;
        hooks.assess_every = cheap ? curve_every : o.checkpoint_every;
        hooks.assess = [&](learn::CurvePoint& c) { trainer->assess(r.target, r.q, c); };
        hooks.on_curve = [&](const learn::CurvePoint& c) {
            r.curve.push_back(c);
            r.unsaved_curve.push_back(curve_row(c));
            r.recent_mean = c.mean_steps;
        };
        hooks.on_episode = [&](long done, const learn::EpisodeResult&) {
            r.done = done;
            r.rstates = r.q.rstates();
        };
        hooks.checkpoint_every = o.checkpoint_every;
        hooks.on_checkpoint = [&](long) { checkpoint(r); };
        hooks.should_stop = [&] { return interrupted.load() || stop_all.load(); };
        const auto start = Clock::now();
        const auto result =
            trainer->train(r.target, r.q, r.settings, r.rng, r.first, episodes, hooks);
        r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
        r.stopped = result.stopped;
        r.done = result.episodes_done;
        checkpoint(r);
    };
    // A failure in a run (a database error at a checkpoint, say) stops every run; the main
    // thread reports it after the join.
    std::mutex failure_mutex;
    std::exception_ptr failure;
    auto work = [&](Run& r) {
        try {
            train_run(r);
        } catch (...) {
            std::lock_guard lock(failure_mutex);
            if (!failure) failure = std::current_exception();
            stop_all = true;
        }
    };

    // Runs in parallel (the machine's cores), a monitor on this thread.
    std::vector<std::thread> threads;
    for (auto& r : runs) threads.emplace_back(work, std::ref(*r));
    const bool tty = isatty(STDERR_FILENO) != 0;
    const bool progress = !o.no_progress && !o.json && !o.quiet;
    const auto started = Clock::now();
    auto last_line = started;
    long total_target = 0, total_first = 0;
    for (const auto& r : runs) {
        total_target += std::max(0L, episodes - r->first);
        total_first += r->first;
    }
    for (bool running = true; running;) {
        running = false;
        long done = 0;
        for (const auto& r : runs) {
            done += r->done.load() - r->first;
            running |= r->done.load() < episodes && !interrupted && !stop_all;
        }
        if (progress) {
            const double secs = std::chrono::duration<double>(Clock::now() - started).count();
            const double rate = secs > 0 ? double(done) / secs : 0;
            const double eta = rate > 0 ? double(total_target - done) / rate : 0;
            const std::string line = fmt::format(
                "{} {}/{} episodes  {:.0f}/s  mean {} (last {}) {:.2f}  r-states {}  ETA "
                "{:.0f} s",
                bar(total_target ? double(done) / double(total_target) : 1.0, 24),
                done + total_first, total_target + total_first, rate, trainer->unit(), curve_every,
                runs[0]->recent_mean.load(), runs[0]->rstates.load(), eta);
            if (tty) {
                fmt::print(stderr, "\r{}\x1b[K", line);
            } else if (std::chrono::duration<double>(Clock::now() - last_line).count() >= 5) {
                fmt::print(stderr, "{}\n", line);
                last_line = Clock::now();
            }
        }
        if (running) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    for (auto& t : threads) t.join();
    std::signal(SIGINT, previous);
    if (failure) std::rethrow_exception(failure);
    if (progress && tty) fmt::print(stderr, "\n");

    if (interrupted) {
        for (const auto& r : runs)
            fmt::print(stderr,
                       "rookie train: interrupted; '{}' checkpointed at {} episodes (--resume "
                       "continues)\n",
                       r->name, r->done.load());
        return code(ExitCode::Interrupted);
    }

    // Report: the last curve point, and the evaluation of each learned policy.
    std::string json_runs;
    for (const auto& r : runs) {
        const long trained = r->done.load() - r->first;
        const double eps = r->seconds > 0 ? double(trained) / r->seconds : 0;
        const double final_mean = r->curve.empty() ? 0 : r->curve.back().mean_steps;
        const RunReport report = trainer->report(r->target, r->q);
        if (o.json) {
            json_runs += fmt::format(
                "{}{{\"name\":{},\"domain\":\"{}\",\"environment\":{},\"flat\":{},\"seed\":{},"
                "\"episodes\":{},\"seconds\":{:.3f},\"episodes_per_second\":{:.0f},"
                "\"r_states\":{},\"pairs\":{},\"final_mean_{}\":{:.4f}{}}}",
                json_runs.empty() ? "" : ",", json_string(r->name), r->target.domain,
                json_string(r->target.environment), r->target.flat ? "true" : "false", r->seed,
                r->done.load(), r->seconds, eps, r->q.rstates(), r->q.pairs(),
                krk ? "white_moves" : "steps", final_mean, report.json);
        } else {
            fmt::print("{}: {} episodes in {:.2f} s ({:.0f} episodes/s), {} {}, {} pairs\n",
                       r->name, r->done.load(), r->seconds, eps, r->q.rstates(),
                       r->target.flat ? "states" : "r-states", r->q.pairs());
            if (r->curve.empty())
                fmt::print("  {} per episode: no curve point yet (one every {} episodes)\n",
                           trainer->unit(), curve_every);
            else
                fmt::print("  {} per episode, last {} episodes (exploring): {:.3f}\n",
                           trainer->unit(), curve_every, final_mean);
            fmt::print("{}", report.text);
        }
    }
    // With several runs, the paper's figures 3, 6 and 9: per block of episodes, the mean over
    // runs of the steps per episode, and the smallest and largest run.
    std::string figure;
    if (runs.size() > 1) {
        std::size_t points = runs[0]->curve.size();
        for (const auto& r : runs) points = std::min(points, r->curve.size());
        if (!o.json && points)
            fmt::print(
                "\n{} per episode over the {} runs (the paper's figure {}):\n  {:>9} {:>8} "
                "{:>8} {:>8}\n",
                trainer->unit(), runs.size(),
                krk                  ? 9
                : o.domain == "grid" ? 3
                                     : 6,
                "episodes", "mean", "min", "max");
        for (std::size_t i = 0; i < points; ++i) {
            double sum = 0, lo = 1e9, hi = 0;
            for (const auto& r : runs) {
                const double m = r->curve[i].mean_steps;
                sum += m;
                lo = std::min(lo, m);
                hi = std::max(hi, m);
            }
            const double mean = sum / double(runs.size());
            if (o.json)
                figure += fmt::format(
                    "{}{{\"episode\":{},\"mean\":{:.4f},\"min\":{:.4f},\"max\":{:.4f}}}",
                    figure.empty() ? "" : ",", runs[0]->curve[i].episode, mean, lo, hi);
            else
                fmt::print("  {:>9} {:>8.3f} {:>8.3f} {:>8.3f}\n", runs[0]->curve[i].episode, mean,
                           lo, hi);
        }
    }
    if (o.json) {
        if (runs.size() == 1)
            fmt::print("{}\n", json_runs);
        else
            fmt::print("{{\"runs\":[{}],\"curve\":[{}]}}\n", json_runs, figure);
    }
    return code(ExitCode::Success);
}

int run_policies(const PoliciesOptions& o) {
    const auto path = store::database_path(o.db);
    auto db = store::open_for_reading(path);
    const auto rows = db ? store::list_policies(*db) : std::vector<store::PolicyRow>{};
    if (o.json) {
        std::string out;
        for (const auto& r : rows)
            out += fmt::format(
                "{}{{\"name\":{},\"domain\":\"{}\",\"episodes\":{},\"environment\":\"{}\",\"seed\":"
                "{},"
                "\"alpha\":{},\"gamma\":{},\"epsilon\":{},\"lambda\":{},\"traces\":{},"
                "\"rspace_hash\":\"{}\",\"current_rspace\":{},\"updated_at\":\"{}\"}}",
                out.empty() ? "" : ",", json_string(r.name), r.domain, r.episodes, r.defender,
                r.seed, r.alpha, r.gamma, r.epsilon, r.lambda, r.traces ? "true" : "false",
                r.rspace_hash, r.rspace_hash == current_rspace_hash(r) ? "true" : "false",
                r.updated_at);
        fmt::print("[{}]\n", out);
        return code(ExitCode::Success);
    }
    if (rows.empty()) {
        fmt::print("no policies in '{}'\n", path.string());
        return code(ExitCode::Success);
    }
    fmt::print("{:<28} {:<6} {:>9} {:<9} {:>6} {:<32} {}\n", "name", "domain", "episodes",
               "trained in", "seed", "settings", "updated");
    for (const auto& r : rows)
        fmt::print("{:<28} {:<6} {:>9} {:<9} {:>6} {:<32} {}{}\n", r.name, r.domain, r.episodes,
                   r.defender, r.seed,
                   fmt::format("a={} g={} e={} l={}{}", r.alpha, r.gamma, r.epsilon, r.lambda,
                               r.traces ? "" : " 1-step"),
                   r.updated_at,
                   r.rspace_hash == current_rspace_hash(r) ? "" : "  (other r-space: refused)");
    return code(ExitCode::Success);
}

}  // namespace rookie
