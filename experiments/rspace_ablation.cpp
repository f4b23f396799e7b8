#include "experiments/rspace_ablation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <set>

#include <fmt/format.h>

#include "base/parallel.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/optimize.hpp"
#include "experiments/tablebase_source.hpp"
#include "learner/train.hpp"
#include "relations/relations.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

// The exact mean of a policy against the random king; +inf when it draws from a start.
double exact_mean(const PositionGraph& graph, const MovePolicy& policy) {
    const ExactEvaluation e = evaluate_exact(graph, policy, Defender::Random);
    return e.forced_draw_starts ? Infinite : e.mean_white_moves;
}

// One variant's figures: its tables, the best r-space policy found, the learner on every seed.
void measure(const Tablebase& tb, const PositionGraph& graph, const AblationOptions& o,
             AblationRow& row) {
    const auto begun = std::chrono::steady_clock::now();
    const krk::KrkTables tables(graph, tb, row.view);
    std::set<krk::RState> states;
    for (std::uint32_t w = 0; w < graph.white_count(); ++w) states.insert(tables.rstate(w));
    row.rstates = long(states.size());
    const krk::OptimizeResult best =
        krk::optimize_rspace(tables, Defender::Random, {}, o.max_iterations);
    const ExactEvaluation be =
        evaluate_exact(graph, krk::rspace_move_policy(tables, best.best), Defender::Random);
    row.best_found = be.mean_white_moves;
    row.best_found_draws = be.forced_draw_starts;
    row.iterations = int(best.steps.size());
    row.learned.assign(o.games.size(), {});
    for (const std::uint64_t seed : o.seeds) {
        krk::KrkTableDomain domain(Defender::Random, tables);
        const learn::LearnerSettings set = learn::model_settings();
        learn::QTable q(set.q0, learn::ActionOrder(set.order));
        learn::Rng rng(seed);
        std::optional<learn::RModel> model;
        long done = 0;
        for (std::size_t c = 0; c < o.games.size(); ++c) {
            (void)learn::train(domain, q, set, rng, done, o.games[c], {}, &model);
            done = o.games[c];
            row.learned[c].push_back(exact_mean(graph, krk::learned_policy(q, tables)));
        }
    }
    for (const auto& per_seed : row.learned) row.summaries.push_back(summarize_seeds(per_seed));
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
}

// Runs every row on `threads` threads, calling progress as each ends.
void measure_all(const Tablebase& tb, const PositionGraph& graph, const AblationOptions& o,
                 std::vector<AblationRow>& rows, const AblationProgress& progress) {
    std::mutex report;
    parallel_for(rows.size(), o.threads, [&](std::size_t i) {
        measure(tb, graph, o, rows[i]);
        const std::lock_guard lock(report);
        if (progress) progress(rows[i]);
    });
}

AblationRow part_row(std::string kind, std::string removed, krk::RSpaceView view) {
    AblationRow r;
    r.kind = std::move(kind);
    r.removed = std::move(removed);
    r.view = view;
    return r;
}

// The best found of a view alone (the search's one figure).
double best_found_of(const Tablebase& tb, const PositionGraph& graph, krk::RSpaceView view,
                     int max_iterations) {
    const krk::KrkTables tables(graph, tb, view);
    const krk::OptimizeResult best =
        krk::optimize_rspace(tables, Defender::Random, {}, max_iterations);
    return exact_mean(graph, krk::rspace_move_policy(tables, best.best));
}

// Greedy backward elimination over the relations, least costly alone first.
void search_smallest(const Tablebase& tb, const PositionGraph& graph, const AblationOptions& o,
                     const AblationProgress& progress, AblationReport& out) {
    const double limit = out.full().best_found + o.tolerance;
    std::vector<const AblationRow*> order;
    for (const auto& r : out.rows)
        if (r.kind == "relation") order.push_back(&r);
    const auto key = [](const AblationRow* r) {  // a variant that draws ranks last
        return r->best_found_draws ? Infinite : r->best_found;
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](const auto* a, const auto* b) { return key(a) < key(b); });
    krk::RSpaceView view;
    for (const AblationRow* r : order) {
        krk::RSpaceView without = view;
        without.relations &= r->view.relations;
        if (r->best_found <= limit &&
            best_found_of(tb, graph, without, o.max_iterations) <= limit) {
            view = without;
            out.dropped.push_back(r->removed);
        }
    }
    for (int k = 0; k < krk::RelationCount; ++k)
        if (view.relations >> k & 1)
            out.kept.emplace_back(krk::relation_table()[std::size_t(k)].name);
    std::string removed;
    for (const auto& name : out.dropped) removed += (removed.empty() ? "" : " ") + name;
    std::vector<AblationRow> set{part_row("smallest set", removed, view)};
    measure_all(tb, graph, o, set, progress);
    out.rows.push_back(std::move(set.front()));
}

std::optional<int> relation_bit(std::string_view name) {
    for (int k = 0; k < krk::RelationCount; ++k)
        if (krk::relation_table()[std::size_t(k)].name == name) return k;
    return std::nullopt;
}

std::optional<int> raction_index(std::string_view name) {
    for (int k = 0; k + 1 < krk::RActionCount; ++k)  // any_move stays: the fallback
        if (krk::raction_name(k) == name) return k;
    return std::nullopt;
}

// The rows of the parts left out in turn: every relation and r-action the options ask for, or
// those `parts` names, in their tables' order.
std::vector<AblationRow> part_rows(const AblationOptions& o) {
    const auto wanted = [&](std::string_view name, bool by_default) {
        return o.parts.empty() ? by_default
                               : std::find(o.parts.begin(), o.parts.end(), name) != o.parts.end();
    };
    std::vector<AblationRow> rows;
    for (int k = 0; k < krk::RelationCount; ++k) {
        const std::string name(krk::relation_table()[std::size_t(k)].name);
        if (!wanted(name, o.relations || o.smallest)) continue;
        krk::RSpaceView v;
        v.relations &= ~(krk::RState{1} << k);
        rows.push_back(part_row("relation", name, v));
    }
    for (int k = 0; k + 1 < krk::RActionCount; ++k) {
        const std::string name(krk::raction_name(k));
        if (!wanted(name, o.ractions)) continue;
        krk::RSpaceView v;
        v.ractions &= ~(learn::ActionMask{1} << k);
        rows.push_back(part_row("r-action", name, v));
    }
    return rows;
}

}  // namespace

std::optional<Refusal> ablate_rspace(const AblationOptions& o, const AblationProgress& progress,
                                     AblationReport& out) {
    if (o.seeds.empty()) return Refusal::usage("no seeds to learn on");
    if (o.games.empty()) return Refusal::usage("no game counts to evaluate at");
    if (o.games.front() < 1 ||
        std::adjacent_find(o.games.begin(), o.games.end(), std::greater_equal<>()) != o.games.end())
        return Refusal::usage("the game counts must be positive and strictly ascending");
    if (!(o.tolerance >= 0)) return Refusal::usage("the tolerance must be at least 0");
    for (const auto& name : o.parts)
        if (!relation_bit(name) && !raction_index(name))
            return Refusal::usage(fmt::format(
                "'{}' is no relation or r-action that can be left out (see 'rookie explain "
                "--list')",
                name));
    const auto start = std::chrono::steady_clock::now();
    const Tablebase tb = load_tablebase(o.database, o.quiet);
    const PositionGraph graph(tb);
    out = {.games = o.games, .seeds = o.seeds, .tolerance = o.tolerance};
    out.rows.push_back(part_row("full", "", {}));
    for (auto& row : part_rows(o)) out.rows.push_back(std::move(row));
    measure_all(tb, graph, o, out.rows, progress);
    if (o.smallest) search_smallest(tb, graph, o, progress, out);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::nullopt;
}

Json ablation_json(const AblationReport& r) {
    const auto finite = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
    Json rows = Json::array();
    for (const auto& row : r.rows) {
        Json learned = Json::array();
        for (std::size_t c = 0; c < row.summaries.size(); ++c) {
            const auto& s = row.summaries[c];
            Json seeds = Json::array();
            for (double x : row.learned[c]) seeds.push_back(finite(x));
            learned.push_back({{"games", r.games[c]},
                               {"mean", finite(s.mean)},
                               {"lo", finite(s.lo)},
                               {"hi", finite(s.hi)},
                               {"worst", finite(s.worst)},
                               {"seeds", std::move(seeds)}});
        }
        rows.push_back({{"kind", row.kind},
                        {"removed", row.removed},
                        {"rstates", row.rstates},
                        {"best_found", finite(row.best_found)},
                        {"best_found_draws", row.best_found_draws},
                        {"iterations", row.iterations},
                        {"learned", std::move(learned)},
                        {"seconds", row.seconds}});
    }
    Json j;
    j["games"] = r.games;
    j["seeds"] = r.seeds;
    j["tolerance"] = r.tolerance;
    j["rows"] = std::move(rows);
    j["smallest"] = {{"kept", r.kept}, {"dropped", r.dropped}};
    j["seconds"] = r.seconds;
    return j;
}

}  // namespace rookie
