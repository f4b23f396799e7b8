#pragma once
// The stored KRK tablebases of the other board sizes: one row per size n (3..16 but 8, which
// keeps its own tables), with the white-to-move and black-to-move values as one blob each, in
// the dense index of tablebase/sized_tablebase.hpp (see docs/schema.md).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "store/database.hpp"

namespace rookie::store {

struct StoredSizedTablebase {
    int size = 0;
    std::vector<std::uint8_t> white, black;  // n^6 bytes each
    std::string built_at;                    // UTC, ISO 8601
    double build_seconds = 0;
};

/// Replaces the stored table of one size in one transaction.
void write_sized_tablebase(Database& db, int size, std::span<const std::uint8_t> white,
                           std::span<const std::uint8_t> black, double build_seconds);

/// The stored table of a size, or nullopt when the database holds none.
[[nodiscard]] std::optional<StoredSizedTablebase> read_sized_tablebase(Database& db, int size);

/// The sizes stored, ascending.
[[nodiscard]] std::vector<int> stored_sizes(Database& db);

}  // namespace rookie::store
