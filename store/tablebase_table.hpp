#pragma once
// The stored KRK tablebase: a metadata row and 8,192 blocks of 64 bytes (see docs/schema.md).

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "store/database.hpp"

namespace rookie::store {

struct StoredTablebase {
    std::vector<std::uint8_t> values;  // one byte per index slot, as tablebase/ defines them
    std::string built_at;              // UTC, ISO 8601
    double build_seconds = 0;
};

/// Replaces the stored tablebase in one transaction. `interrupt`, if given, runs inside the
/// transaction halfway through the blocks (tests throw from it to interrupt a write).
void write_tablebase(Database& db, std::span<const std::uint8_t> values, double build_seconds,
                     const std::function<void()>& interrupt = {});

/// The stored tablebase, or nullopt when the database holds none.
[[nodiscard]] std::optional<StoredTablebase> read_tablebase(Database& db);

}  // namespace rookie::store
