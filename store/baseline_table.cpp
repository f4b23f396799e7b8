#include "store/baseline_table.hpp"

#include <cmath>

#include "store/policy_table.hpp"

namespace rookie::store {

void save_baseline(Database& db, const BaselineRun& run) {
    Transaction tx(db);
    db.prepare(
          "DELETE FROM baseline_curve WHERE run_id IN (SELECT id FROM baseline_run WHERE "
          "name = ?)")
        .bind(1, std::string_view(run.name))
        .run();
    db.prepare("DELETE FROM baseline_run WHERE name = ?").bind(1, std::string_view(run.name)).run();
    db.prepare(
          "INSERT INTO baseline_run (name, method, domain, defender, seed, games, seconds, "
          "settings, created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)")
        .bind(1, std::string_view(run.name))
        .bind(2, std::string_view(run.method))
        .bind(3, std::string_view(run.domain))
        .bind(4, std::string_view(run.defender))
        .bind(5, std::int64_t{run.seed})
        .bind(6, std::int64_t{run.games})
        .bind(7, run.seconds)
        .bind(8, std::string_view(run.settings))
        .bind(9, std::string_view(utc_now()))
        .run();
    const std::int64_t id = db.query_int("SELECT last_insert_rowid()");
    for (const BaselinePoint& p : run.curve) {
        auto insert = db.prepare(
            "INSERT INTO baseline_curve (run_id, games, mean_white_moves, draw_probability, "
            "seconds, mates, forced_draws) VALUES (?, ?, ?, ?, ?, ?, ?)");
        insert.bind(1, id).bind(2, std::int64_t{p.games});
        if (std::isfinite(p.mean_white_moves))
            insert.bind(3, p.mean_white_moves);
        else
            insert.bind_null(3);
        insert.bind(4, p.draw_probability)
            .bind(5, p.seconds)
            .bind(6, std::int64_t{p.mates})
            .bind(7, std::int64_t{p.forced_draws})
            .run();
    }
    tx.commit();
}

std::vector<BaselineRun> read_baselines(Database& db) {
    std::vector<BaselineRun> out;
    if (db.query_int("PRAGMA user_version") < 7) return out;
    auto runs = db.prepare(
        "SELECT id, name, method, domain, defender, seed, games, seconds, settings, created_at "
        "FROM baseline_run ORDER BY method, name");
    while (runs.step()) {
        BaselineRun r;
        const std::int64_t id = runs.column_int(0);
        r.name = runs.column_text(1);
        r.method = runs.column_text(2);
        r.domain = runs.column_text(3);
        r.defender = runs.column_text(4);
        r.seed = runs.column_int(5);
        r.games = runs.column_int(6);
        r.seconds = runs.column_double(7);
        r.settings = runs.column_text(8);
        r.created_at = runs.column_text(9);
        auto points = db.prepare(
            "SELECT games, mean_white_moves, draw_probability, seconds, mates, forced_draws "
            "FROM baseline_curve WHERE run_id = ? ORDER BY games");
        points.bind(1, id);
        while (points.step())
            r.curve.push_back({points.column_int(0),
                               points.is_null(1) ? std::nan("") : points.column_double(1),
                               points.column_double(2), points.column_double(3),
                               points.column_int(4), points.column_int(5)});
        out.push_back(std::move(r));
    }
    return out;
}

}  // namespace rookie::store
