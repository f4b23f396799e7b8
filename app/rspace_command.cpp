// `rookie rspace`: the KRK r-space surveyed over every white-to-move position, and `rookie
// rspace optimize`: the best r-space policy by policy iteration, stored as a policy.

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "board/fen.hpp"
#include "board/index.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/tablebase_source.hpp"
#include "ractions/ractions.hpp"
#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

std::string_view raction_name(int k) {
    return krk::raction_table()[static_cast<std::size_t>(k)].name;
}

// ---- rspace ----

// The violations of one r-action: the r-states where it applies but some position has no move.
struct ViolationGroup {
    int raction = 0;
    long rstates = 0, positions = 0;
    std::uint32_t example = 0;  // board index of a position of its first r-state
};

// The survey, and its violations counted over positions and grouped by r-action.
struct RSpaceReport {
    krk::RSpaceSurvey survey;
    long violating_positions = 0;
    std::vector<ViolationGroup> by_raction;  // r-actions with violations, in the hand-made order
};

RSpaceReport survey() {
    RSpaceReport r{krk::survey_rspace(), 0, {}};
    for (const auto& v : r.survey.violations) r.violating_positions += v.positions;
    for (int k = 0; k < krk::RActionCount; ++k) {
        ViolationGroup g{k, 0, 0, 0};
        for (const auto& v : r.survey.violations)
            if (v.raction == k) {
                if (!g.rstates) g.example = v.example;
                ++g.rstates;
                g.positions += v.positions;
            }
        if (g.rstates) r.by_raction.push_back(g);
    }
    return r;
}

Json to_json(const RSpaceReport& r) {
    const auto& sv = r.survey;
    Json violations = Json::array();
    for (const auto& v : sv.violations)
        violations.push_back({{"rstate", v.rstate},
                              {"relations", krk::describe_rstate(v.rstate)},
                              {"raction", raction_name(v.raction)},
                              {"positions", v.positions},
                              {"of", v.of},
                              {"example", to_fen(position_from_index(v.example))}});
    Json j;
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

void print_text(const RSpaceReport& r) {
    const auto& sv = r.survey;
    fmt::print("r-space of the {} relations and {} r-actions over {} white-to-move positions\n\n",
               krk::RelationCount, krk::RActionCount, sv.positions);
    fmt::print("  {:<42} {:>8} {:>8}\n", "", "rookie", "paper");
    fmt::print("  {:<42} {:>8} {:>8}\n", "r-states", sv.rstates.size(), "1318");
    fmt::print("  {:<42} {:>8.2f} {:>8}\n", "applicable r-actions per r-state", sv.mean_applicable,
               "2.67");
    fmt::print("  {:<42} {:>8} {:>8}\n", "r-state/r-action pairs", sv.pairs, "-");
    fmt::print("  {:<42} {:>8} {:>8}\n", "pairs violating well-definedness", sv.violations.size(),
               "-");
    fmt::print("\nhand-made strategy, positions where each r-action fires:\n");
    for (int k = 0; k < krk::RActionCount; ++k)
        if (const long n = sv.manual_use[static_cast<std::size_t>(k)])
            fmt::print("  {:<18} {:>7}\n", raction_name(k), n);
    fmt::print(
        "\nwell-definedness: r-actions applicable in an r-state where some position has no "
        "move\n");
    for (const auto& g : r.by_raction)
        fmt::print("  {:<18} {:>4} r-states, {:>6} positions, e.g. {}\n", raction_name(g.raction),
                   g.rstates, g.positions, to_fen(position_from_index(g.example)));
    if (r.by_raction.empty()) fmt::print("  none\n");
}

// ---- rspace optimize ----

// One start of the policy iteration and where it ended.
struct StartResult {
    std::string start;  // "hand-made", "random seed S" or "policy NAME"
    krk::OptimizeResult result;
};

// A finished policy iteration from every start: the best policy's exact figures, and where
// it is stored.
struct Optimization {
    std::string name;
    Defender defender = Defender::Random;
    std::vector<StartResult> starts;
    krk::OptimizeResult result;  // the start that found the best
    ExactEvaluation best;        // the best policy, evaluated afresh
    double seconds = 0;
    std::string database;
};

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

void print_progress(const krk::OptimizeStep& s) {
    const std::string draws =
        s.forced_draw_starts ? fmt::format(" ({} forced-draw starts)", s.forced_draw_starts) : "";
    fmt::print(stderr, "iteration {:>2}: {:.4f} white moves{}, {} r-states switched\n", s.iteration,
               s.mean_white_moves, draws, s.changed);
}

// Runs the policy iteration and stores its best policy as a Q-table: Q = 1 for the chosen
// r-action of each r-state, which the learned strategy plays greedily (falling back to the
// hand-made choice as the optimiser did).
Optimization optimize(const RSpaceOptions& o, Defender defender) {
    const auto path = store::database_path(o.db);
    auto db = store::open_for_writing(path);  // refused files fail before the long part
    Optimization out;
    out.name = o.name.empty() ? "best-" + std::string(to_string(defender)) : o.name;
    out.defender = defender;
    out.database = path.string();
    const Tablebase tb = load_tablebase(path, o.quiet || o.json);
    const PositionGraph graph(tb);
    const krk::KrkTables tables(graph, tb);
    const bool progress = !o.quiet && !o.json;
    // The starts: the hand-made strategy, each --from policy, each random one.
    std::vector<std::pair<std::string, krk::RSpacePolicy>> starts{{"hand-made", {}}};
    for (const auto& name : o.from)
        starts.emplace_back("policy " + name,
                            rspace_policy_of(load_policy(path, name, spec_of(DomainId::Krk))));
    for (int k = 0; k < o.random_starts; ++k) {
        const std::uint64_t seed = o.seed + std::uint64_t(k);
        starts.emplace_back(fmt::format("random seed {}", seed),
                            krk::random_rspace_policy(tables, seed));
    }
    const auto start = std::chrono::steady_clock::now();
    for (const auto& [label, policy] : starts) {
        if (progress) fmt::print(stderr, "start: {}\n", label);
        StartResult r{label, krk::optimize_rspace(tables, defender, policy, o.max_iterations,
                                                  [&](const krk::OptimizeStep& s) {
                                                      if (progress) print_progress(s);
                                                  })};
        if (out.starts.empty() || r.result.best_mean < out.result.best_mean) out.result = r.result;
        out.starts.push_back(std::move(r));
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const PolicyIdentity who{.name = out.name,
                             .experiment = "",  // default_experiment(name)
                             .seed = 0,
                             .episodes = static_cast<std::int64_t>(out.result.steps.size())};
    const store::PolicyRow row = rspace_policy_row(who, defender);
    store::save_policy(db, row, to_rows(rspace_policy_table(out.result.best)), {});
    out.best = evaluate_exact(graph, krk::rspace_move_policy(tables, out.result.best), defender);
    return out;
}

Json to_json(const Optimization& r) {
    Json steps = Json::array();
    for (const auto& s : r.result.steps)
        steps.push_back({{"iteration", s.iteration},
                         {"mean_white_moves", finite_or_null(s.mean_white_moves)},
                         {"forced_draw_starts", s.forced_draw_starts},
                         {"changed", s.changed}});
    Json j;
    j["name"] = r.name;
    j["defender"] = to_string(r.defender);
    j["ending"] = ending_name(r.result.ending);
    j["iterations"] = std::move(steps);
    Json starts = Json::array();
    int reached = 0;
    for (const auto& st : r.starts) {
        const bool best = std::abs(st.result.best_mean - r.result.best_mean) < 1e-9;
        reached += best;
        starts.push_back({{"start", st.start},
                          {"best_mean_white_moves", finite_or_null(st.result.best_mean)},
                          {"iterations", st.result.steps.size()},
                          {"dampings", st.result.dampings},
                          {"ending", ending_name(st.result.ending)},
                          {"reached_best", best}});
    }
    j["starts"] = std::move(starts);
    j["starts_reaching_best"] = reached;
    j["best_mean_white_moves"] = finite_or_null(r.best.mean_white_moves);
    j["forced_draw_starts"] = r.best.forced_draw_starts;
    j["r_states"] = r.result.best.size();
    j["seconds"] = r.seconds;
    return j;
}

void print_text(const Optimization& r) {
    fmt::print(
        "best r-space policy against the {} defender: {:.4f} white moves (exact), {} "
        "forced-draw starts\n",
        to_string(r.defender), r.best.mean_white_moves, r.best.forced_draw_starts);
    int reached = 0;
    for (const auto& st : r.starts) {
        const bool best = std::abs(st.result.best_mean - r.result.best_mean) < 1e-9;
        reached += best;
        fmt::print("  from {}: {:.4f} after {} iterations ({} dampings), ended by {}{}\n", st.start,
                   st.result.best_mean, st.result.steps.size(), st.result.dampings,
                   ending_name(st.result.ending), best ? "  <- the best found" : "");
    }
    fmt::print(
        "  the best found, by {} of {} starts ({:.1f} s in all); stored as policy '{}' in "
        "'{}'\n",
        reached, r.starts.size(), r.seconds, r.name, r.database);
    fmt::print("  play it with: rookie eval --strategy learned --policy {}\n", r.name);
}

}  // namespace

int run_rspace(const RSpaceOptions& o) {
    if (o.optimize) {
        const auto defender = parse_defender(o.defender);
        if (!defender) {
            fmt::print(stderr, "rookie rspace optimize: unknown defender '{}'\n", o.defender);
            return code(ExitCode::Usage);
        }
        const Optimization r = optimize(o, *defender);
        if (o.json)
            print_json(to_json(r));
        else
            print_text(r);
        return code(ExitCode::Success);
    }
    const RSpaceReport r = survey();
    if (o.json)
        print_json(to_json(r));
    else
        print_text(r);
    return code(ExitCode::Success);
}

}  // namespace rookie
