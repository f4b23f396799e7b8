#pragma once
// The deep-RL baseline of the demo: DQN on the board through the Python module
// (`python3 -m rookie.dqn`, docs/python.md), five runs of 1,000 games on the seeds 101-105, one
// after the other on one core, each stored in the demo's database; its figures read back from
// each run's JSON line.

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/result.hpp"
#include "experiments/paper.hpp"

namespace rookie {

inline constexpr int DqnSeeds = 5;
inline constexpr int DqnGames = 1000;

/// One DQN run's figures, from its JSON.
struct DqnRun {
    std::uint64_t seed = 0;
    double mean = NAN, draw = NAN, seconds = NAN;
    long looping = 0, mates = 0;  // forced-draw and mated starts of the last checkpoint
    std::array<std::optional<long>, paper::Marks.size()> reached{};  // games to each mark
};

struct DqnFigures {
    std::vector<DqnRun> runs;
    std::string skipped;  // why the baseline did not run, if it did not
};

/// The run of `seed` from the JSON line `python3 -m rookie.dqn --json` ends with; the reason
/// when it is not such a line.
[[nodiscard]] Result<DqnRun> read_dqn_run(std::uint64_t seed, const std::string& json_line);

/// The DqnSeeds runs from `first_seed`, stored in `db` as demo-dqn-s<seed>, with the module
/// beside this binary (build/python); `skipped` says why when it is not there or a run failed.
[[nodiscard]] DqnFigures run_dqn_baseline(const std::filesystem::path& db,
                                          std::uint64_t first_seed);

}  // namespace rookie
