#include "experiments/probe_json.hpp"

#include <string>

#include "base/enum_names.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

constexpr EnumName<Outcome> ResultNames[] = {
    {Outcome::Win, "win"}, {Outcome::Draw, "draw"}, {Outcome::Mated, "mated"}};

// A histogram's counts from index `from` on (1: no DTM 0 with white to move), as an array.
template <class Counts>
Json counts_from(const Counts& counts, std::size_t from) {
    Json out = Json::array();
    for (std::size_t n = from; n < counts.size(); ++n) out.push_back(counts[n]);
    return out;
}

// The counts both boards' tables have, under the same keys.
template <class Stats>
Json outcome_counts(const Stats& s) {
    return {{"legal_white", s.legal[0]},
            {"legal_black", s.legal[1]},
            {"mated", s.mated},
            {"stalemated", s.stalemated},
            {"draws", s.draws}};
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
    j["result"] = name_of(ResultNames, a.probe.outcome);
    j["dtm"] = a.probe.dtm ? Json(*a.probe.dtm) : Json(nullptr);
    j["best"] = a.best_uci();
    return j;
}

Json stats_json(const TablebaseStats& s) {
    Json j = outcome_counts(s);
    j["unique_white"] = s.unique[0];
    j["unique_black"] = s.unique[1];
    j["draw_classes"] = s.draw_classes;
    j["longest_white"] = s.longest[0];
    j["longest_black"] = s.longest[1];
    j["mean_white_dtm"] = s.mean_white_dtm;
    j["white_histogram"] = counts_from(s.histogram[0], 1);
    j["black_histogram"] = counts_from(s.histogram[1], 0);
    j["black_class_histogram"] = counts_from(s.black_class_histogram, 0);
    return j;
}

Json stats_json(const sized::SizedStats& s) {
    Json j{{"size", s.size}};
    j.update(outcome_counts(s));
    j["white_not_won"] = s.white_not_won;
    j["longest_white"] = s.longest;
    j["mean_white_dtm"] = s.mean_white_dtm;
    j["white_histogram"] = counts_from(s.white_histogram, 1);
    j["black_histogram"] = counts_from(s.black_histogram, 0);
    if (!s.ply_classes.empty()) j["ply_classes"] = counts_from(s.ply_classes, 0);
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
