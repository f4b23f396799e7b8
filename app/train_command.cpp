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

// One training run's state, shared with the progress monitor.
struct Run {
    std::string name;
    std::string defender;  // the environment: a resumed run keeps the stored one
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

store::PolicyRow policy_row(const Run& r) {
    store::PolicyRow row = krk_policy_row(r.name, r.settings, r.defender, r.seed, r.done.load());
    row.rng_state = rng_text(r.rng);
    return row;
}

learn::LearnerSettings settings_from(const TrainOptions& o) {
    learn::LearnerSettings s;
    s.alpha = o.alpha;
    s.alpha_min = o.alpha_min;
    s.schedule =
        o.schedule == "visits" ? learn::AlphaSchedule::Visits : learn::AlphaSchedule::Constant;
    s.gamma = o.gamma;
    s.epsilon = o.epsilon;
    s.lambda = o.lambda;
    s.traces = !o.one_step;
    s.q0 = o.q0;
    return s;
}

std::string bar(double fraction, int width) {
    const int filled = static_cast<int>(fraction * width + 0.5);
    return std::string(std::size_t(std::clamp(filled, 0, width)), '#') +
           std::string(std::size_t(width - std::clamp(filled, 0, width)), '.');
}

}  // namespace

int run_train(const TrainOptions& o) {
    const auto path = store::database_path(o.db);
    // Validate the database before the long part: a refused file fails now, untouched.
    store::Database db = store::open_for_writing(path);

    std::vector<std::unique_ptr<Run>> runs;
    const std::string base =
        o.name.empty() ? fmt::format("krk-{}-s{}", o.defender, o.seed) : o.name;
    for (int i = 0; i < o.runs; ++i) {
        auto run = std::make_unique<Run>();
        run->name = o.runs == 1 ? base : fmt::format("{}-{}", base, i + 1);
        run->seed = o.seed + static_cast<std::uint64_t>(i);
        const auto existing = store::load_policy(db, run->name, "krk");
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
            if (existing->info.rspace_hash != krk::rspace_hash()) {
                fmt::print(stderr,
                           "rookie train: policy '{}' was learned over another r-space (version "
                           "{}, this rookie's is {})\n",
                           run->name, existing->info.rspace_hash, krk::rspace_hash());
                return code(ExitCode::Data);
            }
            run->settings = settings_of(existing->info);
            run->defender = existing->info.defender;
            run->q = from_rows(existing->q, run->settings.q0);
            run->seed = existing->info.seed;
            std::istringstream state(existing->info.rng_state);
            state >> run->rng;
            run->first = existing->info.episodes;
            for (const auto& c : existing->curve)
                run->curve.push_back({c.episode, c.mean_steps, c.sd_steps, c.min_steps, c.max_steps,
                                      c.success_rate});
        } else {
            run->settings = settings_from(o);
            run->defender = o.defender;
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
    const Tablebase tb = load_tablebase(path, quiet_notes);
    const auto prepare = Clock::now();
    const PositionGraph graph(tb);
    const krk::KrkTables tables(graph, tb);
    if (!quiet_notes)
        fmt::print(
            stderr, "rookie train: tabulated r-states and r-actions of {} positions in {:.1f} s\n",
            graph.white_count(), std::chrono::duration<double>(Clock::now() - prepare).count());

    if (interrupted) {
        std::signal(SIGINT, previous);
        fmt::print(stderr, "rookie train: interrupted before training started; nothing changed\n");
        return code(ExitCode::Interrupted);
    }
    std::mutex db_mutex;

    auto checkpoint = [&](Run& r) {
        std::lock_guard lock(db_mutex);
        store::save_policy(db, policy_row(r), to_rows(r.q), r.unsaved_curve);
        r.unsaved_curve.clear();
    };

    std::atomic<bool> stop_all{false};
    auto train_run = [&](Run& r) {
        krk::KrkTableDomain domain(r.defender == "optimal" ? Defender::Optimal : Defender::Random,
                                   tables);
        learn::TrainHooks hooks;
        hooks.curve_every = o.curve_every;
        hooks.on_curve = [&](const learn::CurvePoint& c) {
            r.curve.push_back(c);
            r.unsaved_curve.push_back(
                {c.episode, c.mean_steps, c.sd_steps, c.min_steps, c.max_steps, c.success_rate});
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
            learn::train(domain, r.q, r.settings, r.rng, r.first, o.episodes, hooks);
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
        total_target += o.episodes - r->first;
        total_first += r->first;
    }
    for (bool running = true; running;) {
        running = false;
        long done = 0;
        for (const auto& r : runs) {
            done += r->done.load() - r->first;
            running |= r->done.load() < o.episodes && !interrupted && !stop_all;
        }
        if (progress) {
            const double secs = std::chrono::duration<double>(Clock::now() - started).count();
            const double rate = secs > 0 ? double(done) / secs : 0;
            const double eta = rate > 0 ? double(total_target - done) / rate : 0;
            const std::string line = fmt::format(
                "{} {}/{} episodes  {:.0f}/s  mean white moves (last {}) {:.2f}  r-states {}  ETA "
                "{:.0f} s",
                bar(total_target ? double(done) / double(total_target) : 1.0, 24),
                done + total_first, total_target + total_first, rate, o.curve_every,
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

    // Report: the last curve point, and the exact evaluation of each learned policy.
    std::string json_runs;
    for (const auto& r : runs) {
        const long trained = r->done.load() - r->first;
        const double eps = r->seconds > 0 ? double(trained) / r->seconds : 0;
        const double final_mean = r->curve.empty() ? 0 : r->curve.back().mean_steps;
        const MovePolicy policy = krk::learned_policy(r->q);
        const auto exact = evaluate_exact(graph, policy, Defender::Random);
        if (o.json) {
            json_runs += fmt::format(
                "{}{{\"name\":{},\"seed\":{},\"episodes\":{},\"seconds\":{:.3f},\"episodes_per_"
                "second\":{:.0f},"
                "\"r_states\":{},\"pairs\":{},\"final_mean_white_moves\":{:.4f},"
                "\"exact_mean_white_moves\":{:.6f},\"exact_draw_probability\":{:.6f}}}",
                json_runs.empty() ? "" : ",", json_string(r->name), r->seed, r->done.load(),
                r->seconds, eps, r->q.rstates(), r->q.pairs(), final_mean, exact.mean_white_moves,
                exact.draw_probability_mean);
        } else {
            fmt::print("{}: {} episodes in {:.2f} s ({:.0f} episodes/s), {} r-states, {} pairs\n",
                       r->name, r->done.load(), r->seconds, eps, r->q.rstates(), r->q.pairs());
            if (r->curve.empty())
                fmt::print("  white moves per game: no curve point yet (one every {} games)\n",
                           o.curve_every);
            else
                fmt::print("  white moves per game, last {} games: {:.3f}\n", o.curve_every,
                           final_mean);
            fmt::print(
                "  exact against the random king: {:.4f} white moves, draw probability {:.6f}\n",
                exact.mean_white_moves, exact.draw_probability_mean);
        }
    }
    // With several runs, the paper's figure 9: per block of games, the mean over runs of the
    // white moves per game, and the smallest and largest run.
    std::string figure;
    if (runs.size() > 1) {
        std::size_t points = runs[0]->curve.size();
        for (const auto& r : runs) points = std::min(points, r->curve.size());
        if (!o.json && points)
            fmt::print(
                "\nwhite moves per game over the {} runs (the paper's figure 9):\n  {:>9} {:>8} "
                "{:>8} {:>8}\n",
                runs.size(), "games", "mean", "min", "max");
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
                "{}{{\"name\":{},\"domain\":\"{}\",\"episodes\":{},\"defender\":\"{}\",\"seed\":{},"
                "\"alpha\":{},\"gamma\":{},\"epsilon\":{},\"lambda\":{},\"traces\":{},"
                "\"rspace_hash\":\"{}\",\"current_rspace\":{},\"updated_at\":\"{}\"}}",
                out.empty() ? "" : ",", json_string(r.name), r.domain, r.episodes, r.defender,
                r.seed, r.alpha, r.gamma, r.epsilon, r.lambda, r.traces ? "true" : "false",
                r.rspace_hash, r.rspace_hash == krk::rspace_hash() ? "true" : "false",
                r.updated_at);
        fmt::print("[{}]\n", out);
        return code(ExitCode::Success);
    }
    if (rows.empty()) {
        fmt::print("no policies in '{}'\n", path.string());
        return code(ExitCode::Success);
    }
    fmt::print("{:<28} {:<6} {:>9} {:<9} {:>6} {:<32} {}\n", "name", "domain", "episodes",
               "defender", "seed", "settings", "updated");
    for (const auto& r : rows)
        fmt::print("{:<28} {:<6} {:>9} {:<9} {:>6} {:<32} {}{}\n", r.name, r.domain, r.episodes,
                   r.defender, r.seed,
                   fmt::format("a={} g={} e={} l={}{}", r.alpha, r.gamma, r.epsilon, r.lambda,
                               r.traces ? "" : " 1-step"),
                   r.updated_at,
                   r.rspace_hash == krk::rspace_hash() ? "" : "  (other r-space: refused)");
    return code(ExitCode::Success);
}

}  // namespace rookie
