// `rookie policies`: the stored policies of a database, as a table or JSON
// (experiments/training_json.hpp).

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "experiments/training_json.hpp"
#include "store/rookie_db.hpp"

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

}  // namespace

int run_policies(const PoliciesOptions& o) {
    const auto path = store::database_path(o.db);
    auto db = store::open_for_reading(path);
    const auto rows = db ? store::list_policies(*db) : std::vector<store::PolicyRow>{};
    if (o.json) {
        Json list = Json::array();
        for (const auto& r : rows) list.push_back(policy_row_json(r));
        print_json(list);
    } else if (rows.empty()) {
        fmt::print("no policies in '{}'\n", path.string());
    } else {
        render_text(rows);
    }
    return code(ExitCode::Success);
}

}  // namespace rookie
