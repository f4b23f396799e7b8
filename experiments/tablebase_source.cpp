#include "experiments/tablebase_source.hpp"

#include <chrono>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "store/rookie_db.hpp"
#include "store/sized_tablebase_table.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

namespace {

// The table `read` finds in the file; else the one `build` makes, in memory, said on stderr
// unless quiet: `what` is missing, how long the build took, and `store` would keep it.
template <class Table, class Read, class Build>
Table stored_or_built(const std::filesystem::path& path, bool quiet, std::string_view what,
                      std::string_view store, Read read, Build build) {
    if (auto db = store::open_for_reading(path)) {
        if (std::optional<Table> stored = read(*db)) return std::move(*stored);
    }
    const auto start = std::chrono::steady_clock::now();
    Table tb = build();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!quiet)
        fmt::print(stderr,
                   "rookie: no {} in '{}'; built one in memory ({:.1f} ms). '{}' stores it.\n",
                   what, path.string(), ms, store);
    return tb;
}

}  // namespace

Tablebase load_tablebase(const std::filesystem::path& path, bool quiet) {
    return stored_or_built<Tablebase>(
        path, quiet, "tablebase", "rookie tablebase build",
        [](store::Database& db) -> std::optional<Tablebase> {
            if (auto stored = store::read_tablebase(db))
                return Tablebase(std::move(stored->values));
            return std::nullopt;
        },
        [] { return build_tablebase(); });
}

sized::SizedTablebase load_sized_tablebase(const std::filesystem::path& path, int size,
                                           bool quiet) {
    return stored_or_built<sized::SizedTablebase>(
        path, quiet, fmt::format("{0}x{0} tablebase", size),
        fmt::format("rookie tablebase build --size {}", size),
        [size](store::Database& db) -> std::optional<sized::SizedTablebase> {
            if (auto stored = store::read_sized_tablebase(db, size))
                return sized::SizedTablebase(size, std::move(stored->white),
                                             std::move(stored->black));
            return std::nullopt;
        },
        [size] { return sized::build_sized_tablebase(size); });
}

}  // namespace rookie
