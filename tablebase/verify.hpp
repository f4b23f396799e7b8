#pragma once
// Self-checks of a tablebase, independent of how it was built.

#include <istream>
#include <string>
#include <vector>

#include "tablebase/tablebase.hpp"

namespace rookie {

struct VerifyReport {
    long checked = 0;
    long errors = 0;
    std::vector<std::string> first;  // the first few errors, each with its FEN
};

/// The Bellman conditions at every legal position:
///  - white to move, mate in n: some move reaches a black loss in n-1, none a shorter one;
///  - black to move, checkmated: no legal move and in check; drawn: stalemated or can take
///    the rook; otherwise lost in n = the largest value over its replies;
///  - every value is invariant under the 8 symmetries, and illegal slots are marked illegal.
[[nodiscard]] VerifyReport check_consistency(const Tablebase& tb, std::size_t keep = 10);

/// Agreement with the UCI krkopt data set ("wkf,wkr,wrf,wrr,bkf,bkr,class" rows, black to
/// move, class "draw", "zero", "one", ..., "sixteen"), row by row.
[[nodiscard]] VerifyReport check_krkopt(const Tablebase& tb, std::istream& rows,
                                        std::size_t keep = 10);

}  // namespace rookie
