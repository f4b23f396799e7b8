#pragma once
// Where commands get the tablebase: the database if it holds one, else built in memory.

#include <filesystem>
#include <optional>
#include <string>

#include "tablebase/tablebase.hpp"

namespace rookie {

/// The stored tablebase of the database at `path`, or (when the file is missing or holds no
/// tablebase) one built in memory, saying so on stderr unless `quiet`. Throws
/// store::StoreError when the file is refused.
[[nodiscard]] Tablebase load_tablebase(const std::filesystem::path& path, bool quiet);

}  // namespace rookie
