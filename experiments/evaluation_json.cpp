#include "experiments/evaluation_json.hpp"

#include <cmath>
#include <string>

namespace rookie {

nlohmann::ordered_json evaluation_json(std::string_view strategy, const ExactEvaluation& e,
                                       double seconds) {
    auto finite = [](double x) {
        return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
    };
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

}  // namespace rookie
