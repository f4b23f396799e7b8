#include "store/scratch_table.hpp"

#include <cmath>

#include "store/policy_table.hpp"

namespace rookie::store {

namespace {

constexpr int ScratchVersion = 10;  // the schema version that added the table

ScratchPolicyRow row_of(Statement& q, bool with_representation) {
    ScratchPolicyRow r;
    r.name = q.column_text(0);
    r.size = static_cast<int>(q.column_int(1));
    r.pool_hash = q.column_text(2);
    r.seed = q.column_int(3);
    r.games = q.column_int(4);
    r.settings = q.column_text(5);
    if (with_representation) r.representation = q.column_text(6);
    r.mean_white_moves = q.is_null(7) ? std::nan("") : q.column_double(7);
    r.draw_probability = q.column_double(8);
    r.learning_seconds = q.column_double(9);
    r.created_at = q.column_text(10);
    return r;
}

constexpr const char* Columns =
    "SELECT name, size, pool_hash, seed, games, settings, {}, mean_white_moves, "
    "draw_probability, learning_seconds, created_at FROM scratch_policy ";

std::string select(bool with_representation) {
    std::string out = Columns;
    out.replace(out.find("{}"), 2, with_representation ? "representation" : "''");
    return out;
}

}  // namespace

void save_scratch_policy(Database& db, const ScratchPolicyRow& row) {
    Transaction tx(db);
    db.prepare("DELETE FROM scratch_policy WHERE name = ?")
        .bind(1, std::string_view(row.name))
        .run();
    auto insert = db.prepare(
        "INSERT INTO scratch_policy (name, size, pool_hash, seed, games, settings, "
        "representation, mean_white_moves, draw_probability, learning_seconds, created_at) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, std::string_view(row.name))
        .bind(2, std::int64_t{row.size})
        .bind(3, std::string_view(row.pool_hash))
        .bind(4, std::int64_t{row.seed})
        .bind(5, std::int64_t{row.games})
        .bind(6, std::string_view(row.settings))
        .bind(7, std::string_view(row.representation));
    if (std::isfinite(row.mean_white_moves))
        insert.bind(8, row.mean_white_moves);
    else
        insert.bind_null(8);
    insert.bind(9, row.draw_probability)
        .bind(10, row.learning_seconds)
        .bind(11, std::string_view(utc_now()))
        .run();
    tx.commit();
}

std::optional<ScratchPolicyRow> load_scratch_policy(Database& db, const std::string& name) {
    if (db.query_int("PRAGMA user_version") < ScratchVersion) return std::nullopt;
    auto q = name.empty() ? db.prepare(select(true) + "ORDER BY created_at DESC, id DESC LIMIT 1")
                          : db.prepare(select(true) + "WHERE name = ?");
    if (!name.empty()) q.bind(1, std::string_view(name));
    if (!q.step()) return std::nullopt;
    return row_of(q, true);
}

std::vector<ScratchPolicyRow> list_scratch_policies(Database& db) {
    std::vector<ScratchPolicyRow> out;
    if (db.query_int("PRAGMA user_version") < ScratchVersion) return out;
    auto q = db.prepare(select(false) + "ORDER BY created_at DESC, id DESC");
    while (q.step()) out.push_back(row_of(q, false));
    return out;
}

}  // namespace rookie::store
