#include "store/schema.hpp"

#include <fmt/format.h>

namespace rookie::store::detail {

namespace {

// The public view krk_tablebase over the blocks of the `tablebase_block` table. Block k holds
// the 64 slots k*64 .. k*64+63 of the index ((stm*64 + wk)*64 + wr)*64 + bk, that is one byte
// per black-king square for one (stm, wk, wr): 0..16 a DTM, 0xFE a draw, 0xFF an illegal
// placement. The view crosses the blocks with the 64 black-king squares, keeps the legal
// slots, decodes the byte through hex(), and writes the FEN by placing the three pieces in a
// string of 64 '1's (rank 8 first) and folding runs of '1's into digits.
std::string tablebase_view_sql() {
    // pos(x): 1-based offset of square x in the rank-8-first board string.
    auto pos = [](const char* sq) { return fmt::format("((7 - {0} / 8) * 8 + {0} % 8)", sq); };
    auto place = [&](const std::string& board, const char* sq, char piece) {
        return fmt::format("substr({0}, 1, {1}) || '{2}' || substr({0}, {1} + 2)", board, pos(sq),
                           piece);
    };
    const std::string board =
        place(place(place("'" + std::string(64, '1') + "'", "wk", 'K'), "wr", 'R'), "bk", 'k');
    std::string ranks = "substr(b, 1, 8)";
    for (int r = 1; r < 8; ++r) ranks += fmt::format(" || '/' || substr(b, {}, 8)", 8 * r + 1);
    std::string folded = ranks;
    for (int run = 8; run >= 2; --run)
        folded =
            fmt::format("replace({}, '{}', '{}')", folded, std::string(std::size_t(run), '1'), run);
    const char* square_name = "char(97 + {0} % 8, 49 + {0} / 8)";
    return fmt::format(
        R"(CREATE VIEW krk_tablebase (fen, stm, wk, wr, bk, result, dtm) AS
WITH RECURSIVE
  square(bk) AS (SELECT 0 UNION ALL SELECT bk + 1 FROM square WHERE bk < 63),
  cell(stm, wk, wr, bk, h) AS (
    SELECT block >> 12, (block >> 6) & 63, block & 63, bk, hex(substr(data, bk + 1, 1))
    FROM tablebase_block, square),
  legal(stm, wk, wr, bk, v) AS (
    SELECT stm, wk, wr, bk,
           CASE h WHEN 'FE' THEN NULL
                  ELSE (instr('0123456789ABCDEF', substr(h, 1, 1)) - 1) * 16
                       + instr('0123456789ABCDEF', substr(h, 2, 1)) - 1 END
    FROM cell WHERE h <> 'FF'),
  placed(stm, wk, wr, bk, v, b) AS (SELECT stm, wk, wr, bk, v, {board} FROM legal)
SELECT {folded} || CASE stm WHEN 0 THEN ' w' ELSE ' b' END || ' - - 0 1',
       CASE stm WHEN 0 THEN 'w' ELSE 'b' END,
       {wk}, {wr}, {bk},
       CASE WHEN v IS NULL THEN 'draw' WHEN v = 0 AND stm = 1 THEN 'mated' ELSE 'win' END,
       v
FROM placed;
)",
        fmt::arg("board", board), fmt::arg("folded", folded),
        fmt::arg("wk", fmt::format(fmt::runtime(square_name), "wk")),
        fmt::arg("wr", fmt::format(fmt::runtime(square_name), "wr")),
        fmt::arg("bk", fmt::format(fmt::runtime(square_name), "bk")));
}

}  // namespace

std::string environment_from(std::string_view defender, std::string_view grid_size,
                             std::string_view taxi_variant, std::string_view board_size) {
    return fmt::format(
        "(CASE domain WHEN 'krk' THEN json_object('defender', {}, 'size', CAST({} AS TEXT)) "
        "WHEN 'grid' THEN json_object('size', {}) WHEN 'taxi' THEN json_object('variant', {}) "
        "ELSE '{{}}' END)",
        defender, board_size, grid_size, taxi_variant);
}

const std::vector<std::string>& migrations() {
    static const std::vector<std::string> all = {
        // 0 -> 1: metadata, the tablebase and its public view.
        R"(CREATE TABLE meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE tablebase (
  id            INTEGER PRIMARY KEY CHECK (id = 1),
  format        TEXT NOT NULL,
  built_at      TEXT NOT NULL,
  build_seconds REAL NOT NULL
);
CREATE TABLE tablebase_block (
  block INTEGER PRIMARY KEY CHECK (block BETWEEN 0 AND 8191),
  data  BLOB NOT NULL CHECK (length(data) = 64)
);
)" + tablebase_view_sql(),
        // 1 -> 2: learned policies, their Q-values and learning curves.
        R"(CREATE TABLE policy (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL UNIQUE,
  domain      TEXT NOT NULL,
  rspace      TEXT NOT NULL,
  rspace_hash TEXT NOT NULL,
  alpha       REAL NOT NULL,
  alpha_min   REAL NOT NULL,
  gamma       REAL NOT NULL,
  epsilon     REAL NOT NULL,
  lambda      REAL NOT NULL,
  q0          REAL NOT NULL,
  traces      INTEGER NOT NULL,
  schedule    TEXT NOT NULL,
  defender    TEXT NOT NULL,
  seed        INTEGER NOT NULL,
  episodes    INTEGER NOT NULL,
  rng_state   TEXT NOT NULL,
  created_at  TEXT NOT NULL,
  updated_at  TEXT NOT NULL
);
CREATE TABLE policy_q (
  policy_id INTEGER NOT NULL REFERENCES policy (id) ON DELETE CASCADE,
  rstate    INTEGER NOT NULL,
  raction   INTEGER NOT NULL,
  q         REAL NOT NULL,
  visits    INTEGER NOT NULL,
  PRIMARY KEY (policy_id, rstate, raction)
) WITHOUT ROWID;
CREATE TABLE policy_curve (
  policy_id    INTEGER NOT NULL REFERENCES policy (id) ON DELETE CASCADE,
  episode      INTEGER NOT NULL,
  mean_steps   REAL NOT NULL,
  sd_steps     REAL NOT NULL,
  min_steps    INTEGER NOT NULL,
  max_steps    INTEGER NOT NULL,
  success_rate REAL NOT NULL,
  PRIMARY KEY (policy_id, episode)
) WITHOUT ROWID;
)",
        // 2 -> 3: the greedy policy's evaluation at learning-curve points (NULL where none).
        R"(ALTER TABLE policy_curve ADD COLUMN greedy_mean REAL;
ALTER TABLE policy_curve ADD COLUMN greedy_success REAL;
)",
        // 3 -> 4: one column per environment option, and the experiment a run belongs to.
        fmt::format(R"(ALTER TABLE policy ADD COLUMN grid_size TEXT NOT NULL DEFAULT '';
ALTER TABLE policy ADD COLUMN taxi_variant TEXT NOT NULL DEFAULT '';
ALTER TABLE policy ADD COLUMN experiment TEXT NOT NULL DEFAULT '';
UPDATE policy SET grid_size = {}, taxi_variant = {}, experiment = {};
UPDATE policy SET defender = {};
)",
                    GridSizeFromV3, TaxiVariantFromV3, ExperimentFromV3, DefenderFromV3),
        // 4 -> 5: how a run learned (train --method) and the order its ties follow (--prior).
        fmt::format(R"(ALTER TABLE policy ADD COLUMN method TEXT NOT NULL DEFAULT '';
ALTER TABLE policy ADD COLUMN prior TEXT NOT NULL DEFAULT '';
UPDATE policy SET method = {}, prior = {};
)",
                    MethodFromV4, PriorFromV4),
        // 5 -> 6: the tablebases of the other board sizes, the board a policy learned on and
        // how long it took.
        R"(CREATE TABLE sized_tablebase (
  size          INTEGER PRIMARY KEY CHECK (size BETWEEN 3 AND 16 AND size <> 8),
  format        TEXT NOT NULL,
  built_at      TEXT NOT NULL,
  build_seconds REAL NOT NULL,
  white         BLOB NOT NULL,
  black         BLOB NOT NULL
);
ALTER TABLE policy ADD COLUMN board_size INTEGER NOT NULL DEFAULT 8;
ALTER TABLE policy ADD COLUMN learning_seconds REAL NOT NULL DEFAULT 0;
)",
        // 6 -> 7: runs of the learners outside the C++ learner (the Python DQN baseline) and
        // their exact learning curves.
        R"(CREATE TABLE baseline_run (
  id         INTEGER PRIMARY KEY,
  name       TEXT NOT NULL UNIQUE,
  method     TEXT NOT NULL,
  domain     TEXT NOT NULL,
  defender   TEXT NOT NULL,
  seed       INTEGER NOT NULL,
  games      INTEGER NOT NULL,
  seconds    REAL NOT NULL,
  settings   TEXT NOT NULL,
  created_at TEXT NOT NULL
);
CREATE TABLE baseline_curve (
  run_id           INTEGER NOT NULL REFERENCES baseline_run (id) ON DELETE CASCADE,
  games            INTEGER NOT NULL,
  mean_white_moves REAL,
  draw_probability REAL NOT NULL,
  mates            INTEGER NOT NULL,
  forced_draws     INTEGER NOT NULL,
  seconds          REAL NOT NULL,
  PRIMARY KEY (run_id, games)
) WITHOUT ROWID;
)",
        // 7 -> 8: the model-based learner's model at a policy's last checkpoint, to resume it.
        R"(CREATE TABLE policy_model (
  policy_id INTEGER PRIMARY KEY REFERENCES policy (id) ON DELETE CASCADE,
  data      BLOB NOT NULL
);
)",
        // 8 -> 9: the environment in one column, the domain's options as data.
        fmt::format(R"(ALTER TABLE policy ADD COLUMN environment TEXT NOT NULL DEFAULT '{{}}';
UPDATE policy SET environment = {};
ALTER TABLE policy DROP COLUMN defender;
ALTER TABLE policy DROP COLUMN grid_size;
ALTER TABLE policy DROP COLUMN taxi_variant;
ALTER TABLE policy DROP COLUMN board_size;
)",
                    environment_from("defender", "grid_size", "taxi_variant", "board_size")),
        // 9 -> 10: representations learned from scratch, each with its greedy policy's values.
        R"(CREATE TABLE scratch_policy (
  id                INTEGER PRIMARY KEY,
  name              TEXT NOT NULL UNIQUE,
  size              INTEGER NOT NULL,
  pool_hash         TEXT NOT NULL,
  seed              INTEGER NOT NULL,
  games             INTEGER NOT NULL,
  settings          TEXT NOT NULL,
  representation    TEXT NOT NULL,
  mean_white_moves  REAL,
  draw_probability  REAL NOT NULL,
  learning_seconds  REAL NOT NULL,
  created_at        TEXT NOT NULL
);
)",
        // 10 -> 11: learned defenders (self-play), each with its values.
        R"(CREATE TABLE defender_policy (
  id                INTEGER PRIMARY KEY,
  name              TEXT NOT NULL UNIQUE,
  size              INTEGER NOT NULL,
  view              TEXT NOT NULL,
  view_hash         TEXT NOT NULL,
  seed              INTEGER NOT NULL,
  games             INTEGER NOT NULL,
  opponent          TEXT NOT NULL,
  settings          TEXT NOT NULL,
  policy_values     TEXT NOT NULL,
  holds             INTEGER NOT NULL,
  optimal_holds     INTEGER NOT NULL,
  learning_seconds  REAL NOT NULL,
  created_at        TEXT NOT NULL
);
)",
    };
    return all;
}

}  // namespace rookie::store::detail
