#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "store/baseline_table.hpp"
#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"
#include "store/schema.hpp"
#include "store/scratch_table.hpp"
#include "store/sized_tablebase_table.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;
using namespace rookie::store;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

namespace {

const Tablebase& solved() {
    static const Tablebase tb = build_tablebase();
    return tb;
}

// The first row of a query, its first `columns` columns as text (NULL as "NULL").
std::vector<std::string> first_row(Database& db, const char* sql, int columns) {
    auto q = db.prepare(sql);
    REQUIRE(q.step());
    std::vector<std::string> row;
    for (int c = 0; c < columns; ++c) row.push_back(q.is_null(c) ? "NULL" : q.column_text(c));
    return row;
}
using Row = std::vector<std::string>;

// Opening the file for writing must fail with `message` in the error and leave it unchanged.
void require_refused(const std::filesystem::path& path, const std::string& message) {
    const std::string before = read_file(path);
    try {
        auto db = open_for_writing(path);
        FAIL("opened " << path);
    } catch (const StoreError& e) {
        REQUIRE_THAT(e.what(), Catch::Contains(message));
        REQUIRE(std::string(e.what()).find('\n') == std::string::npos);
    }
    REQUIRE_THROWS_AS(open_for_reading(path), StoreError);
    REQUIRE(read_file(path) == before);
}

// A new file at schema `version` exactly as rookie wrote it then: the first `version` migrations.
Database database_at_version(const std::filesystem::path& path, int version) {
    Database db(path, OpenMode::ReadWriteCreate);
    for (int v = 0; v < version; ++v) db.exec(rookie::store::detail::migrations()[std::size_t(v)]);
    db.exec("PRAGMA application_id = 1919905643; PRAGMA user_version = " + std::to_string(version) +
            ";");
    return db;
}

// A reader does not migrate: it reads the file at `version` through the same expressions, and
// `check` holds; a writer migrates it to SchemaVersion, and `check` still holds. Returns the
// migrated database.
Database require_read_then_migrated(const std::filesystem::path& path, int version,
                                    const std::function<void(Database&)>& check) {
    {
        auto reader = open_for_reading(path);
        REQUIRE(reader.has_value());
        REQUIRE(reader->query_int("PRAGMA user_version") == version);
        check(*reader);
    }
    auto db = open_for_writing(path);
    REQUIRE(db.query_int("PRAGMA user_version") == SchemaVersion);
    check(db);
    return db;
}

}  // namespace

TEST_CASE("a tablebase written to the database reads back identical", "[store]") {
    TempDir dir;
    {
        auto db = open_for_writing(dir / "r.db");
        write_tablebase(db, solved().values(), 0.004);
    }
    auto db = open_for_reading(dir / "r.db");
    REQUIRE(db.has_value());
    REQUIRE(db->read_only());
    const auto stored = read_tablebase(*db);
    REQUIRE(stored.has_value());
    REQUIRE(Tablebase(stored->values) == solved());
    REQUIRE(stored->build_seconds == Approx(0.004));
    REQUIRE(stored->built_at.size() == 20);
    REQUIRE(db->query_int("PRAGMA application_id") == ApplicationId);
    REQUIRE(db->query_int("PRAGMA user_version") == SchemaVersion);
}

TEST_CASE("the krk_tablebase view has one row per legal position", "[store]") {
    TempDir dir;
    auto db = open_for_writing(dir / "r.db");
    write_tablebase(db, solved().values(), 0);
    CHECK(first_row(db,
                    "SELECT count(*), sum(stm = 'w'), sum(result = 'draw'), "
                    "sum(result = 'mated'), max(dtm) FROM krk_tablebase",
                    5) == Row{"399112", "175168", "22244", "216", "16"});
    CHECK(first_row(db,
                    "SELECT fen, result, dtm FROM krk_tablebase WHERE wk = 'a1' AND wr = 'b2' "
                    "AND bk = 'c3' AND stm = 'w'",
                    3) == Row{"8/8/8/8/8/2k5/1R6/K7 w - - 0 1", "win", "16"});
    CHECK(first_row(db,
                    "SELECT result, dtm FROM krk_tablebase WHERE fen = "
                    "'8/8/8/8/8/4K3/1k6/R7 b - - 0 1'",
                    2) == Row{"draw", "NULL"});
}

TEST_CASE("an interrupted write leaves the previous tablebase", "[store]") {
    TempDir dir;
    std::vector<std::uint8_t> previous(solved().values().begin(), solved().values().end());
    previous[12345] = 7;  // any recognisable difference
    {
        auto db = open_for_writing(dir / "r.db");
        write_tablebase(db, previous, 1.0);
        REQUIRE_THROWS_AS(write_tablebase(db, solved().values(), 2.0,
                                          [] { throw std::runtime_error("interrupted"); }),
                          std::runtime_error);
    }
    auto db = open_for_reading(dir / "r.db");
    const auto stored = read_tablebase(*db);
    REQUIRE(stored->values == previous);
    REQUIRE(stored->build_seconds == 1.0);
    auto check = db->prepare("PRAGMA integrity_check");
    REQUIRE(check.step());
    REQUIRE(check.column_text(0) == "ok");
}

TEST_CASE("a file that is not SQLite is refused and left alone", "[store]") {
    TempDir dir;
    write_file(dir / "notes.db", "these are my notes, not a database\n");
    require_refused(dir / "notes.db", "not a SQLite database");
}

TEST_CASE("another application's SQLite database is refused and left alone", "[store]") {
    TempDir dir;
    {
        Database other(dir / "other.db", OpenMode::ReadWriteCreate);
        other.exec(
            "CREATE TABLE accounts (id INTEGER, balance REAL); INSERT INTO accounts VALUES (1, "
            "2.5);");
    }
    require_refused(dir / "other.db", "another application");
    {
        Database other(dir / "tagged.db", OpenMode::ReadWriteCreate);
        other.exec("PRAGMA application_id = 1234; CREATE TABLE t (x);");
    }
    require_refused(dir / "tagged.db", "application_id 0x000004d2");
}

TEST_CASE("a database of a newer schema is refused and left alone", "[store]") {
    TempDir dir;
    { auto db = open_for_writing(dir / "new.db"); }
    {
        Database raw(dir / "new.db", OpenMode::ReadWrite);
        raw.exec("PRAGMA user_version = 99");
    }
    require_refused(dir / "new.db", "schema version 99, newer than this rookie's");
}

TEST_CASE("a database damaged in the middle is refused and left alone", "[store]") {
    TempDir dir;
    {
        auto db = open_for_writing(dir / "r.db");
        write_tablebase(db, solved().values(), 0);
        db.exec("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode = DELETE;");
    }
    std::string bytes = read_file(dir / "r.db");
    REQUIRE(bytes.size() > 100'000);
    // Overwrite pages in the middle of the file (B-tree pages of the block table).
    for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 16384; ++i) bytes[i] = '\x5a';
    write_file(dir / "r.db", bytes);
    require_refused(dir / "r.db", "corrupt");
}

TEST_CASE("a missing directory is reported, and readers never create a missing file", "[store]") {
    TempDir dir;
    try {
        auto db = open_for_writing(dir / "no" / "such" / "r.db");
        FAIL("opened a database in a missing directory");
    } catch (const StoreError& e) {
        REQUIRE_THAT(e.what(), Catch::Contains("does not exist"));
    }
    REQUIRE_FALSE(open_for_reading(dir / "absent.db").has_value());
    REQUIRE_FALSE(std::filesystem::exists(dir / "absent.db"));
}

TEST_CASE("a transaction rolls back unless committed", "[store]") {
    TempDir dir;
    auto db = open_for_writing(dir / "r.db");
    {
        Transaction tx(db);
        db.exec("INSERT INTO meta VALUES ('k', 'v')");
    }
    REQUIRE(db.query_int("SELECT count(*) FROM meta") == 0);
    {
        Transaction tx(db);
        db.exec("INSERT INTO meta VALUES ('k', 'v')");
        tx.commit();
    }
    REQUIRE(db.query_int("SELECT count(*) FROM meta") == 1);
}

TEST_CASE("the database path comes from the flag, then ROOKIE_DB, then rookie.db", "[store]") {
    REQUIRE(database_path(std::string("x.db")) == "x.db");
    setenv("ROOKIE_DB", "env.db", 1);
    REQUIRE(database_path(std::nullopt) == "env.db");
    unsetenv("ROOKIE_DB");
    REQUIRE(database_path(std::nullopt) == "rookie.db");
}

TEST_CASE("a database of an older schema is migrated, its content kept", "[store]") {
    TempDir dir;
    {
        // Schema version 1 exactly as rookie 0.1 wrote it: the tablebase, no policies.
        database_at_version(dir / "old.db", 1);
    }
    {
        Database v1(dir / "old.db", OpenMode::ReadWrite);
        // write_tablebase needs no v2 table.
        write_tablebase(v1, solved().values(), 0.5);
    }
    auto db = open_for_writing(dir / "old.db");
    REQUIRE(db.query_int("PRAGMA user_version") == SchemaVersion);
    REQUIRE(db.query_int("SELECT count(*) FROM policy") == 0);
    REQUIRE(Tablebase(read_tablebase(db)->values) == solved());
}

TEST_CASE("a policy round-trips through the database", "[store]") {
    TempDir dir;
    auto db = open_for_writing(dir / "p.db");
    PolicyRow row;
    row.name = "p";
    row.domain = "krk";
    row.rspace = "relations: a; ractions: b";
    row.rspace_hash = "0123456789abcdef";
    row.alpha = 0.1;
    row.gamma = 0.9;
    row.epsilon = 0.1;
    row.lambda = 0.9;
    row.schedule = "visits";
    row.environment = R"({"defender":"random","size":"8"})";
    row.seed = 7;
    row.episodes = 500;
    row.rng_state = "1 2 3";
    const std::vector<QRow> q = {{5, 1, 0.25, 3}, {5, 2, -0.5, 1}, {1u << 25, 26, 1.0, 9}};
    save_policy(db, row, q, {{500, 12.5, 3.0, 4, 30, 1.0, std::nullopt, std::nullopt}});
    db.exec("UPDATE policy SET created_at = '2020-01-01T00:00:00Z'");
    row.episodes = 1000;
    save_policy(db, row, q, {{1000, 11.5, 2.0, 3, 25, 1.0, 9.75, 0.5}});
    const auto back = load_policy(db, "p", "krk");
    REQUIRE(back.has_value());
    REQUIRE(back->info.episodes == 1000);
    REQUIRE(back->info.created_at == "2020-01-01T00:00:00Z");  // an update keeps the creation time
    REQUIRE(back->info.updated_at != back->info.created_at);
    REQUIRE(back->info.seed == 7);
    REQUIRE(back->info.schedule == "visits");
    REQUIRE(back->info.rng_state == "1 2 3");
    REQUIRE(back->q.size() == 3);
    REQUIRE(back->q[2].rstate == (1u << 25));
    REQUIRE(back->q[1].q == -0.5);
    REQUIRE(back->curve.size() == 2);
    REQUIRE(back->curve[1].mean_steps == 11.5);
    REQUIRE_FALSE(back->curve[0].greedy_mean.has_value());  // not evaluated: NULL
    REQUIRE(back->curve[1].greedy_mean == 9.75);
    REQUIRE(back->curve[1].greedy_success == 0.5);
    REQUIRE(load_policy(db, "", "krk")->info.name == "p");  // the newest
    REQUIRE_FALSE(load_policy(db, "other", "krk").has_value());
    REQUIRE(list_policies(db).size() == 1);
}

// A version-3 file: policies whose `defender` column holds the environment of every domain.
void write_v3_policies(const std::filesystem::path& path) {
    Database v3 = database_at_version(path, 3);
    const char* rows[][3] = {{"demo-visits-s2", "krk", "optimal"},
                             {"demo-grid-7", "grid", "7x3"},
                             {"taxi-augmented-flat-s1", "taxi", "augmented"},
                             {"best-random", "krk", "random"},
                             {"12", "taxi", "modified"}};
    for (const auto& [name, domain, env] : rows)
        v3.exec(std::string("INSERT INTO policy (name, domain, rspace, rspace_hash, alpha, "
                            "alpha_min, gamma, epsilon, lambda, q0, traces, schedule, defender, "
                            "seed, episodes, rng_state, created_at, updated_at) VALUES ('") +
                name + "', '" + domain + "', 'r', 'h', 0.1, 0, 0.9, 0.1, 0.9, 0, 1, 'visits', '" +
                env + "', 2, 10, '', 't', 't')");
}

TEST_CASE("schema 3 to 4 (then 9) moves each environment to its column and names the experiment",
          "[store]") {
    TempDir dir;
    write_v3_policies(dir / "v3.db");
    struct Want {
        const char *name, *environment, *experiment;
    };
    const Want want[] = {
        {"demo-visits-s2", R"({"defender":"optimal","size":"8"})", "demo-visits"},
        {"demo-grid-7", R"({"size":"7x3"})", "demo-grid"},
        {"taxi-augmented-flat-s1", R"({"variant":"augmented"})", "taxi-augmented-flat"},
        {"best-random", R"({"defender":"random","size":"8"})", "best-random"},
        {"12", R"({"variant":"modified"})", "12"}};
    auto check = [&](Database& db) {
        for (const Want& w : want) {
            INFO(w.name);
            const auto p = load_policy(db, w.name, "");
            REQUIRE(p.has_value());
            CHECK(p->info.environment == w.environment);
            CHECK(p->info.experiment == w.experiment);
        }
        CHECK(list_policies(db).size() == std::size(want));
    };
    require_read_then_migrated(dir / "v3.db", 3, check);
}

TEST_CASE("schema 4 to 5 names each run's method and prior", "[store]") {
    TempDir dir;
    {
        Database v4 = database_at_version(dir / "v4.db", 4);
        const char* rows[][3] = {{"lambda", "1", "visits"},
                                 {"one-step", "0", "constant"},
                                 {"best", "1", "policy-iteration"}};
        for (const auto& [name, traces, schedule] : rows)
            v4.exec(std::string("INSERT INTO policy (name, domain, rspace, rspace_hash, alpha, "
                                "alpha_min, gamma, epsilon, lambda, q0, traces, schedule, "
                                "defender, seed, episodes, rng_state, created_at, updated_at) "
                                "VALUES ('") +
                    name + "', 'krk', 'r', 'h', 0.1, 0, 0.9, 0.1, 0.9, 0, " + traces + ", '" +
                    schedule + "', 'random', 2, 10, '', 't', 't')");
    }
    auto check = [](Database& db) {
        CHECK(load_policy(db, "lambda", "krk")->info.method == "qlambda");
        CHECK(load_policy(db, "one-step", "krk")->info.method == "q");
        CHECK(load_policy(db, "best", "krk")->info.method == "policy-iteration");
        for (const auto& p : list_policies(db)) CHECK(p.prior == "handmade");
    };
    require_read_then_migrated(dir / "v4.db", 4, check);
}

TEST_CASE("schema 5 to 6 keeps every policy, learned on 8x8", "[store]") {
    TempDir dir;
    {
        Database v5 = database_at_version(dir / "v5.db", 5);
        v5.exec(
            "INSERT INTO policy (name, domain, rspace, rspace_hash, alpha, alpha_min, gamma, "
            "epsilon, lambda, q0, traces, schedule, defender, seed, episodes, rng_state, "
            "created_at, updated_at, method, prior) VALUES ('old', 'krk', 'r', 'h', 0.1, 0, 0.9, "
            "0.1, 0.9, 0, 1, 'visits', 'random', 2, 10, '', 't', 't', 'model', 'handmade')");
    }
    {
        auto reader = open_for_reading(dir / "v5.db");
        REQUIRE(reader->query_int("PRAGMA user_version") == 5);
        CHECK(load_policy(*reader, "old", "krk")->info.environment ==
              R"({"defender":"random","size":"8"})");
        CHECK(stored_sizes(*reader).empty());
    }
    auto db = open_for_writing(dir / "v5.db");
    REQUIRE(db.query_int("PRAGMA user_version") == SchemaVersion);
    const auto old = load_policy(db, "old", "krk");
    REQUIRE(old);
    CHECK(old->info.environment == R"({"defender":"random","size":"8"})");
    CHECK(old->info.method == "model");
    PolicyRow small = old->info;
    small.name = "small";
    small.environment = R"({"defender":"random","size":"5"})";
    save_policy(db, small, {}, {});
    CHECK(load_policy(db, "small", "krk")->info.environment == small.environment);
}

TEST_CASE("schema 8 to 9 puts each policy's environment options in one column", "[store]") {
    TempDir dir;
    {
        Database v8 = database_at_version(dir / "v8.db", 8);
        const char* rows[][5] = {{"k", "krk", "optimal", "", "12"},
                                 {"g", "grid", "", "7x3", "8"},
                                 {"t", "taxi", "", "", "8"}};
        for (const auto& [name, domain, defender, grid, size] : rows)
            v8.exec(std::string("INSERT INTO policy (name, domain, rspace, rspace_hash, alpha, "
                                "alpha_min, gamma, epsilon, lambda, q0, traces, schedule, "
                                "defender, seed, episodes, rng_state, created_at, updated_at, "
                                "grid_size, taxi_variant, board_size) VALUES ('") +
                    name + "', '" + domain +
                    "', 'r', 'h', 0.1, 0, 0.9, 0.1, 0.9, 0, 1, 'visits', '" + defender +
                    "', 2, 10, '', 't', 't', '" + grid + "', '" +
                    (std::string_view(domain) == "taxi" ? "modified" : "") + "', " + size + ")");
    }
    auto check = [](Database& db) {
        CHECK(load_policy(db, "k", "")->info.environment ==
              R"({"defender":"optimal","size":"12"})");
        CHECK(load_policy(db, "g", "")->info.environment == R"({"size":"7x3"})");
        CHECK(load_policy(db, "t", "")->info.environment == R"({"variant":"modified"})");
    };
    auto db = require_read_then_migrated(dir / "v8.db", 8, check);
    // The option columns are gone: one column holds them all.
    REQUIRE(db.query_int("SELECT count(*) FROM pragma_table_info('policy') WHERE name IN "
                         "('defender', 'grid_size', 'taxi_variant', 'board_size')") == 0);
}

TEST_CASE("a sized tablebase round-trips as two blobs, and a damaged one is refused", "[store]") {
    TempDir dir;
    const sized::SizedTablebase tb = sized::build_sized_tablebase(6);
    {
        auto db = open_for_writing(dir / "t.db");
        write_sized_tablebase(db, 6, tb.values(Color::White), tb.values(Color::Black), 0.5);
        write_sized_tablebase(db, 6, tb.values(Color::White), tb.values(Color::Black), 0.25);
        REQUIRE(stored_sizes(db) == std::vector<int>{6});
        REQUIRE_FALSE(read_sized_tablebase(db, 5));
        REQUIRE_THROWS_AS(
            write_sized_tablebase(db, 5, tb.values(Color::White), tb.values(Color::Black), 0),
            StoreError);
    }
    auto reader = open_for_reading(dir / "t.db");
    const auto back = read_sized_tablebase(*reader, 6);
    REQUIRE(back);
    CHECK(back->build_seconds == 0.25);
    CHECK(sized::SizedTablebase(6, back->white, back->black) == tb);
    reader.reset();
    {
        Database raw(dir / "t.db", OpenMode::ReadWrite);
        raw.exec("UPDATE sized_tablebase SET white = zeroblob(10) WHERE size = 6");
    }
    auto damaged = open_for_reading(dir / "t.db");
    REQUIRE_THROWS_WITH(read_sized_tablebase(*damaged, 6),
                        Catch::Contains("the 6x6 tablebase is damaged"));
}

TEST_CASE("baseline runs round-trip and a run of the same name is replaced", "[store]") {
    TempDir dir;
    auto db = open_for_writing(dir / "b.db");
    REQUIRE(read_baselines(db).empty());
    BaselineRun run{
        .name = "dqn-random-s3",
        .method = "dqn",
        .defender = "random",
        .seed = 3,
        .games = 300,
        .seconds = 9.5,
        .settings = R"({"hidden":128})",
        .curve = {{150, 4.5, 0.98, 4.0, 12, 170000}, {300, std::nan(""), 1.0, 9.5, 0, 175168}}};
    save_baseline(db, run);
    run.games = 600;
    run.curve.push_back({600, 3.1, 0.9, 19.0, 40, 1000});
    save_baseline(db, run);
    const auto back = read_baselines(db);
    REQUIRE(back.size() == 1);
    CHECK(back[0].games == 600);
    CHECK(back[0].settings == R"({"hidden":128})");
    REQUIRE(back[0].curve.size() == 3);
    CHECK(back[0].curve[0].mean_white_moves == 4.5);
    CHECK(std::isnan(back[0].curve[1].mean_white_moves));  // never mated: NULL, read as NaN
    CHECK(back[0].curve[2].draw_probability == 0.9);
    CHECK(back[0].curve[0].mates == 12);
    CHECK(back[0].curve[2].forced_draws == 1000);
    CHECK(db.query_int("SELECT count(*) FROM baseline_curve") == 3);
}

TEST_CASE("scratch policies round-trip, the newest first, one of the same name replaced",
          "[store]") {
    TempDir dir;
    auto db = open_for_writing(dir / "s.db");
    REQUIRE(list_scratch_policies(db).empty());
    REQUIRE_FALSE(load_scratch_policy(db, ""));
    ScratchPolicyRow row{.name = "a",
                         .size = 6,
                         .pool_hash = "0123456789abcdef",
                         .seed = 7,
                         .games = 500,
                         .settings = R"({"epsilon":0.1})",
                         .representation = R"({"nodes":[[1,3]],"values":[[2,4.5],[3,7.25]]})",
                         .mean_white_moves = std::nan(""),
                         .draw_probability = 0.25,
                         .learning_seconds = 1.5};
    save_scratch_policy(db, row);
    row.name = "b";
    row.mean_white_moves = 6.5;
    save_scratch_policy(db, row);
    row.games = 900;
    save_scratch_policy(db, row);  // replaces b
    const auto all = list_scratch_policies(db);
    REQUIRE(all.size() == 2);
    CHECK(all[0].name == "b");  // the newest first
    CHECK(all[0].games == 900);
    CHECK(all[0].representation.empty());  // listed without it
    const auto a = load_scratch_policy(db, "a");
    REQUIRE(a);
    CHECK(a->size == 6);
    CHECK(a->seed == 7);
    CHECK(std::isnan(a->mean_white_moves));  // looping: NULL, read as NaN
    CHECK(a->draw_probability == 0.25);
    CHECK(a->representation == R"({"nodes":[[1,3]],"values":[[2,4.5],[3,7.25]]})");
    CHECK(load_scratch_policy(db, "")->name == "b");
    CHECK_FALSE(load_scratch_policy(db, "c"));
}
