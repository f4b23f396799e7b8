#include "store/rookie_db.hpp"

#include <sqlite3.h>

#include <fmt/format.h>
#include <cstdlib>

#include "store/schema.hpp"

namespace rookie::store {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const fs::path& path, const std::string& why) {
    throw StoreError(0, fmt::format("database '{}': {}", path.string(), why));
}

struct Inspection {
    bool fresh = false;  // an empty file: no tables, no application id
    int version = 0;
};

// Everything rookie must know about a file before it writes to it, learnt read-only.
Inspection inspect(const fs::path& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) refuse(path, "is a directory");
    Inspection result;
    try {
        Database db(path, OpenMode::ReadOnly);
        // Reading the header fails on a file that is not SQLite.
        static_cast<void>(db.query_int("PRAGMA schema_version"));
        const auto app = static_cast<std::int32_t>(db.query_int("PRAGMA application_id"));
        const auto tables = db.query_int("SELECT count(*) FROM sqlite_master");
        if (app != ApplicationId) {
            if (app != 0)
                refuse(path, fmt::format("belongs to another application (application_id "
                                         "0x{:08x}, rookie's is 0x{:08x})",
                                         static_cast<std::uint32_t>(app),
                                         static_cast<std::uint32_t>(ApplicationId)));
            if (tables > 0)
                refuse(path,
                       "is a SQLite database of another application (it has tables but "
                       "no rookie application_id)");
            result.fresh = true;
            return result;
        }
        result.version = static_cast<int>(db.query_int("PRAGMA user_version"));
        if (result.version > SchemaVersion)
            refuse(path, fmt::format("has schema version {}, newer than this rookie's {}; "
                                     "use a newer rookie",
                                     result.version, SchemaVersion));
        if (result.version < 0)  // user_version is any 32-bit integer; no rookie writes these
            refuse(path,
                   fmt::format("has schema version {}, which no rookie writes", result.version));
        auto check = db.prepare("PRAGMA quick_check(1)");
        if (check.step() && check.column_text(0) != "ok") {
            // SQLite's report starts with a "*** in database main ***" header line; keep the
            // first line that says what is wrong, so the message stays one line.
            std::string report = check.column_text(0), first;
            for (std::size_t at = 0;
                 at < report.size() && (first.empty() || first.rfind("***", 0) == 0);) {
                const std::size_t nl = report.find('\n', at);
                first = report.substr(at, nl == std::string::npos ? std::string::npos : nl - at);
                at = nl == std::string::npos ? report.size() : nl + 1;
            }
            refuse(path, "is corrupt: " + first);
        }
    } catch (const StoreError& e) {
        if (e.sqlite_code() == 0) throw;
        const int primary = e.sqlite_code() & 0xFF;
        if (primary == SQLITE_NOTADB) refuse(path, "not a SQLite database");
        if (primary == SQLITE_CORRUPT) refuse(path, "is corrupt");
        if (primary == SQLITE_CANTOPEN) refuse(path, "cannot be opened");
        refuse(path, e.what());
    }
    return result;
}

}  // namespace

fs::path database_path(const std::optional<std::string>& flag) {
    if (flag && !flag->empty()) return *flag;
    if (const char* env = std::getenv("ROOKIE_DB"); env && *env) return env;
    return "rookie.db";
}

std::optional<Database> open_for_reading(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return std::nullopt;
    const Inspection info = inspect(path);
    if (info.fresh) return std::nullopt;  // an empty file holds nothing to read
    return Database(path, OpenMode::ReadOnly);
}

Database open_for_writing(const fs::path& path) {
    std::error_code ec;
    const bool exists = fs::exists(path, ec);
    Inspection info;
    if (exists) {
        info = inspect(path);
    } else {
        const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
        if (!fs::is_directory(dir, ec))
            refuse(path, fmt::format("directory '{}' does not exist", dir.string()));
        info.fresh = true;
    }
    try {
        Database db(path, exists ? OpenMode::ReadWrite : OpenMode::ReadWriteCreate);
        // SQLite opens a file it may not write read-only without a word; say so now, before
        // the command does its work, not at its first write.
        if (sqlite3_db_readonly(db.handle(), "main") == 1)
            refuse(path, "is read-only (no permission to write it)");
        // Migrate before turning WAL on: a migration that fails rolls back to the bytes the
        // file had, but switching the journal mode rewrites the header at once.
        if (info.version < SchemaVersion) {
            const auto& steps = detail::migrations();
            Transaction tx(db);
            for (int v = info.version; v < SchemaVersion; ++v)
                db.exec(steps[static_cast<std::size_t>(v)]);
            db.exec(fmt::format("PRAGMA application_id = {}", ApplicationId));
            db.exec(fmt::format("PRAGMA user_version = {}", SchemaVersion));
            tx.commit();
        }
        db.exec("PRAGMA journal_mode = WAL");
        db.exec("PRAGMA synchronous = NORMAL");
        return db;
    } catch (const StoreError& e) {
        if (e.sqlite_code() == 0) throw;
        refuse(path, e.what());
    }
}

}  // namespace rookie::store
