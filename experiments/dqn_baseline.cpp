#include "experiments/dqn_baseline.hpp"

#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/child_process.hpp"

namespace rookie {

namespace {

using paper::Marks;

// The last non-empty line of a program's output.
std::string last_line(const std::string& text) {
    const auto end = text.find_last_not_of("\n");
    if (end == std::string::npos) return "";
    const auto start = text.rfind('\n', end);
    return text.substr(start == std::string::npos ? 0 : start + 1,
                       end - (start == std::string::npos ? 0 : start + 1) + 1);
}

// The run's figures from its parsed JSON (the fields docs/python.md lists for rookie.dqn).
DqnRun figures_of(std::uint64_t seed, const nlohmann::json& j) {
    DqnRun run{.seed = seed};
    run.mean = j.at("exact_mean_white_moves").is_null()
                   ? NAN
                   : j.at("exact_mean_white_moves").get<double>();
    run.draw = j.at("draw_probability").get<double>();
    run.seconds = j.at("seconds").get<double>();
    run.looping = j.at("curve").back().at("forced_draw_starts").get<long>();
    run.mates = j.at("curve").back().at("mates").get<long>();
    // Games to a mark: the first checkpoint at or below it, drawing from almost no start.
    for (const auto& point : j.at("curve"))
        for (std::size_t k = 0; k < Marks.size(); ++k)
            if (!run.reached[k] && !point.at("exact_mean_white_moves").is_null() &&
                point.at("exact_mean_white_moves").get<double>() <= Marks[k] &&
                point.at("draw_probability").get<double>() <= paper::MarkMaxDraw)
                run.reached[k] = point.at("games").get<long>();
    return run;
}

}  // namespace

Result<DqnRun> read_dqn_run(std::uint64_t seed, const std::string& json_line) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(json_line);
    } catch (const nlohmann::json::exception& e) {
        return Error{
            fmt::format("python3 -m rookie.dqn --seed {}: unreadable JSON: {}", seed, e.what())};
    }
    return figures_of(seed, j);
}

DqnFigures run_dqn_baseline(const std::filesystem::path& db, std::uint64_t first_seed) {
    DqnFigures f;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    const auto module = exe.parent_path() / "python";
    if (ec || !std::filesystem::exists(module / "rookie" / "__init__.py")) {
        f.skipped = fmt::format(
            "the Python module is not built beside the binary ('{}'; make "
            "build builds it)",
            module.string());
        return f;
    }
    const std::string python = "/usr/bin/python3";
    for (int i = 0; i < DqnSeeds; ++i) {
        const std::uint64_t seed = first_seed + std::uint64_t(i);
        const CommandResult r = run_program(
            {python, "-m", "rookie.dqn", "--games", std::to_string(DqnGames), "--seed",
             std::to_string(seed), "--threads", "1", "--db", db.string(), "--name",
             fmt::format("demo-dqn-s{}", seed), "--json"},
            {}, NoTimeout, {"PYTHONPATH=" + module.string(), "PYTHONDONTWRITEBYTECODE=1"});
        const std::string last = last_line(r.out);
        if (r.exit_code != 0 || !last.starts_with('{')) {
            f.skipped = fmt::format("python3 -m rookie.dqn --seed {} failed (exit {}): {}", seed,
                                    r.exit_code, last_line(r.err));
            return f;
        }
        const auto run = read_dqn_run(seed, last);
        if (!run) {
            f.skipped = run.error();
            return f;
        }
        f.runs.push_back(*run);
    }
    return f;
}

}  // namespace rookie
