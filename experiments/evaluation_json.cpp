#include "experiments/evaluation_json.hpp"

#include <cmath>
#include <string>

#include "ractions/ractions.hpp"

namespace rookie {

using krk::raction_name;

namespace {

using Json = nlohmann::ordered_json;  // keys in the order they are set, as the docs list them

Json finite(double x) {
    return std::isfinite(x) ? Json(x) : Json(nullptr);
}

template <class T>
Json value_or_null(const std::optional<T>& x) {
    return x ? Json(*x) : Json(nullptr);
}

Json to_json(const LossReport& l) {
    Json j = {{"policy", l.policy}, {"optimum", l.optimum}};
    if (!l.split) {
        j["rspace_best"] = nullptr;
        return j;
    }
    j["rspace_best"] = l.split->rspace_best;
    j["representation_loss"] = l.split->representation();
    j["learning_loss"] = l.split->learning();
    j["rstates_differing"] = l.differences.size();
    Json rows = Json::array();
    for (std::size_t i = 0; i < l.differences.size() && i < 20; ++i) {
        const auto& d = l.differences[i];
        rows.push_back({{"rstate", d.rstate},
                        {"relations", krk::describe_rstate(d.rstate)},
                        {"learned", raction_name(d.chosen)},
                        {"best", raction_name(d.reference)},
                        {"visit_share", d.visit_share},
                        {"cost", d.cost},
                        {"example", l.examples[i]}});
    }
    j["costliest_differences"] = rows;
    return j;
}

// On an n x n board there is no loss split; the overrides figure comes with the budget shield.
Json fixed_json(const FixedDefenderReport& f, const ExactEvaluation& e) {
    return {{"name", f.name},
            {"opponent", f.opponent},
            {"holds", e.forced_draw_starts},
            {"optimal_holds", f.optimal_holds}};
}

Json sized_json(const KrkExactResult& r) {
    Json j = evaluation_json(r.strategy, r.e, r.seconds);
    j["size"] = r.size;
    if (r.fixed) j["fixed_defender"] = fixed_json(*r.fixed, r.e);
    if (!r.policy.empty()) {
        j["policy"] = r.policy;
        j["shield"] = r.shield ? to_string(r.shield->mode) : "none";
        if (r.shield) j["shield_bound_max"] = r.shield->bound_max;
        if (r.shield && r.shield->overrides_per_game)
            j["shield_overrides_per_game"] = *r.shield->overrides_per_game;
    }
    return j;
}

Json to_json(const std::array<int, 2>& c) {
    return Json::array({c[0], c[1]});
}

Json to_json(const Path& p) {
    Json cells = Json::array();
    for (const auto& c : p.cells) cells.push_back(to_json(c));
    return {{"steps", p.cells.size() - 1},
            {"success", p.success},
            {"goal", to_json(p.goal)},
            {"passenger", p.passenger ? to_json(*p.passenger) : Json(nullptr)},
            {"pickup_step", p.pickup_step < 0 ? Json(nullptr) : Json(p.pickup_step)},
            {"cells", cells},
            {"actions", p.actions}};
}

}  // namespace

Json evaluation_json(std::string_view strategy, const ExactEvaluation& e, double seconds) {
    return {{"strategy", std::string(strategy)},
            {"defender", std::string(to_string(e.defender))},
            {"mode", "exact"},
            {"starts", e.starts},
            {"mates", e.mates},
            {"mean_white_moves", finite(e.mean_white_moves)},
            {"sd_white_moves", finite(e.sd_white_moves)},
            {"draw_probability", finite(e.draw_probability_mean)},
            {"max_white_moves", finite(e.max_white_moves)},
            {"forced_draw_starts", e.forced_draw_starts},
            {"sweeps", e.sweeps},
            {"converged", e.converged},
            {"seconds", seconds}};
}

Json evaluation_json(const KrkExactResult& r) {
    if (r.size != 8) return sized_json(r);
    Json j = evaluation_json(r.strategy, r.e, r.seconds);
    j["defender"] = to_string(r.defender);
    if (!r.policy.empty()) j["policy"] = r.policy;
    j["shield"] = r.shield ? Json(to_string(r.shield->mode)) : Json(nullptr);
    if (r.shield) {
        j["shield_bound_max"] = r.shield->bound_max;
        j["shield_overrides_per_game"] =
            r.shield->overrides_per_game ? Json(*r.shield->overrides_per_game) : Json(nullptr);
    }
    if (r.losses) j.update(to_json(*r.losses));
    if (r.fixed) j["fixed_defender"] = fixed_json(*r.fixed, r.e);
    return j;
}

Json evaluation_json(const KrkProtocolResult& r) {
    const PlayedFigures& g = r.games;
    Json j = {{"strategy", r.strategy},
              {"defender", to_string(r.defender)},
              {"mode", "protocol"},
              {"positions", r.positions},
              {"repeat", r.repeat},
              {"seed", r.seed},
              {"games", g.games},
              {"mates", g.mates},
              {"mean_white_moves", finite(g.mean_white_moves)},
              {"sd_white_moves", finite(g.sd_white_moves)},
              {"draw_probability", finite(g.draw_fraction)},
              {"max_white_moves", g.max_white_moves},
              {"forced_draw_starts", nullptr}};
    if (r.size != 8) j["size"] = r.size;  // as the exact n x n result
    return j;
}

Json evaluation_json(const GreedyResult& r) {
    Json paths = Json::array();
    for (const Path& p : r.paths) paths.push_back(to_json(p));
    return {{"policy", r.policy.name},
            {"domain", r.spec->name},
            {"learned_on", r.learned_on.label()},
            {"environment", r.played_on.label()},
            {"flat", r.played_on.flat},
            {"episodes", r.policy.episodes},
            {"r_states", r.rstates},
            {"pairs", r.pairs},
            {"method", r.a.method},
            {"starts", r.a.starts},
            {"mean_steps", finite(r.a.mean)},
            {"optimal_steps", value_or_null(r.a.optimal)},
            {"success_rate", finite(r.a.success)},
            {"worst_steps", finite(r.a.worst)},
            {"seconds", r.seconds},
            {"paths", paths}};
}

}  // namespace rookie
