// `rookie policies`: the stored policies of a database, as a table or JSON
// (experiments/training_json.hpp), and as text the representations learned from scratch and the
// learned defenders.

#include <cmath>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "domains/krk/defender.hpp"
#include "domains/krk/scratch.hpp"
#include "experiments/training_json.hpp"
#include "store/defender_table.hpp"
#include "store/rookie_db.hpp"
#include "store/scratch_table.hpp"

namespace rookie {

namespace {

void render_text(const std::vector<store::PolicyRow>& rows) {
    fmt::print("{:<28} {:<6} {:>9} {:<9} {:>6} {:<32} {}\n", "name", "domain", "episodes",
               "trained in", "seed", "settings", "updated");
    for (const auto& r : rows) {
        const auto env = environment_of(r);
        fmt::print("{:<28} {:<6} {:>9} {:<9} {:>6} {:<32} {}{}\n", r.name, r.domain, r.episodes,
                   env ? env->label() : "?", r.seed,
                   fmt::format("{} a={} g={} e={} l={}{}", r.method, r.alpha, r.gamma, r.epsilon,
                               r.lambda, r.prior.starts_with("shuffled") ? " shuffled" : ""),
                   r.updated_at, current_rspace(r) ? "" : "  (other r-space: refused)");
    }
}

// The representations learned from scratch (rspace scratch --name), played as --strategy scratch.
void render_scratch(const std::vector<store::ScratchPolicyRow>& rows) {
    fmt::print("\nlearned from scratch (--strategy scratch --policy NAME):\n");
    fmt::print("{:<28} {:>6} {:>9} {:>6} {:>10} {:>10} {}\n", "name", "board", "games", "seed",
               "mean", "draw prob.", "created");
    for (const auto& r : rows)
        fmt::print(
            "{:<28} {:>6} {:>9} {:>6} {:>10} {:>10.6f} {}{}\n", r.name,
            fmt::format("{}x{}", r.size, r.size), r.games, r.seed,
            std::isfinite(r.mean_white_moves) ? fmt::format("{:.4f}", r.mean_white_moves) : "loops",
            r.draw_probability, r.created_at,
            r.pool_hash == krk::pool_fingerprint() ? "" : "  (other pool: refused)");
}

// The learned defenders (train --self-play, selfplay --name), played as --defender policy:NAME.
void render_defenders(const std::vector<store::DefenderPolicyRow>& rows) {
    fmt::print("\nlearned defenders (eval --defender policy:NAME):\n");
    fmt::print("{:<28} {:>6} {:<10} {:>9} {:>6} {:>8} {:>9} {}\n", "name", "board", "view", "games",
               "seed", "holds", "optimal", "learned against");
    for (const auto& r : rows)
        fmt::print("{:<28} {:>6} {:<10} {:>9} {:>6} {:>8} {:>9} {}{}\n", r.name,
                   fmt::format("{}x{}", r.size, r.size), r.view, r.games, r.seed, r.holds,
                   r.optimal_holds, r.opponent,
                   r.view_hash == krk::black_view_hash() ? "" : "  (other view: refused)");
}

}  // namespace

int run_policies(const PoliciesOptions& o) {
    const auto path = store::database_path(o.db);
    auto db = store::open_for_reading(path);
    const auto rows = db ? store::list_policies(*db) : std::vector<store::PolicyRow>{};
    const auto scratch =
        db ? store::list_scratch_policies(*db) : std::vector<store::ScratchPolicyRow>{};
    const auto defenders =
        db ? store::list_defender_policies(*db) : std::vector<store::DefenderPolicyRow>{};
    if (o.json) {
        Json list = Json::array();
        for (const auto& r : rows) list.push_back(policy_row_json(r));
        print_json(list);
    } else if (rows.empty() && scratch.empty() && defenders.empty()) {
        fmt::print("no policies in '{}'\n", path.string());
    } else {
        if (!rows.empty()) render_text(rows);
        if (!scratch.empty()) render_scratch(scratch);
        if (!defenders.empty()) render_defenders(defenders);
    }
    return code(ExitCode::Success);
}

}  // namespace rookie
