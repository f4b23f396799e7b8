#pragma once
// Lists of whole numbers as a command line gives them: "101-110", "4,8,12", or both mixed
// ("1-3,7"). `rookie sweep --seeds` and `rookie report --sizes` read them.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace rookie {

/// The numbers of `text` in the order given, each within [lo, hi] and at most 100,000 of them;
/// nullopt when a part is not a number or a range A-B with A <= B.
std::optional<std::vector<std::uint64_t>> parse_number_list(std::string_view text, std::uint64_t lo,
                                                            std::uint64_t hi);

}  // namespace rookie
