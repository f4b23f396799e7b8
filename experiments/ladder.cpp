#include "experiments/ladder.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "base/number_list.hpp"
#include "base/stopwatch.hpp"
#include "base/utc_time.hpp"
#include "domains/krk/ladder.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/shield.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/strategies.hpp"
#include "learner/train.hpp"
#include "store/baseline_table.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

const std::vector<LadderRung>& ladder_rungs() {
    static const std::vector<LadderRung> all{
        {"position-moves", "positions x moves", {"none"}},
        {"position-ractions", "positions x r-actions", {"handmade", "shuffled"}},
        {"rstate-ractions", "r-states x r-actions", {"handmade", "shuffled"}},
        {"rstate-full", "r-states x r-actions, full sweeps", {"handmade", "shuffled"}},
    };
    return all;
}

std::vector<std::string> ladder_rung_keys() {
    std::vector<std::string> out;
    for (const LadderRung& r : ladder_rungs()) out.push_back(r.key);
    return out;
}

std::string ladder_method(const LadderRung& rung, const std::string& order, bool shielded) {
    return fmt::format("ladder/{}/{}/{}", rung.key, order, shielded ? "shield" : "bare");
}

std::vector<long> ladder_checkpoints(long games) {
    std::vector<long> out;
    for (long ten = 1000; ten <= games; ten *= 10)
        for (long k : {1L, 2L, 5L})
            if (k * ten <= games) out.push_back(k * ten);
    if (out.empty() || out.back() != games) out.push_back(games);
    return out;
}

namespace {

struct Job {
    const LadderRung* rung;
    std::string order;
    std::uint64_t seed;
    std::string name;
};

// What every run reads: the board's tables and the hand-made proof.
struct Board {
    const krk::KrkTables& tables;
    const krk::Certificate& certificate;
};

store::BaselinePoint point(long games, const ExactEvaluation& e, double seconds) {
    return {.games = games,
            // NaN only when every start may draw for ever: the mean is over the others.
            .mean_white_moves = e.forced_draw_starts < e.starts ? e.mean_white_moves : NAN,
            .draw_probability = e.draw_probability_mean,
            .seconds = seconds,
            .mates = static_cast<long long>(e.mates),
            .forced_draws = static_cast<long long>(e.forced_draw_starts)};
}

std::string settings_json(const Job& j, const learn::LearnerSettings& set, int actions,
                          bool shielded) {
    return fmt::format(
        R"({{"ladder":"{}","order":"{}","shield":"{}","learner":"model","epsilon":{},)"
        R"("gamma":{},"sweep":"{}","actions":{}}})",
        j.rung->key, j.order, shielded ? "progress" : "none", set.epsilon, set.gamma,
        set.sweep_episode_only ? "episode" : "all", actions);
}

// The run's two stored rows (bare, shielded); nullopt when it was stopped.
template <class View>
std::optional<std::pair<store::BaselineRun, store::BaselineRun>> learn_run(
    const Job& j, View& view, const Board& b, const std::vector<long>& checkpoints,
    const std::function<bool()>& should_stop) {
    learn::LearnerSettings set;
    set.method = learn::Method::Model;
    set.epsilon = learn::ModelEpsilon;
    set.sweep_episode_only = j.rung->key != "rstate-full";
    if (j.order == "shuffled") set.order = shuffled_order(learn::MaxActions, j.seed);
    learn::QTable q(set.q0, learn::ActionOrder(set.order));
    learn::Rng rng(j.seed);
    std::optional<learn::RModel> model;
    const learn::TrainHooks hooks{.curve_every = 0, .should_stop = should_stop};
    const bool positions = j.rung->key.starts_with("position");
    const krk::QRows rows = positions ? krk::QRows::Positions : krk::QRows::RStates;
    const auto& graph = b.tables.graph();

    std::pair<store::BaselineRun, store::BaselineRun> out;
    for (int s = 0; s < 2; ++s) {
        auto& r = s ? out.second : out.first;
        r.name = s ? j.name + "-shield" : j.name;
        r.method = ladder_method(*j.rung, j.order, s == 1);
        r.defender = "random";
        r.seed = static_cast<long long>(j.seed);
        r.settings = settings_json(j, set, view.action_count(), s == 1);
    }
    double learning = 0;
    long done = 0;
    for (const long c : checkpoints) {
        const double begun = thread_cpu_seconds();
        const auto result = learn::train(view, q, set, rng, done, c, hooks, &model);
        learning += thread_cpu_seconds() - begun;
        if (result.stopped) return std::nullopt;
        done = c;
        const MovePolicy policy = j.rung->key == "position-moves"
                                      ? krk::position_move_policy(q, graph)
                                      : krk::learned_policy(q, b.tables, rows);
        out.first.curve.push_back(
            point(c, evaluate_exact(graph, policy, Defender::Random), learning));
        if (j.rung->key == "position-moves") {
            const MovePolicy shielded = krk::shielded_move_policy(q, b.tables, b.certificate);
            out.second.curve.push_back(
                point(c, evaluate_exact(graph, shielded, Defender::Random), learning));
        } else {
            const krk::Shield shield(b.tables, b.certificate,
                                     krk::learned_choices(q, b.tables, rows));
            out.second.curve.push_back(
                point(c, krk::evaluate_shielded(shield, Defender::Random), learning));
        }
    }
    for (auto* r : {&out.first, &out.second}) {
        r->games = done;
        r->seconds = learning;
        r->created_at = utc_now("%Y-%m-%dT%H:%M:%SZ");
    }
    return out;
}

std::optional<std::pair<store::BaselineRun, store::BaselineRun>> run_job(
    const Job& j, const Board& b, const std::vector<long>& checkpoints,
    const std::function<bool()>& should_stop) {
    krk::KrkTableDomain domain(Defender::Random, b.tables);
    if (j.rung->key == "position-moves") {
        krk::PositionMoves view(domain, b.tables.graph());
        return learn_run(j, view, b, checkpoints, should_stop);
    }
    if (j.rung->key == "position-ractions") {
        krk::PositionRActions view(domain);
        return learn_run(j, view, b, checkpoints, should_stop);
    }
    return learn_run(j, domain, b, checkpoints, should_stop);
}

// The jobs `r` asks for, or a refusal.
std::optional<Refusal> plan(const LadderRequest& r, std::vector<Job>& jobs) {
    const auto seeds = parse_number_list(r.seeds, 0, std::uint64_t(1) << 62);
    if (!seeds) return Refusal{fmt::format("--seeds '{}': expected A-B or A,B,C", r.seeds)};
    if (r.games < 1000)
        return Refusal{
            fmt::format("--episodes {}: the ladder's first checkpoint is 1000 games", r.games)};
    for (const std::string& key : r.rungs)
        if (std::none_of(ladder_rungs().begin(), ladder_rungs().end(),
                         [&](const LadderRung& rung) { return rung.key == key; }))
            return Refusal{fmt::format("unknown rung '{}'", key)};
    for (const LadderRung& rung : ladder_rungs())
        if (r.rungs.empty() || std::count(r.rungs.begin(), r.rungs.end(), rung.key))
            for (const std::string& order : rung.orders)
                for (const std::uint64_t seed : *seeds)
                    jobs.push_back({&rung, order, seed,
                                    fmt::format("ladder-{}-{}-s{}", rung.key, order, seed)});
    return std::nullopt;
}

// The database, its directory created if need be; a refusal when that cannot be.
std::optional<Refusal> open_store(const std::filesystem::path& path,
                                  std::optional<store::Database>& db) {
    if (!path.parent_path().empty()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec)
            return Refusal{fmt::format("cannot create the directory '{}': {}",
                                       path.parent_path().string(), ec.message()),
                           Refusal::Kind::Data};
    }
    db.emplace(store::open_for_writing(path));
    return std::nullopt;
}

// Runs the jobs on `threads` threads, each stored as it is done.
void run_jobs(const std::vector<const Job*>& todo, int threads, const Board& board,
              const std::vector<long>& checkpoints, store::Database& db,
              const std::function<bool()>& should_stop,
              const std::function<void(const LadderRunDone&)>& on_done, LadderSummary& out) {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};  // a run failed: the others stop too
    std::mutex lock;
    std::exception_ptr failure;
    const std::function<bool()> stop = [&] { return failed || should_stop(); };
    auto work = [&] {
        for (std::size_t k; (k = next++) < todo.size();) {
            if (stop()) return;
            const auto started = std::chrono::steady_clock::now();
            try {
                const auto runs = run_job(*todo[k], board, checkpoints, stop);
                if (!runs) return;
                const std::scoped_lock held(lock);
                store::save_baseline(db, runs->first);
                store::save_baseline(db, runs->second);
                const auto& last = runs->first.curve.back();
                ++out.trained;
                on_done({.name = todo[k]->name,
                         .seconds = seconds_since(started),
                         .last_mean = std::isfinite(last.mean_white_moves)
                                          ? std::optional(last.mean_white_moves)
                                          : std::nullopt,
                         .last_draw = last.draw_probability,
                         .finished = out.skipped + out.trained,
                         .total = out.runs});
            } catch (...) {
                const std::scoped_lock held(lock);
                if (!failure) failure = std::current_exception();
                failed = true;
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min<int>(threads, int(todo.size())); ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace

std::optional<Refusal> run_ladder(const LadderRequest& r, const std::function<bool()>& should_stop,
                                  const std::function<void(const LadderRunDone&)>& on_done,
                                  LadderSummary& out) {
    out = {};
    std::vector<Job> jobs;
    if (auto refused = plan(r, jobs)) return refused;
    out.runs = jobs.size();
    std::optional<store::Database> db;
    if (auto refused = open_store(r.db, db)) return refused;
    // A run is there when it reached these games: one stored with more (a million-game row,
    // say) is kept, since its curve passes through every checkpoint of this one.
    std::set<std::string> stored;
    for (const auto& b : store::read_baselines(*db))
        if (b.games >= r.games && std::any_of(b.curve.begin(), b.curve.end(),
                                              [&](const auto& p) { return p.games == r.games; }))
            stored.insert(b.name);
    std::vector<const Job*> todo;
    for (const Job& j : jobs)
        if (stored.count(j.name) && stored.count(j.name + "-shield"))
            ++out.skipped;
        else
            todo.push_back(&j);
    if (todo.empty()) return std::nullopt;

    TaskContext tasks(r.tablebase_db, r.quiet);
    StrategyContext& ctx = tasks.krk();
    const Board board{ctx.tables(), ctx.certificate()};
    run_jobs(todo, r.jobs, board, ladder_checkpoints(r.games), *db, should_stop, on_done, out);
    out.stopped = out.trained + out.skipped < out.runs;
    return std::nullopt;
}

}  // namespace rookie
