#include "app/list_flags.hpp"

#include <fmt/format.h>

#include "app/refuse.hpp"
#include "base/number_list.hpp"

namespace rookie {

std::optional<SeedsAndGames> parse_seeds_and_games(std::string_view command,
                                                   const std::string& seeds,
                                                   const std::string& games) {
    const auto s = parse_number_list(seeds, 0, ~std::uint64_t{0} >> 1);
    if (!s || s->empty()) {
        (void)fail(command, ExitCode::Usage,
                   fmt::format("--seeds '{}': expected A-B or A,B,C", seeds));
        return std::nullopt;
    }
    const auto g = parse_number_list(games, 1, 10'000'000);
    if (!g || g->empty()) {
        (void)fail(
            command, ExitCode::Usage,
            fmt::format("--games '{}': expected counts from 1 to 10,000,000, ascending", games));
        return std::nullopt;
    }
    return SeedsAndGames{*s, std::vector<long>(g->begin(), g->end())};
}

}  // namespace rookie
