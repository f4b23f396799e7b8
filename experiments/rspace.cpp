#include "experiments/rspace.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "domains/krk/domain.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/tablebase_source.hpp"
#include "ractions/ractions.hpp"
#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

Json finite_or_null(double x) {
    return std::isfinite(x) ? Json(x) : Json(nullptr);
}

// The policy iteration from each start; the best start's result kept in out.result.
template <class Tables>
void iterate_from_each(const std::vector<std::pair<std::string, krk::RSpacePolicy>>& starts,
                       int max_iterations, const Tables& tables, const RSpaceProgress& progress,
                       RSpaceOptimization& out) {
    const auto on_step = [&](const krk::OptimizeStep& s) {
        if (progress.on_step) progress.on_step(s);
    };
    for (const auto& [label, policy] : starts) {
        if (progress.on_start) progress.on_start(label);
        RSpaceStart r{label,
                      krk::optimize_rspace(tables, out.defender, policy, max_iterations, on_step)};
        if (out.starts.empty() || r.result.best_mean < out.result.best_mean) out.result = r.result;
        out.starts.push_back(std::move(r));
    }
}

// The policy iteration from every start on one board's tables, the best stored with the
// board's size in its environment, and evaluated afresh.
template <class Graph, class Tables>
void optimize_on(const Graph& graph, const Tables& tables, const RSpaceOptimizeOptions& o,
                 const RSpaceProgress& progress, store::Database& db, RSpaceOptimization& out) {
    // Stored policies read before the clock starts.
    const auto starts = rspace_starts(o.database, o.from, o.random_starts, o.seed, tables);
    const auto start = std::chrono::steady_clock::now();
    iterate_from_each(starts, o.max_iterations, tables, progress, out);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const PolicyIdentity who{.name = out.name,
                             .experiment = "",  // default_experiment(name)
                             .seed = 0,
                             .episodes = static_cast<std::int64_t>(out.result.steps.size())};
    const store::PolicyRow row = rspace_policy_row(who, out.defender, out.size);
    store::save_policy(db, row, to_rows(rspace_policy_table(out.result.best)), {});
    out.best =
        evaluate_exact(graph, krk::rspace_move_policy(tables, out.result.best), out.defender);
}

}  // namespace

template <class Tables>
std::vector<std::pair<std::string, krk::RSpacePolicy>> rspace_starts(
    const std::filesystem::path& database, const std::vector<std::string>& from, int random_starts,
    std::uint64_t seed, const Tables& tables) {
    std::vector<std::pair<std::string, krk::RSpacePolicy>> starts{{"hand-made", {}}};
    for (const auto& name : from)
        starts.emplace_back("policy " + name,
                            rspace_policy_of(load_policy(database, name, spec_of(DomainId::Krk))));
    for (int k = 0; k < random_starts; ++k) {
        const std::uint64_t s = seed + std::uint64_t(k);
        starts.emplace_back(fmt::format("random seed {}", s), krk::random_rspace_policy(tables, s));
    }
    return starts;
}

template std::vector<std::pair<std::string, krk::RSpacePolicy>> rspace_starts(
    const std::filesystem::path&, const std::vector<std::string>&, int, std::uint64_t,
    const krk::KrkTables&);
template std::vector<std::pair<std::string, krk::RSpacePolicy>> rspace_starts(
    const std::filesystem::path&, const std::vector<std::string>&, int, std::uint64_t,
    const krk::SizedKrkTables&);

namespace {

std::optional<Refusal> check_size(int size) {
    if (size >= MinRSpaceSize && size <= MaxRSpaceSize) return std::nullopt;
    return Refusal{
        fmt::format("board size {} is out of range: {}..{}", size, MinRSpaceSize, MaxRSpaceSize)};
}

}  // namespace

RSpaceReport survey_rspace_report() {
    RSpaceReport r;
    (void)survey_rspace_report(8, r);
    return r;
}

std::optional<Refusal> survey_rspace_report(int size, RSpaceReport& r) {
    if (auto refused = check_size(size)) return refused;
    r = {size == 8 ? krk::survey_rspace() : krk::survey_rspace(size), 0, {}};
    for (const auto& v : r.survey.violations) r.violating_positions += v.positions;
    for (int k = 0; k < krk::RActionCount; ++k) {
        ViolationGroup g{k, 0, 0, {}};
        for (const auto& v : r.survey.violations)
            if (v.raction == k) {
                if (!g.rstates) g.example = v.example_fen;
                ++g.rstates;
                g.positions += v.positions;
            }
        if (g.rstates) r.by_raction.push_back(g);
    }
    return std::nullopt;
}

Json rspace_json(const RSpaceReport& r) {
    const auto& sv = r.survey;
    Json violations = Json::array();
    for (const auto& v : sv.violations)
        violations.push_back({{"rstate", v.rstate},
                              {"relations", krk::describe_rstate(v.rstate)},
                              {"raction", raction_name(v.raction)},
                              {"positions", v.positions},
                              {"of", v.of},
                              {"example", v.example_fen}});
    Json j;
    j["size"] = sv.size;
    j["positions"] = sv.positions;
    j["relations"] = krk::RelationCount;
    j["ractions"] = krk::RActionCount;
    j["rstates"] = sv.rstates.size();
    j["mean_applicable_ractions"] = sv.mean_applicable;
    j["pairs"] = sv.pairs;
    j["violation_pairs"] = sv.violations.size();
    j["violating_positions"] = r.violating_positions;
    j["violations"] = std::move(violations);
    return j;
}

bool RSpaceOptimization::reached_best(const RSpaceStart& s) const {
    return std::abs(s.result.best_mean - result.best_mean) < 1e-9;
}

int RSpaceOptimization::starts_reaching_best() const {
    int reached = 0;
    for (const auto& s : starts) reached += reached_best(s);
    return reached;
}

std::optional<Refusal> optimize_rspace_policy(const RSpaceOptimizeOptions& o,
                                              const RSpaceProgress& progress,
                                              RSpaceOptimization& out) {
    const auto defender = parse_defender(o.defender);
    if (!defender) return Refusal{fmt::format("unknown defender '{}'", o.defender)};
    if (auto refused = check_size(o.size)) return refused;
    auto db = store::open_for_writing(o.database);  // refused files fail before the long part
    out.name = o.name.empty() ? "best-" + std::string(to_string(*defender)) : o.name;
    if (!o.force && store::load_policy(db, out.name, std::string(spec_of(DomainId::Krk).name)))
        return Refusal{fmt::format(
            "policy '{}' exists; use --force to replace it or another --name", out.name)};
    out.size = o.size;
    out.defender = *defender;
    out.database = o.database.string();
    if (o.size == 8) {  // the 8x8 board's own tables: its figures exactly
        const Tablebase tb = load_tablebase(o.database, o.quiet);
        const PositionGraph graph(tb);
        optimize_on(graph, krk::KrkTables(graph, tb), o, progress, db, out);
    } else {
        const sized::SizedTablebase tb = load_sized_tablebase(o.database, o.size, o.quiet);
        const sized::SizedGraph graph(tb);
        optimize_on(graph, krk::SizedKrkTables(graph, tb), o, progress, db, out);
    }
    return std::nullopt;
}

std::string_view ending_name(krk::OptimizeResult::Ending e) {
    switch (e) {
        case krk::OptimizeResult::Ending::Converged:
            return "converged";
        case krk::OptimizeResult::Ending::Cycle:
            return "cycle";
        case krk::OptimizeResult::Ending::IterationLimit:
            return "iteration limit";
    }
    return "";
}

Json optimization_json(const RSpaceOptimization& r) {
    Json steps = Json::array();
    for (const auto& s : r.result.steps)
        steps.push_back({{"iteration", s.iteration},
                         {"mean_white_moves", finite_or_null(s.mean_white_moves)},
                         {"forced_draw_starts", s.forced_draw_starts},
                         {"changed", s.changed}});
    Json starts = Json::array();
    for (const auto& st : r.starts)
        starts.push_back({{"start", st.start},
                          {"best_mean_white_moves", finite_or_null(st.result.best_mean)},
                          {"iterations", st.result.steps.size()},
                          {"dampings", st.result.dampings},
                          {"ending", ending_name(st.result.ending)},
                          {"reached_best", r.reached_best(st)}});
    Json j;
    j["name"] = r.name;
    j["size"] = r.size;
    j["defender"] = to_string(r.defender);
    j["ending"] = ending_name(r.result.ending);
    j["iterations"] = std::move(steps);
    j["starts"] = std::move(starts);
    j["starts_reaching_best"] = r.starts_reaching_best();
    j["best_mean_white_moves"] = finite_or_null(r.best.mean_white_moves);
    j["forced_draw_starts"] = r.best.forced_draw_starts;
    j["r_states"] = r.result.best.size();
    j["seconds"] = r.seconds;
    return j;
}

}  // namespace rookie
