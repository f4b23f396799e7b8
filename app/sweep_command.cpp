// `rookie sweep`: a grid of methods x priors x hyper-parameters x seeds, each run an
// independent `rookie train` process writing its own database in --db-dir. `-j N` runs them
// here, N at a time; `--print-jobs` prints one command line per run instead, for GNU parallel
// or a Slurm job array (docs/learner.md). A run whose database exists is left alone (so an
// interrupted sweep continues where it stopped); `rookie report --db-dir DIR` merges them.

#include <unistd.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/interrupt.hpp"
#include "base/child_process.hpp"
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

struct Job {
    std::string name, experiment;
    std::vector<std::string> argv;
    fs::path db, log;
};

std::vector<std::string> split(std::string_view text, char sep) {
    std::vector<std::string> out;
    while (true) {
        const auto at = text.find(sep);
        out.emplace_back(text.substr(0, at));
        if (at == std::string_view::npos) return out;
        text.remove_prefix(at + 1);
    }
}

std::optional<std::uint64_t> number(std::string_view s) {
    if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string_view::npos)
        return std::nullopt;
    return std::stoull(std::string(s));
}

// "101-110" or "1,5,9": the seeds, or a one-line reason.
std::optional<std::vector<std::uint64_t>> parse_seeds(std::string_view text, std::string& why) {
    std::vector<std::uint64_t> out;
    for (const auto& part : split(text, ',')) {
        const auto dash = part.find('-');
        const auto a = number(std::string_view(part).substr(0, dash));
        const auto b =
            dash == std::string::npos ? a : number(std::string_view(part).substr(dash + 1));
        if (!a || !b || *b < *a || *b - *a >= 100'000) {
            why = fmt::format("--seeds '{}': expected A-B or A,B,C (for example 101-110)", text);
            return std::nullopt;
        }
        for (std::uint64_t s = *a; s <= *b; ++s) out.push_back(s);
    }
    return out;
}

// A --param NAME=V1,V2: the train flag and its values as given, or a reason.
std::optional<std::pair<std::string, std::vector<std::string>>> parse_param(const std::string& p,
                                                                            std::string& why) {
    const auto eq = p.find('=');
    const std::string name = p.substr(0, eq);
    const Param* known = nullptr;
    for (const Param& k : Params)
        if (k.name == name) known = &k;
    std::string names;
    for (const Param& k : Params) names += fmt::format("{}{}", names.empty() ? "" : ", ", k.name);
    if (!known || eq == std::string::npos) {
        why = fmt::format("--param '{}': expected NAME=V1,V2,... with NAME one of {}", p, names);
        return std::nullopt;
    }
    auto values = split(std::string_view(p).substr(eq + 1), ',');
    for (const auto& v : values) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end || !(x >= known->lo && x <= known->hi)) {
            why = fmt::format("--param {}: '{}' is not a number in [{}, {}]", name, v, known->lo,
                              known->hi);
            return std::nullopt;
        }
    }
    return std::pair{"--" + name, values};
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
    const SweepOptions& o) {
    return {{"--defender", o.defender},
            {"--size", o.size},
            {"--variant", o.variant},
            {"--baseline", o.baseline}};
}

std::string self_path() {
    std::error_code ec;
    const auto p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("rookie") : p.string();
}

// Every run of the grid, in order: method, prior, each parameter's values, seed.
std::vector<Job> jobs_of(
    const SweepOptions& o, const std::vector<std::string>& methods,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& params,
    const std::vector<std::uint64_t>& seeds) {
    // The parameter combinations: the product of every --param's values.
    std::vector<std::vector<std::pair<std::string, std::string>>> combos{{}};
    for (const auto& [flag, values] : params) {
        std::vector<std::vector<std::pair<std::string, std::string>>> next;
        for (const auto& c : combos)
            for (const auto& v : values) {
                auto d = c;
                d.emplace_back(flag, v);
                next.push_back(std::move(d));
            }
        combos = std::move(next);
    }
    const std::string exe = self_path();
    std::vector<Job> out;
    for (const auto& method : methods)
        for (const auto& prior : o.priors)
            for (const auto& combo : combos) {
                std::string experiment = fmt::format("{}-{}-{}", o.domain, method, prior);
                if (o.baseline == "flat") experiment += "-flat";
                for (const auto& [flag, v] : combo)
                    experiment += fmt::format("-{}{}", flag.substr(2), v);
                for (const std::uint64_t seed : seeds) {
                    Job j;
                    j.experiment = experiment;
                    j.name = fmt::format("{}-s{}", experiment, seed);
                    j.db = fs::path(o.db_dir) / (j.name + ".db");
                    j.log = fs::path(o.db_dir) / (j.name + ".log");
                    auto add = [&j](std::string flag, std::string value) {
                        j.argv.push_back(std::move(flag));
                        j.argv.push_back(std::move(value));
                    };
                    j.argv = {exe, "train", "--no-progress"};
                    add("--db", j.db.string());
                    add("--domain", o.domain);
                    add("--method", method);
                    add("--prior", prior);
                    add("--seed", std::to_string(seed));
                    add("--name", j.name);
                    add("--experiment", experiment);
                    if (o.episodes) add("--episodes", std::to_string(*o.episodes));
                    if (o.curve_every) add("--curve-every", std::to_string(*o.curve_every));
                    if (o.checkpoint_every)
                        add("--checkpoint-every", std::to_string(*o.checkpoint_every));
                    for (const auto& [flag, value] : environment_flags(o))
                        if (value) add(flag, *value);
                    for (const auto& [flag, v] : combo) j.argv.insert(j.argv.end(), {flag, v});
                    out.push_back(std::move(j));
                }
            }
    return out;
}

// How far the run in an existing database got: its episodes, or nullopt when the file holds
// no such policy (or cannot be read).
std::optional<long> episodes_done(const Job& j, std::string_view domain) {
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

// The runs, `jobs` at a time; each one's output in its log. Returns the number that failed.
int run_jobs(const std::vector<Job>& todo, int jobs, bool quiet) {
    struct Running {
        const Job* job;
        std::unique_ptr<ChildProcess> child;
        std::chrono::steady_clock::time_point started;
    };
    std::deque<const Job*> queue;
    for (const auto& j : todo) queue.push_back(&j);
    std::vector<Running> running;
    int failed = 0, finished = 0;
    while (!queue.empty() || !running.empty()) {
        // Stopped: the running children got the signal too (app/interrupt.hpp); start no more.
        if (InterruptGuard::interrupted()) queue.clear();
        while (!queue.empty() && int(running.size()) < jobs) {
            const Job* j = queue.front();
            queue.pop_front();
            running.push_back({j,
                               std::make_unique<ChildProcess>(j->argv, ChildOptions{.log = j->log}),
                               std::chrono::steady_clock::now()});
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        for (auto it = running.begin(); it != running.end();) {
            if (it->child->running()) {
                ++it;
                continue;
            }
            const ExitStatus st = it->child->wait_status();
            ++finished;
            const double secs =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - it->started)
                    .count();
            // A run stopped with the sweep checkpointed (train exits 128 + the signal): its
            // database is kept, for --resume.
            const bool stopped = InterruptGuard::interrupted() && st.code > 128;
            if (st.code != 0 && !stopped) {
                ++failed;
                // A failed run leaves no half-written database to be taken for a result.
                std::error_code ec;
                fs::remove(it->job->db, ec);
            }
            if (!quiet || st.code != 0)
                fmt::print(stderr, "rookie sweep: [{}/{}] {} {} ({:.1f} s){}\n", finished,
                           todo.size(), it->job->name,
                           st.code == 0 ? "done"
                           : stopped    ? "stopped"
                                        : "FAILED",
                           secs,
                           st.code == 0 ? "" : fmt::format("; see {}", it->job->log.string()));
            it = running.erase(it);
        }
    }
    return failed;
}

}  // namespace

int run_sweep(const SweepOptions& o) {
    auto refuse = [](const std::string& why) {
        fmt::print(stderr, "rookie sweep: {}\n", why);
        return code(ExitCode::Usage);
    };
    const DomainSpec* spec = find_domain(o.domain);
    if (!spec) return refuse(fmt::format("unknown domain '{}'", o.domain));
    std::string why;
    const auto seeds = parse_seeds(o.seeds, why);
    if (!seeds) return refuse(why);
    std::vector<std::pair<std::string, std::vector<std::string>>> params;
    for (const auto& p : o.params) {
        auto parsed = parse_param(p, why);
        if (!parsed) return refuse(why);
        params.push_back(std::move(*parsed));
    }
    EnvironmentOptions env{
        .defender = o.defender, .size = o.size, .variant = o.variant, .flat = o.baseline == "flat"};
    std::vector<std::string> given;
    for (const auto& [flag, value] : environment_flags(o))
        if (value) given.push_back(flag);
    if (auto misplaced = misplaced_option(*spec, given)) return refuse(*misplaced);
    if (env.flat && !spec->flat_baseline)
        return refuse(
            fmt::format("--baseline flat is for the grid and taxi domains, not {}", spec->name));
    if (const auto parsed = spec->parse_environment(env); !parsed) return refuse(parsed.error());
    // The default method is train's: the domain's, one-step for the flat baseline.
    const std::vector<std::string> methods =
        !o.methods.empty() ? o.methods
        : env.flat ? std::vector<std::string>{std::string(learn::to_string(learn::Method::OneStep))}
                   : std::vector<std::string>{std::string(learn::to_string(spec->train.method))};

    const std::vector<Job> all = jobs_of(o, methods, params, *seeds);
    if (o.print_jobs) {
        for (const Job& j : all) {
            std::string line;
            for (const auto& a : j.argv) line += (line.empty() ? "" : " ") + quoted(a);
            fmt::print("{}\n", line);
        }
        return code(ExitCode::Success);
    }
    std::error_code ec;
    fs::create_directories(o.db_dir, ec);
    if (ec || !fs::is_directory(o.db_dir)) {
        fmt::print(stderr, "rookie sweep: cannot create the directory '{}'\n", o.db_dir);
        return code(ExitCode::Data);
    }
    // A database that is there is never touched: a finished run is skipped, anything else
    // (an interrupted run, another file) is reported and left for the user to remove.
    const long wanted = o.episodes.value_or(spec->train.episodes);
    std::vector<Job> todo;
    std::size_t unfinished = 0;
    for (const Job& j : all) {
        if (!fs::exists(j.db)) {
            todo.push_back(j);
            continue;
        }
        const auto done = episodes_done(j, spec->name);
        if (done && *done >= wanted) continue;
        ++unfinished;
        fmt::print(stderr, "rookie sweep: {} {}: left as it is (remove it to run it again)\n",
                   j.db.string(),
                   done ? fmt::format("holds an unfinished run ({} of {} episodes)", *done, wanted)
                        : fmt::format("does not hold the run '{}'", j.name));
    }
    const InterruptGuard guard;
    const int failed = run_jobs(todo, o.jobs, o.quiet);
    if (guard.interrupted()) {
        fmt::print(stderr,
                   "rookie sweep: interrupted; the runs stopped with a checkpoint in "
                   "their databases (rookie train --resume --db FILE finishes one)\n");
        return guard.exit_code();
    }
    const std::size_t there = all.size() - todo.size() - unfinished;
    fmt::print(
        "{} runs: {} trained, {} already done, {} left unfinished, {} failed; databases in "
        "{}\n",
        all.size(), todo.size() - std::size_t(failed), there, unfinished, failed, o.db_dir);
    return code(failed || unfinished ? ExitCode::Failure : ExitCode::Success);
}

}  // namespace rookie
