#pragma once
// Opening rookie's database file: identification, validation, schema versions and migrations.
//
// A rookie file carries PRAGMA application_id = ApplicationId and PRAGMA user_version = the
// schema version. Before anything is written, a file is inspected through a read-only
// connection, and refused (StoreError, the file untouched) when it is not SQLite, is corrupt,
// belongs to another application, or has a newer schema than this build knows. An older schema
// is migrated in one transaction. docs/schema.md documents every table.

#include <cstdint>
#include <filesystem>
#include <optional>

#include "store/database.hpp"

namespace rookie::store {

inline constexpr std::int32_t ApplicationId = 0x726F6F6B;  // "rook"
inline constexpr int SchemaVersion = 11;

/// The database path: `flag` if given, else $ROOKIE_DB, else "rookie.db".
[[nodiscard]] std::filesystem::path database_path(const std::optional<std::string>& flag);

/// Opens an existing rookie database read-only; nullopt when the file does not exist.
/// Throws StoreError when the file is refused.
[[nodiscard]] std::optional<Database> open_for_reading(const std::filesystem::path& path);

/// Opens (creating if needed) a rookie database for writing, in WAL mode, migrated to the
/// current schema. Throws StoreError when the file is refused; a refused file is not modified.
[[nodiscard]] Database open_for_writing(const std::filesystem::path& path);

}  // namespace rookie::store
