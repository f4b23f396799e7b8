#pragma once
// Where commands get the tablebase: the database if it holds one, else built in memory.

#include <filesystem>
#include <optional>
#include <string>

#include "tablebase/sized_tablebase.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie {

/// The stored tablebase of the database at `path`, or (when the file is missing or holds no
/// tablebase) one built in memory, saying so on stderr unless `quiet`. Throws
/// store::StoreError when the file is refused.
[[nodiscard]] Tablebase load_tablebase(const std::filesystem::path& path, bool quiet);

/// The same for an n x n board (n != 8): the stored table of that size, or one built in memory.
[[nodiscard]] sized::SizedTablebase load_sized_tablebase(const std::filesystem::path& path,
                                                         int size, bool quiet);

}  // namespace rookie
