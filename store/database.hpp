#pragma once
// RAII access to SQLite: a connection, prepared statements and transactions.
//
// This is the only part of rookie that talks to SQLite, and sqlite3.h stays out of its
// headers. Failures throw StoreError carrying SQLite's result code and a one-line message;
// destructors never throw.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace rookie::store {

class StoreError : public std::runtime_error {
  public:
    StoreError(int sqlite_code, const std::string& message)
        : std::runtime_error(message), code_(sqlite_code) {}
    /// SQLite's (extended) result code, or 0 for errors rookie itself detected.
    [[nodiscard]] int sqlite_code() const { return code_; }

  private:
    int code_;
};

enum class OpenMode { ReadOnly, ReadWrite, ReadWriteCreate };

class Statement;

class Database {
  public:
    /// Opens `path`; throws StoreError. ReadOnly never creates or modifies the file.
    Database(const std::filesystem::path& path, OpenMode mode);
    ~Database();
    Database(Database&& other) noexcept;
    Database& operator=(Database&& other) noexcept;
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    /// Runs one or more statements that return no rows.
    void exec(std::string_view sql);
    [[nodiscard]] Statement prepare(std::string_view sql);

    /// The single integer a query such as "PRAGMA user_version" returns.
    [[nodiscard]] std::int64_t query_int(std::string_view sql);

    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    [[nodiscard]] bool read_only() const { return read_only_; }
    [[nodiscard]] sqlite3* handle() const { return db_; }

  private:
    sqlite3* db_ = nullptr;
    std::filesystem::path path_;
    bool read_only_ = false;
};

/// A prepared statement. Parameters are numbered from 1, columns from 0.
class Statement {
  public:
    Statement(Database& db, std::string_view sql);
    ~Statement();
    Statement(Statement&& other) noexcept;
    Statement& operator=(Statement&&) = delete;
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int i, std::int64_t v);
    Statement& bind(int i, double v);
    Statement& bind(int i, std::string_view v);
    Statement& bind_blob(int i, std::span<const std::uint8_t> v);
    Statement& bind_null(int i);

    /// Advances to the next row: true if there is one, false when done.
    bool step();
    /// Runs a statement that returns no rows.
    void run();
    /// Makes the statement ready to run again with new parameters.
    void reset();

    [[nodiscard]] bool is_null(int col) const;
    [[nodiscard]] std::int64_t column_int(int col) const;
    [[nodiscard]] double column_double(int col) const;
    [[nodiscard]] std::string column_text(int col) const;
    [[nodiscard]] std::vector<std::uint8_t> column_blob(int col) const;

  private:
    sqlite3_stmt* stmt_ = nullptr;
    sqlite3* db_ = nullptr;
};

/// BEGIN IMMEDIATE on construction; rolls back on destruction unless committed.
class Transaction {
  public:
    explicit Transaction(Database& db);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

    /// COMMIT. (For tests only, $ROOKIE_TEST_PAUSE_IN_WRITE pauses just before it: database.cpp.)
    void commit();

  private:
    Database& db_;
    bool done_ = false;
};

}  // namespace rookie::store
