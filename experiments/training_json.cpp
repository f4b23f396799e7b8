#include "experiments/training_json.hpp"

namespace rookie {

using Json = nlohmann::ordered_json;

Json run_json(const RunResult& r, const DomainSpec& spec) {
    const bool krk = spec.id == DomainId::Krk;
    Json j = {{"name", r.name},
              {"domain", spec.name},
              {"environment", r.environment.label()},
              {"flat", r.environment.flat},
              {"seed", r.seed},
              {"episodes", r.episodes},
              {"seconds", r.seconds},
              {"episodes_per_second", r.episodes_per_second},
              {"r_states", r.rstates},
              {"pairs", r.pairs},
              {krk ? "final_mean_white_moves" : "final_mean_steps", r.final_mean.value_or(0)}};
    if (krk) {
        j["exact_mean_white_moves"] = r.greedy.mean;
        j["exact_draw_probability"] = 1 - r.greedy.success;
    } else {
        j["mean_steps"] = r.greedy.mean;
        j["optimal_steps"] = r.greedy.optimal ? Json(*r.greedy.optimal) : Json(nullptr);
        j["success_rate"] = r.greedy.success;
        j["method"] = r.greedy.method;
    }
    return j;
}

Json training_json(const Training& t, const std::vector<RunResult>& results) {
    if (results.size() == 1) return run_json(results[0], t.spec());
    Json runs = Json::array(), curve = Json::array();
    for (const auto& r : results) runs.push_back(run_json(r, t.spec()));
    const CurveAcross c = t.curve_across();
    for (std::size_t i = 0; i < c.x.size(); ++i)
        curve.push_back({{"episode", static_cast<long>(c.x[i])},
                         {"mean", c.mean[i]},
                         {"min", c.lo[i]},
                         {"max", c.hi[i]}});
    return Json{{"runs", runs}, {"curve", curve}};
}

Json policy_row_json(const store::PolicyRow& r) {
    const auto env = environment_of(r);
    return {{"name", r.name},
            {"domain", r.domain},
            {"episodes", r.episodes},
            {"environment", env ? env->label() : std::string()},
            {"experiment", r.experiment},
            {"seed", r.seed},
            {"alpha", r.alpha},
            {"gamma", r.gamma},
            {"epsilon", r.epsilon},
            {"lambda", r.lambda},
            {"traces", r.traces},
            {"method", r.method},
            {"prior", r.prior.starts_with("shuffled") ? "shuffled" : r.prior},
            {"rspace_hash", r.rspace_hash},
            {"current_rspace", current_rspace(r)},
            {"updated_at", r.updated_at}};
}

}  // namespace rookie
