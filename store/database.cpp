#include "store/database.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <utility>

namespace rookie::store {

namespace {

[[noreturn]] void fail(sqlite3* db, int code, std::string_view what) {
    const char* message = db ? sqlite3_errmsg(db) : sqlite3_errstr(code);
    throw StoreError(code, std::string(what) + ": " + message);
}

void check(sqlite3* db, int code, std::string_view what) {
    if (code != SQLITE_OK) fail(db, code, what);
}

// For tests only (tests/test_robustness.cpp, docs/robustness.md): when the environment variable
// ROOKIE_TEST_PAUSE_IN_WRITE names a file, every write transaction, just before its COMMIT,
// creates that file and sleeps 60 s, so that a test can see the file and kill the process
// provably inside the transaction. Nothing else sets or reads it; never set it otherwise.
void pause_in_write_for_tests() {
    const char* marker = std::getenv("ROOKIE_TEST_PAUSE_IN_WRITE");
    if (marker == nullptr || *marker == '\0') return;
    if (std::FILE* f = std::fopen(marker, "w")) std::fclose(f);
    std::this_thread::sleep_for(std::chrono::seconds(60));
}

}  // namespace

Database::Database(const std::filesystem::path& path, OpenMode mode)
    : path_(path), read_only_(mode == OpenMode::ReadOnly) {
    int flags = SQLITE_OPEN_NOMUTEX;
    switch (mode) {
        case OpenMode::ReadOnly:
            flags |= SQLITE_OPEN_READONLY;
            break;
        case OpenMode::ReadWrite:
            flags |= SQLITE_OPEN_READWRITE;
            break;
        case OpenMode::ReadWriteCreate:
            flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
            break;
    }
    const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
        const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
        sqlite3_close(db_);
        db_ = nullptr;
        throw StoreError(rc, "cannot open: " + message);
    }
    sqlite3_extended_result_codes(db_, 1);
    // Wait for other writers instead of failing with "database is locked".
    sqlite3_busy_timeout(db_, 10'000);
}

Database::~Database() {
    sqlite3_close_v2(db_);
}

Database::Database(Database&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)),
      path_(std::move(other.path_)),
      read_only_(other.read_only_) {}

Database& Database::operator=(Database&& other) noexcept {
    if (this != &other) {
        sqlite3_close_v2(db_);
        db_ = std::exchange(other.db_, nullptr);
        path_ = std::move(other.path_);
        read_only_ = other.read_only_;
    }
    return *this;
}

void Database::exec(std::string_view sql) {
    char* error = nullptr;
    const std::string text(sql);
    const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &error);
    if (rc != SQLITE_OK) {
        const std::string message = error ? error : sqlite3_errstr(rc);
        sqlite3_free(error);
        throw StoreError(rc, message);
    }
}

Statement Database::prepare(std::string_view sql) {
    return Statement(*this, sql);
}

std::int64_t Database::query_int(std::string_view sql) {
    Statement s(*this, sql);
    if (!s.step()) throw StoreError(0, "no row from: " + std::string(sql));
    return s.column_int(0);
}

Statement::Statement(Database& db, std::string_view sql) : db_(db.handle()) {
    check(db_, sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr),
          "prepare");
}

Statement::~Statement() {
    sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& other) noexcept
    : stmt_(std::exchange(other.stmt_, nullptr)), db_(other.db_) {}

Statement& Statement::bind(int i, std::int64_t v) {
    check(db_, sqlite3_bind_int64(stmt_, i, v), "bind");
    return *this;
}
Statement& Statement::bind(int i, double v) {
    check(db_, sqlite3_bind_double(stmt_, i, v), "bind");
    return *this;
}
Statement& Statement::bind(int i, std::string_view v) {
    check(db_, sqlite3_bind_text64(stmt_, i, v.data(), v.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
          "bind");
    return *this;
}
Statement& Statement::bind_blob(int i, std::span<const std::uint8_t> v) {
    check(db_, sqlite3_bind_blob64(stmt_, i, v.data(), v.size(), SQLITE_TRANSIENT), "bind");
    return *this;
}
Statement& Statement::bind_null(int i) {
    check(db_, sqlite3_bind_null(stmt_, i), "bind");
    return *this;
}

bool Statement::step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(db_, rc, "step");
}

void Statement::run() {
    while (step()) {
    }
    reset();
}

void Statement::reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int col) const {
    return sqlite3_column_type(stmt_, col) == SQLITE_NULL;
}
std::int64_t Statement::column_int(int col) const {
    return sqlite3_column_int64(stmt_, col);
}
double Statement::column_double(int col) const {
    return sqlite3_column_double(stmt_, col);
}
std::string Statement::column_text(int col) const {
    const auto* text = sqlite3_column_text(stmt_, col);
    return text ? std::string(reinterpret_cast<const char*>(text),
                              static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)))
                : std::string();
}
std::vector<std::uint8_t> Statement::column_blob(int col) const {
    const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, col));
    const auto size = static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col));
    return data ? std::vector<std::uint8_t>(data, data + size) : std::vector<std::uint8_t>();
}

Transaction::Transaction(Database& db) : db_(db) {
    db_.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
    if (done_) return;
    try {
        db_.exec("ROLLBACK");
    } catch (...) {  // a destructor never throws; SQLite rolls back on close anyway
    }
}

void Transaction::commit() {
    pause_in_write_for_tests();
    db_.exec("COMMIT");
    done_ = true;
}

}  // namespace rookie::store
