#pragma once
// The database the UCI and console harnesses play from: a temporary rookie file holding the
// tablebase and a small learned KRK policy (one r-action per r-state of some random starts),
// made once per fuzzing process.

#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "board/random_position.hpp"
#include "experiments/policies.hpp"
#include "relations/relations.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie::fuzzing {

/// The tablebase, solved once.
inline const Tablebase& solved() {
    static const Tablebase tb = build_tablebase();
    return tb;
}

/// Creates the database (in a fresh temporary directory) and returns its path.
inline std::filesystem::path make_sample_database() {
    std::string dir = (std::filesystem::temp_directory_path() / "rookie-fuzz-XXXXXX").string();
    if (!mkdtemp(dir.data())) std::abort();
    const std::filesystem::path path = std::filesystem::path(dir) / "sample.db";
    store::Database db = store::open_for_writing(path);
    store::write_tablebase(db, solved().values(), 0);
    std::mt19937_64 rng(7);
    std::map<std::uint64_t, int> choice;  // r-state -> r-action, each r-state once
    for (int i = 0; i < 30; ++i)
        choice.emplace(krk::rstate(random_position(rng, Color::White)), i % 27);
    std::vector<store::QRow> q;
    for (const auto& [s, a] : choice) q.push_back({s, a, 1.0, 1});
    auto row = krk_policy_row({"sample", "", 7, 100}, Defender::Random, learn::LearnerSettings{});
    row.rng_state = "0";
    store::save_policy(db, row, q, {});
    return path;
}

}  // namespace rookie::fuzzing
