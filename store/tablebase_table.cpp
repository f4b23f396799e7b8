#include "store/tablebase_table.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>

#include <fmt/format.h>

#include "store/policy_table.hpp"

namespace rookie::store {

namespace {

constexpr std::size_t Slots = 524288;  // one byte per slot of board/index.hpp's index
constexpr std::size_t BlockSize = 64;  // the black-king squares of one (stm, wk, wr)
constexpr std::size_t Blocks = Slots / BlockSize;
constexpr const char* Format = "dense-index-blocks-v1";

}  // namespace

void write_tablebase(Database& db, std::span<const std::uint8_t> values, double build_seconds,
                     const std::function<void()>& interrupt) {
    if (values.size() != Slots)
        throw StoreError(0,
                         fmt::format("tablebase has {} slots, expected {}", values.size(), Slots));
    Transaction tx(db);
    db.exec("DELETE FROM tablebase; DELETE FROM tablebase_block;");
    db.prepare("INSERT INTO tablebase (id, format, built_at, build_seconds) VALUES (1, ?, ?, ?)")
        .bind(1, std::string_view(Format))
        .bind(2, std::string_view(utc_now()))
        .bind(3, build_seconds)
        .run();
    auto insert = db.prepare("INSERT INTO tablebase_block (block, data) VALUES (?, ?)");
    for (std::size_t b = 0; b < Blocks; ++b) {
        insert.bind(1, static_cast<std::int64_t>(b))
            .bind_blob(2, values.subspan(b * BlockSize, BlockSize))
            .run();
        if (b == Blocks / 2 && interrupt) interrupt();
    }
    tx.commit();
}

std::optional<StoredTablebase> read_tablebase(Database& db) {
    auto meta = db.prepare("SELECT format, built_at, build_seconds FROM tablebase WHERE id = 1");
    if (!meta.step()) return std::nullopt;
    const std::string where = fmt::format("database '{}': ", db.path().string());
    if (meta.column_text(0) != Format)
        throw StoreError(
            0, where + fmt::format("tablebase format '{}' is unknown", meta.column_text(0)));
    StoredTablebase out{std::vector<std::uint8_t>(Slots), meta.column_text(1),
                        meta.column_double(2)};
    auto blocks = db.prepare("SELECT block, data FROM tablebase_block ORDER BY block");
    std::size_t expected = 0;
    while (blocks.step()) {
        const auto data = blocks.column_blob(1);
        if (blocks.column_int(0) != static_cast<std::int64_t>(expected) || data.size() != BlockSize)
            throw StoreError(0, where + fmt::format("tablebase block {} is damaged", expected));
        std::copy(data.begin(), data.end(),
                  out.values.begin() + static_cast<std::ptrdiff_t>(expected * BlockSize));
        ++expected;
    }
    if (expected != Blocks)
        throw StoreError(
            0, where + fmt::format("tablebase has {} of its {} blocks", expected, Blocks));
    return out;
}

}  // namespace rookie::store
