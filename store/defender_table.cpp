#include "store/defender_table.hpp"

#include "store/policy_table.hpp"

namespace rookie::store {

namespace {

constexpr int DefenderVersion = 11;  // the schema version that added the table

DefenderPolicyRow row_of(Statement& q, bool with_values) {
    DefenderPolicyRow r;
    r.name = q.column_text(0);
    r.size = static_cast<int>(q.column_int(1));
    r.view = q.column_text(2);
    r.view_hash = q.column_text(3);
    r.seed = q.column_int(4);
    r.games = q.column_int(5);
    r.opponent = q.column_text(6);
    r.settings = q.column_text(7);
    if (with_values) r.values = q.column_text(8);
    r.holds = q.column_int(9);
    r.optimal_holds = q.column_int(10);
    r.learning_seconds = q.column_double(11);
    r.created_at = q.column_text(12);
    return r;
}

std::string select(bool with_values) {
    return std::string("SELECT name, size, view, view_hash, seed, games, opponent, settings, ") +
           (with_values ? "policy_values" : "''") +
           ", holds, optimal_holds, learning_seconds, created_at FROM defender_policy ";
}

}  // namespace

void save_defender_policy(Database& db, const DefenderPolicyRow& row) {
    Transaction tx(db);
    db.prepare("DELETE FROM defender_policy WHERE name = ?")
        .bind(1, std::string_view(row.name))
        .run();
    db.prepare(
          "INSERT INTO defender_policy (name, size, view, view_hash, seed, games, opponent, "
          "settings, policy_values, holds, optimal_holds, learning_seconds, created_at) "
          "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
        .bind(1, std::string_view(row.name))
        .bind(2, std::int64_t{row.size})
        .bind(3, std::string_view(row.view))
        .bind(4, std::string_view(row.view_hash))
        .bind(5, std::int64_t{row.seed})
        .bind(6, std::int64_t{row.games})
        .bind(7, std::string_view(row.opponent))
        .bind(8, std::string_view(row.settings))
        .bind(9, std::string_view(row.values))
        .bind(10, std::int64_t{row.holds})
        .bind(11, std::int64_t{row.optimal_holds})
        .bind(12, row.learning_seconds)
        .bind(13, std::string_view(utc_now()))
        .run();
    tx.commit();
}

std::optional<DefenderPolicyRow> load_defender_policy(Database& db, const std::string& name) {
    if (db.query_int("PRAGMA user_version") < DefenderVersion) return std::nullopt;
    auto q = name.empty() ? db.prepare(select(true) + "ORDER BY created_at DESC, id DESC LIMIT 1")
                          : db.prepare(select(true) + "WHERE name = ?");
    if (!name.empty()) q.bind(1, std::string_view(name));
    if (!q.step()) return std::nullopt;
    return row_of(q, true);
}

std::vector<DefenderPolicyRow> list_defender_policies(Database& db) {
    std::vector<DefenderPolicyRow> out;
    if (db.query_int("PRAGMA user_version") < DefenderVersion) return out;
    auto q = db.prepare(select(false) + "ORDER BY created_at DESC, id DESC");
    while (q.step()) out.push_back(row_of(q, false));
    return out;
}

}  // namespace rookie::store
