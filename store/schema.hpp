#pragma once
// The SQL of each schema version (internal to store/).

#include <string>
#include <vector>

namespace rookie::store::detail {

/// migrations()[v] brings a database from schema version v to v + 1 (v = 0: a new file).
[[nodiscard]] const std::vector<std::string>& migrations();

}  // namespace rookie::store::detail
