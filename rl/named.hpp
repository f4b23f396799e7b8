#pragma once
// A named, documented unit of an r-space (a relation or an r-action), as `explain`, the docs
// and the r-space's fingerprint (rl/fingerprint.hpp) read it. The grid's and the taxi's tables
// are arrays of these.

#include <string_view>

namespace rookie::learn {

struct Named {
    std::string_view name;
    std::string_view meaning;
};

}  // namespace rookie::learn
