#include "experiments/tablebase_source.hpp"

#include <chrono>

#include <fmt/format.h>

#include "store/rookie_db.hpp"
#include "store/sized_tablebase_table.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

Tablebase load_tablebase(const std::filesystem::path& path, bool quiet) {
    if (auto db = store::open_for_reading(path)) {
        if (auto stored = store::read_tablebase(*db)) return Tablebase(std::move(stored->values));
    }
    const auto start = std::chrono::steady_clock::now();
    Tablebase tb = build_tablebase();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!quiet)
        fmt::print(stderr,
                   "rookie: no tablebase in '{}'; built one in memory ({:.1f} ms). "
                   "'rookie tablebase build' stores it.\n",
                   path.string(), ms);
    return tb;
}

sized::SizedTablebase load_sized_tablebase(const std::filesystem::path& path, int size,
                                           bool quiet) {
    if (auto db = store::open_for_reading(path)) {
        if (auto stored = store::read_sized_tablebase(*db, size))
            return sized::SizedTablebase(size, std::move(stored->white), std::move(stored->black));
    }
    const auto start = std::chrono::steady_clock::now();
    sized::SizedTablebase tb = sized::build_sized_tablebase(size);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!quiet)
        fmt::print(stderr,
                   "rookie: no {0}x{0} tablebase in '{1}'; built one in memory ({2:.1f} ms). "
                   "'rookie tablebase build --size {0}' stores it.\n",
                   size, path.string(), ms);
    return tb;
}

}  // namespace rookie
