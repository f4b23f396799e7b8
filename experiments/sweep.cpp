#include "experiments/sweep.hpp"

#include <chrono>
#include <deque>
#include <memory>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "base/number_list.hpp"
#include "base/result.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace fs = std::filesystem;

namespace {

// The train options a --param may vary, each with the range train accepts.
struct Param {
    std::string_view name;
    double lo, hi;
};
constexpr Param Params[] = {{"epsilon", 0, 1}, {"gamma", 0, 1},     {"lambda", 0, 1},
                            {"alpha", 0, 1},   {"alpha-min", 0, 1}, {"q0", -1e9, 1e9}};

// A --param's train flag and its values as given.
using ParamValues = std::pair<std::string, std::vector<std::string>>;
// One combination of the parameters: a value for each, as train flags.
using Combination = std::vector<std::pair<std::string, std::string>>;

std::vector<std::string> split(std::string_view text, char sep) {
    std::vector<std::string> out;
    while (true) {
        const auto at = text.find(sep);
        out.emplace_back(text.substr(0, at));
        if (at == std::string_view::npos) return out;
        text.remove_prefix(at + 1);
    }
}

// "101-110" or "1,5,9": the seeds (at most 18 digits each, 100,000 in all), or a reason.
Result<std::vector<std::uint64_t>> parse_seeds(std::string_view text) {
    auto seeds = parse_number_list(text, 0, 999'999'999'999'999'999);
    if (!seeds)
        return Error{
            fmt::format("--seeds '{}': expected A-B or A,B,C (for example 101-110)", text)};
    return std::move(*seeds);
}

// A --param NAME=V1,V2: the train flag and its values as given, or a reason.
Result<ParamValues> parse_param(const std::string& p) {
    const auto eq = p.find('=');
    const std::string name = p.substr(0, eq);
    const Param* known = nullptr;
    for (const Param& k : Params)
        if (k.name == name) known = &k;
    std::string names;
    for (const Param& k : Params) names += fmt::format("{}{}", names.empty() ? "" : ", ", k.name);
    if (!known || eq == std::string::npos)
        return Error{
            fmt::format("--param '{}': expected NAME=V1,V2,... with NAME one of {}", p, names)};
    auto values = split(std::string_view(p).substr(eq + 1), ',');
    for (const auto& v : values) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end || !(x >= known->lo && x <= known->hi))
            return Error{fmt::format("--param {}: '{}' is not a number in [{}, {}]", name, v,
                                     known->lo, known->hi)};
    }
    return ParamValues{"--" + name, values};
}

std::string quoted(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789-_./=:,") == std::string::npos)
        return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// The environment options every run is given: flag and value (nullopt: not given).
std::vector<std::pair<std::string, std::optional<std::string>>> environment_flags(
    const SweepRequest& r) {
    return {{"--defender", r.defender},
            {"--size", r.size},
            {"--variant", r.variant},
            {"--baseline", r.baseline}};
}

// Whether every run's environment is one the domain takes: a one-line reason when not.
std::optional<std::string> check_environment(const SweepRequest& r, const DomainSpec& spec) {
    const EnvironmentOptions env{
        .defender = r.defender, .size = r.size, .variant = r.variant, .flat = r.baseline == "flat"};
    std::vector<std::string> given;
    for (const auto& [flag, value] : environment_flags(r))
        if (value) given.push_back(flag);
    if (auto misplaced = misplaced_option(spec, given)) return misplaced;
    if (env.flat && !spec.flat_baseline)
        return fmt::format("--baseline flat is for the grid and taxi domains, not {}", spec.name);
    if (const auto parsed = spec.parse_environment(env); !parsed) return parsed.error();
    return std::nullopt;
}

// The path of this binary, which every run is a `train` of.
std::string self_path() {
    std::error_code ec;
    const auto p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("rookie") : p.string();
}

// The parameter combinations: the product of every --param's values, in order.
std::vector<Combination> combinations(const std::vector<ParamValues>& params) {
    std::vector<Combination> combos{{}};
    for (const auto& [flag, values] : params) {
        std::vector<Combination> next;
        for (const auto& c : combos)
            for (const auto& v : values) {
                auto d = c;
                d.emplace_back(flag, v);
                next.push_back(std::move(d));
            }
        combos = std::move(next);
    }
    return combos;
}

// The run of `experiment` with `seed`: its files in the directory and its train command line.
SweepJob job_of(const SweepRequest& r, const std::string& exe, const std::string& method,
                const std::string& prior, const Combination& combo, const std::string& experiment,
                std::uint64_t seed) {
    SweepJob j;
    j.experiment = experiment;
    j.name = fmt::format("{}-s{}", experiment, seed);
    j.db = fs::path(r.db_dir) / (j.name + ".db");
    j.log = fs::path(r.db_dir) / (j.name + ".log");
    auto add = [&j](std::string flag, std::string value) {
        j.argv.push_back(std::move(flag));
        j.argv.push_back(std::move(value));
    };
    j.argv = {exe, "train", "--no-progress"};
    add("--db", j.db.string());
    add("--domain", r.domain);
    add("--method", method);
    add("--prior", prior);
    add("--seed", std::to_string(seed));
    add("--name", j.name);
    add("--experiment", experiment);
    if (r.episodes) add("--episodes", std::to_string(*r.episodes));
    if (r.curve_every) add("--curve-every", std::to_string(*r.curve_every));
    if (r.checkpoint_every) add("--checkpoint-every", std::to_string(*r.checkpoint_every));
    for (const auto& [flag, value] : environment_flags(r))
        if (value) add(flag, *value);
    for (const auto& [flag, v] : combo) add(flag, v);
    return j;
}

// Every run of the grid, in order: method, prior, each parameter's values, seed.
std::vector<SweepJob> jobs_of(const SweepRequest& r, const std::vector<std::string>& methods,
                              const std::vector<ParamValues>& params,
                              const std::vector<std::uint64_t>& seeds) {
    const std::string exe = self_path();
    std::vector<SweepJob> out;
    for (const auto& method : methods)
        for (const auto& prior : r.priors)
            for (const auto& combo : combinations(params)) {
                std::string experiment = fmt::format("{}-{}-{}", r.domain, method, prior);
                if (r.baseline == "flat") experiment += "-flat";
                for (const auto& [flag, v] : combo)
                    experiment += fmt::format("-{}{}", flag.substr(2), v);
                for (const std::uint64_t seed : seeds)
                    out.push_back(job_of(r, exe, method, prior, combo, experiment, seed));
            }
    return out;
}

// How far the run in an existing database got: its episodes, or nullopt when the file holds
// no such policy (or cannot be read).
std::optional<long> episodes_done(const SweepJob& j, std::string_view domain) {
    try {
        auto db = store::open_for_reading(j.db);
        if (!db) return std::nullopt;
        const auto p = store::load_policy(*db, j.name, std::string(domain));
        if (!p) return std::nullopt;
        return long(p->info.episodes);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

}  // namespace

std::optional<Refusal> plan_sweep(const SweepRequest& r, SweepPlan& out) {
    const DomainSpec* spec = find_domain(r.domain);
    if (!spec) return Refusal{fmt::format("unknown domain '{}'", r.domain)};
    const auto seeds = parse_seeds(r.seeds);
    if (!seeds) return Refusal{seeds.error()};
    std::vector<ParamValues> params;
    for (const auto& p : r.params) {
        auto parsed = parse_param(p);
        if (!parsed) return Refusal{parsed.error()};
        params.push_back(*parsed);
    }
    if (auto why = check_environment(r, *spec)) return Refusal{*why};
    // The default method is train's: the domain's, one-step for the flat baseline.
    const learn::Method fallback =
        r.baseline == "flat" ? learn::Method::OneStep : spec->train.method;
    const std::vector<std::string> methods =
        !r.methods.empty() ? r.methods
                           : std::vector<std::string>{std::string(learn::to_string(fallback))};
    out = SweepPlan{.spec = spec,
                    .jobs = jobs_of(r, methods, params, *seeds),
                    .episodes = r.episodes.value_or(spec->train.episodes),
                    .db_dir = r.db_dir,
                    .parallel = r.jobs};
    return std::nullopt;
}

std::string shell_command(const SweepJob& job) {
    std::string line;
    for (const auto& a : job.argv) line += (line.empty() ? "" : " ") + quoted(a);
    return line;
}

std::optional<Refusal> survey_sweep(const SweepPlan& plan, SweepSurvey& out) {
    std::error_code ec;
    fs::create_directories(plan.db_dir, ec);
    if (ec || !fs::is_directory(plan.db_dir))
        return Refusal{fmt::format("cannot create the directory '{}'", plan.db_dir.string()),
                       Refusal::Kind::Data};
    out = {};
    for (const SweepJob& j : plan.jobs) {
        if (!fs::exists(j.db)) {
            out.todo.push_back(&j);
            continue;
        }
        const auto done = episodes_done(j, plan.spec->name);
        if (done && *done >= plan.episodes)
            ++out.finished;
        else
            out.unfinished.push_back({&j, done});
    }
    return std::nullopt;
}

int run_sweep_jobs(const SweepPlan& plan, const std::vector<const SweepJob*>& todo,
                   const std::function<bool()>& should_stop,
                   const std::function<void(const FinishedJob&)>& on_finished) {
    using Clock = std::chrono::steady_clock;
    struct Running {
        const SweepJob* job;
        std::unique_ptr<ChildProcess> child;
        Clock::time_point started;
    };
    std::deque<const SweepJob*> queue(todo.begin(), todo.end());
    std::vector<Running> running;
    int failed = 0;
    std::size_t finished = 0;
    while (!queue.empty() || !running.empty()) {
        // Stopped: the running children got the signal too; start no more.
        if (should_stop()) queue.clear();
        for (; !queue.empty() && int(running.size()) < plan.parallel; queue.pop_front())
            running.push_back({queue.front(),
                               std::make_unique<ChildProcess>(
                                   queue.front()->argv, ChildOptions{.log = queue.front()->log}),
                               Clock::now()});
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        for (auto it = running.begin(); it != running.end();) {
            if (it->child->running()) {
                ++it;
                continue;
            }
            const ExitStatus st = it->child->wait_status();
            // A run stopped with the sweep checkpointed (train exits 128 + the signal): its
            // database is kept, for --resume.
            const bool stopped = should_stop() && st.code > 128;
            if (st.code != 0 && !stopped) {
                ++failed;
                // A failed run leaves no half-written database to be taken for a result.
                std::error_code ec;
                fs::remove(it->job->db, ec);
            }
            on_finished({it->job, ++finished, todo.size(), st, stopped,
                         std::chrono::duration<double>(Clock::now() - it->started).count()});
            it = running.erase(it);
        }
    }
    return failed;
}

}  // namespace rookie
