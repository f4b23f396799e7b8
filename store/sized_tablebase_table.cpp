#include "store/sized_tablebase_table.hpp"

#include <fmt/format.h>

#include "store/policy_table.hpp"

namespace rookie::store {

namespace {

constexpr const char* Format = "dense-blob-v1";

std::size_t values_per_side(int size) {
    const auto cells = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
    return cells * cells * cells;
}

// A reader does not migrate: a file older than schema 6 has no sized tables.
bool has_sized_tables(Database& db) {
    return db.query_int("PRAGMA user_version") >= 6;
}

}  // namespace

void write_sized_tablebase(Database& db, int size, std::span<const std::uint8_t> white,
                           std::span<const std::uint8_t> black, double build_seconds) {
    if (white.size() != values_per_side(size) || black.size() != white.size())
        throw StoreError(0, fmt::format("a {0}x{0} tablebase has {1} values per side, not {2}",
                                        size, values_per_side(size), white.size()));
    Transaction tx(db);
    db.prepare("DELETE FROM sized_tablebase WHERE size = ?").bind(1, std::int64_t{size}).run();
    db.prepare(
          "INSERT INTO sized_tablebase (size, format, built_at, build_seconds, white, black) "
          "VALUES (?, ?, ?, ?, ?, ?)")
        .bind(1, std::int64_t{size})
        .bind(2, std::string_view(Format))
        .bind(3, std::string_view(utc_now()))
        .bind(4, build_seconds)
        .bind_blob(5, white)
        .bind_blob(6, black)
        .run();
    tx.commit();
}

std::optional<StoredSizedTablebase> read_sized_tablebase(Database& db, int size) {
    if (!has_sized_tables(db)) return std::nullopt;
    auto row = db.prepare(
        "SELECT format, built_at, build_seconds, white, black FROM sized_tablebase WHERE size = ?");
    row.bind(1, std::int64_t{size});
    if (!row.step()) return std::nullopt;
    const std::string where = fmt::format("database '{}': ", db.path().string());
    if (row.column_text(0) != Format)
        throw StoreError(0, where + fmt::format("{0}x{0} tablebase format '{1}' is unknown", size,
                                                row.column_text(0)));
    StoredSizedTablebase out{size, row.column_blob(3), row.column_blob(4), row.column_text(1),
                             row.column_double(2)};
    if (out.white.size() != values_per_side(size) || out.black.size() != values_per_side(size))
        throw StoreError(0, where + fmt::format("the {0}x{0} tablebase is damaged ({1} and {2} "
                                                "values, expected {3} per side)",
                                                size, out.white.size(), out.black.size(),
                                                values_per_side(size)));
    return out;
}

std::vector<int> stored_sizes(Database& db) {
    std::vector<int> out;
    if (!has_sized_tables(db)) return out;
    auto rows = db.prepare("SELECT size FROM sized_tablebase ORDER BY size");
    while (rows.step()) out.push_back(static_cast<int>(rows.column_int(0)));
    return out;
}

}  // namespace rookie::store
