#pragma once
// --seeds and --games as the r-space experiments take them (`rspace ablate`, `rspace refine`).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rookie {

struct SeedsAndGames {
    std::vector<std::uint64_t> seeds;  // A-B or A,B,C
    std::vector<long> games;           // counts from 1 to 10,000,000
};

/// Both lists parsed; nullopt after printing the command's one-line refusal on stderr.
[[nodiscard]] std::optional<SeedsAndGames> parse_seeds_and_games(std::string_view command,
                                                                 const std::string& seeds,
                                                                 const std::string& games);

}  // namespace rookie
