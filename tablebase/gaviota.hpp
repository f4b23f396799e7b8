#pragma once
// Cross-check against the Gaviota tablebases (an independent KRK DTM table, libgaviotatb).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tablebase/tablebase.hpp"

namespace rookie {

struct GaviotaDisagreement {
    std::uint32_t index = 0;
    std::string ours;  // "mate in 12", "draw", "checkmated"
    std::string gaviota;
};

struct GaviotaComparison {
    long compared = 0;
    long disagreements = 0;
    std::vector<GaviotaDisagreement> first;  // the first few, in index order
};

/// Probes Gaviota's KRK table in `directory` (e.g. /usr/share/gaviotatb/gtb4) for every legal
/// position and compares with `tb`. Throws std::runtime_error when the tables cannot be used.
[[nodiscard]] GaviotaComparison compare_with_gaviota(const Tablebase& tb,
                                                     const std::string& directory,
                                                     std::size_t keep = 10);

}  // namespace rookie
