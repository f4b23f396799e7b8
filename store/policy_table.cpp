#include "store/policy_table.hpp"

#include <span>

#include "base/utc_time.hpp"
#include "store/schema.hpp"

namespace rookie::store {

namespace {

// The columns every schema from 2 has, then those that came later.
constexpr const char* CommonColumns =
    "id, name, domain, rspace, rspace_hash, alpha, alpha_min, gamma, epsilon, lambda, q0, traces, "
    "schedule, seed, episodes, rng_state, created_at, updated_at";

// A reader does not migrate: it reads an older file's rows through the expressions that the
// migrations since apply (store/schema.hpp). Schema 4 added experiment, 5 method and prior, 6
// board_size and learning_seconds, 9 put the environment in one column.
std::string columns(Database& db) {
    using namespace detail;
    const auto version = db.query_int("PRAGMA user_version");
    const std::string head = std::string(CommonColumns) + ", ";
    if (version >= 9) return head + "experiment, method, prior, environment, learning_seconds";
    if (version >= 6)
        return head + "experiment, method, prior, " +
               environment_from("defender", "grid_size", "taxi_variant", "board_size") +
               ", learning_seconds";
    // Before schema 6 every policy learned on 8x8, and learning times were not kept.
    const std::string old_environment =
        version >= 4 ? environment_from("defender", "grid_size", "taxi_variant", "8")
                     : environment_from(DefenderFromV3, GridSizeFromV3, TaxiVariantFromV3, "8");
    if (version == 5) return head + "experiment, method, prior, " + old_environment + ", 0";
    return head + (version == 4 ? "experiment" : ExperimentFromV3) + ", " + MethodFromV4 + ", " +
           PriorFromV4 + ", " + old_environment + ", 0";
}

PolicyRow read_row(const Statement& s) {
    PolicyRow r;
    r.id = s.column_int(0);
    r.name = s.column_text(1);
    r.domain = s.column_text(2);
    r.rspace = s.column_text(3);
    r.rspace_hash = s.column_text(4);
    r.alpha = s.column_double(5);
    r.alpha_min = s.column_double(6);
    r.gamma = s.column_double(7);
    r.epsilon = s.column_double(8);
    r.lambda = s.column_double(9);
    r.q0 = s.column_double(10);
    r.traces = s.column_int(11) != 0;
    r.schedule = s.column_text(12);
    r.seed = static_cast<std::uint64_t>(s.column_int(13));
    r.episodes = s.column_int(14);
    r.rng_state = s.column_text(15);
    r.created_at = s.column_text(16);
    r.updated_at = s.column_text(17);
    r.experiment = s.column_text(18);
    r.method = s.column_text(19);
    r.prior = s.column_text(20);
    r.environment = s.column_text(21);
    r.learning_seconds = s.column_double(22);
    return r;
}

// Schema 1 (rookie 0.1) has no policy tables, and a reader does not migrate: such a file
// simply holds no policies.
bool has_policies(Database& db) {
    return db.query_int("PRAGMA user_version") >= 2;
}

}  // namespace

std::string utc_now() {
    return rookie::utc_now("%Y-%m-%dT%H:%M:%SZ");
}

std::int64_t save_policy(Database& db, PolicyRow info, const std::vector<QRow>& q,
                         const std::vector<CurveRow>& new_curve,
                         const std::optional<std::string>& model) {
    Transaction tx(db);
    info.updated_at = utc_now();
    // One statement creates the row or updates everything but its creation time.
    auto upsert = db.prepare(
        "INSERT INTO policy (name, domain, rspace, rspace_hash, alpha, alpha_min, gamma, epsilon, "
        "lambda, q0, traces, schedule, seed, episodes, rng_state, created_at, updated_at, "
        "experiment, method, prior, environment, learning_seconds) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?16, "
        "?17, ?18, ?19, ?20, ?21) "
        "ON CONFLICT (name) DO UPDATE SET domain = ?2, rspace = ?3, rspace_hash = ?4, alpha = ?5, "
        "alpha_min = ?6, gamma = ?7, epsilon = ?8, lambda = ?9, q0 = ?10, traces = ?11, "
        "schedule = ?12, seed = ?13, episodes = ?14, rng_state = ?15, updated_at = ?16, "
        "experiment = ?17, method = ?18, prior = ?19, environment = ?20, learning_seconds = ?21 "
        "RETURNING id");
    upsert.bind(1, std::string_view(info.name))
        .bind(2, std::string_view(info.domain))
        .bind(3, std::string_view(info.rspace))
        .bind(4, std::string_view(info.rspace_hash))
        .bind(5, info.alpha)
        .bind(6, info.alpha_min)
        .bind(7, info.gamma)
        .bind(8, info.epsilon)
        .bind(9, info.lambda)
        .bind(10, info.q0)
        .bind(11, std::int64_t{info.traces})
        .bind(12, std::string_view(info.schedule))
        .bind(13, static_cast<std::int64_t>(info.seed))
        .bind(14, info.episodes)
        .bind(15, std::string_view(info.rng_state))
        .bind(16, std::string_view(info.updated_at))
        .bind(17, std::string_view(info.experiment))
        .bind(18, std::string_view(info.method))
        .bind(19, std::string_view(info.prior))
        .bind(20, std::string_view(info.environment))
        .bind(21, info.learning_seconds);
    if (!upsert.step()) throw StoreError(0, "saving policy '" + info.name + "' returned no id");
    info.id = upsert.column_int(0);
    upsert.reset();
    db.prepare("DELETE FROM policy_q WHERE policy_id = ?").bind(1, info.id).run();
    auto insert = db.prepare(
        "INSERT INTO policy_q (policy_id, rstate, raction, q, visits) VALUES (?, ?, ?, ?, ?)");
    for (const QRow& r : q)
        insert.bind(1, info.id)
            .bind(2, static_cast<std::int64_t>(r.rstate))
            .bind(3, std::int64_t{r.raction})
            .bind(4, r.q)
            .bind(5, static_cast<std::int64_t>(r.visits))
            .run();
    auto curve = db.prepare(
        "INSERT OR REPLACE INTO policy_curve (policy_id, episode, mean_steps, sd_steps, min_steps, "
        "max_steps, success_rate, greedy_mean, greedy_success) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (const CurveRow& c : new_curve) {
        curve.bind(1, info.id)
            .bind(2, c.episode)
            .bind(3, c.mean_steps)
            .bind(4, c.sd_steps)
            .bind(5, std::int64_t{c.min_steps})
            .bind(6, std::int64_t{c.max_steps})
            .bind(7, c.success_rate);
        if (c.greedy_mean)
            curve.bind(8, *c.greedy_mean);
        else
            curve.bind_null(8);
        if (c.greedy_success)
            curve.bind(9, *c.greedy_success);
        else
            curve.bind_null(9);
        curve.run();
    }
    db.prepare("DELETE FROM policy_model WHERE policy_id = ?").bind(1, info.id).run();
    if (model) {
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(model->data());
        db.prepare("INSERT INTO policy_model (policy_id, data) VALUES (?, ?)")
            .bind(1, info.id)
            .bind_blob(2, std::span(bytes, model->size()))
            .run();
    }
    tx.commit();
    return info.id;
}

std::optional<StoredPolicy> load_policy(Database& db, const std::string& name,
                                        const std::string& domain) {
    if (!has_policies(db)) return std::nullopt;
    auto s =
        name.empty()
            ? db.prepare("SELECT " + columns(db) +
                         " FROM policy WHERE domain = ? ORDER BY updated_at DESC, id DESC LIMIT 1")
            : db.prepare("SELECT " + columns(db) + " FROM policy WHERE name = ?");
    s.bind(1, std::string_view(name.empty() ? domain : name));
    if (!s.step()) return std::nullopt;
    StoredPolicy out;
    out.info = read_row(s);
    auto q = db.prepare(
        "SELECT rstate, raction, q, visits FROM policy_q WHERE policy_id = ? "
        "ORDER BY rstate, raction");
    q.bind(1, out.info.id);
    while (q.step())
        out.q.push_back({static_cast<std::uint64_t>(q.column_int(0)),
                         static_cast<int>(q.column_int(1)), q.column_double(2),
                         static_cast<std::uint64_t>(q.column_int(3))});
    // Schema 2 has no greedy-evaluation columns, and a reader does not migrate.
    const bool greedy = db.query_int("PRAGMA user_version") >= 3;
    auto c = db.prepare(
        std::string("SELECT episode, mean_steps, sd_steps, min_steps, max_steps, success_rate, ") +
        (greedy ? "greedy_mean, greedy_success" : "NULL, NULL") +
        " FROM policy_curve WHERE policy_id = ? ORDER BY episode");
    c.bind(1, out.info.id);
    while (c.step()) {
        CurveRow row{c.column_int(0),
                     c.column_double(1),
                     c.column_double(2),
                     static_cast<int>(c.column_int(3)),
                     static_cast<int>(c.column_int(4)),
                     c.column_double(5),
                     std::nullopt,
                     std::nullopt};
        if (!c.is_null(6)) row.greedy_mean = c.column_double(6);
        if (!c.is_null(7)) row.greedy_success = c.column_double(7);
        out.curve.push_back(row);
    }
    // Schema 8 stores the model-based learner's model.
    if (db.query_int("PRAGMA user_version") >= 8) {
        auto m = db.prepare("SELECT data FROM policy_model WHERE policy_id = ?");
        m.bind(1, out.info.id);
        if (m.step()) {
            const auto blob = m.column_blob(0);
            out.model.emplace(blob.begin(), blob.end());
        }
    }
    return out;
}

std::vector<PolicyRow> list_policies(Database& db) {
    std::vector<PolicyRow> out;
    if (!has_policies(db)) return out;
    auto s = db.prepare("SELECT " + columns(db) + " FROM policy ORDER BY updated_at DESC, id DESC");
    while (s.step()) out.push_back(read_row(s));
    return out;
}

}  // namespace rookie::store
