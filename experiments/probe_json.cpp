#include "experiments/probe_json.hpp"

#include <string>

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

std::string_view result_name(Outcome outcome) {
    switch (outcome) {
        case Outcome::Win:
            return "win";
        case Outcome::Draw:
            return "draw";
        case Outcome::Mated:
            return "mated";
    }
    return "";
}

}  // namespace

Json probe_json(const ProbeAnswer& a) {
    Json j;
    j["fen"] = a.fen;
    if (a.error) {
        j["error"] = *a.error;
        return j;
    }
    if (a.size != 8) j["size"] = a.size;
    j["stm"] = std::string(1, a.stm);
    j["result"] = result_name(a.probe.outcome);
    j["dtm"] = a.probe.dtm ? Json(*a.probe.dtm) : Json(nullptr);
    j["best"] = a.best_uci();
    return j;
}

Json stats_json(const TablebaseStats& s) {
    auto list = [](const std::array<long, MaxDtm + 1>& h, int from) {
        Json out = Json::array();
        for (int n = from; n <= MaxDtm; ++n) out.push_back(h[static_cast<std::size_t>(n)]);
        return out;
    };
    Json j;
    j["legal_white"] = s.legal[0];
    j["legal_black"] = s.legal[1];
    j["unique_white"] = s.unique[0];
    j["unique_black"] = s.unique[1];
    j["mated"] = s.mated;
    j["stalemated"] = s.stalemated;
    j["draws"] = s.draws;
    j["draw_classes"] = s.draw_classes;
    j["longest_white"] = s.longest[0];
    j["longest_black"] = s.longest[1];
    j["mean_white_dtm"] = s.mean_white_dtm;
    j["white_histogram"] = list(s.histogram[0], 1);
    j["black_histogram"] = list(s.histogram[1], 0);
    j["black_class_histogram"] = list(s.black_class_histogram, 0);
    return j;
}

Json stats_json(const sized::SizedStats& s) {
    Json j;
    j["size"] = s.size;
    j["legal_white"] = s.legal[0];
    j["legal_black"] = s.legal[1];
    j["mated"] = s.mated;
    j["stalemated"] = s.stalemated;
    j["draws"] = s.draws;
    j["white_not_won"] = s.white_not_won;
    j["longest_white"] = s.longest;
    j["mean_white_dtm"] = s.mean_white_dtm;
    Json white = Json::array(), black = Json::array(), plies = Json::array();
    for (std::size_t d = 1; d < s.white_histogram.size(); ++d)
        white.push_back(s.white_histogram[d]);
    for (long c : s.black_histogram) black.push_back(c);
    for (long c : s.ply_classes) plies.push_back(c);
    j["white_histogram"] = white;
    j["black_histogram"] = black;
    if (!s.ply_classes.empty()) j["ply_classes"] = plies;
    return j;
}

Json build_json(const TablebaseBuild& b) {
    Json j;
    j["database"] = b.database;
    j["phases_ms"] = {{"classify", b.timings.classify * 1e3},
                      {"propagate", b.timings.propagate * 1e3},
                      {"finish", b.timings.finish * 1e3},
                      {"store", b.store_ms}};
    j["rounds"] = b.timings.iterations;
    j["stats"] = stats_json(b.stats);
    return j;
}

Json build_json(const SizedTablebaseBuild& b) {
    const sized::SizedTimings& t = b.timings;
    Json j;
    j["database"] = b.database;
    j["size"] = b.size;
    j["phases_ms"] = {{"classify", t.classify * 1e3},
                      {"propagate", t.propagate * 1e3},
                      {"build", b.build_ms},
                      {"store", b.store_ms}};
    j["rounds"] = t.rounds;
    j["working_bytes"] = t.working_bytes;
    j["stats"] = stats_json(b.stats);
    return j;
}

}  // namespace rookie
