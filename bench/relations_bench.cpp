#include "bench/relations_bench.hpp"

#include <chrono>

#include "base/statistics.hpp"
#include "base/stopwatch.hpp"
#include "board/index.hpp"
#include "ractions/ractions.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;
volatile std::uint32_t relations_sink = 0;
}  // namespace

std::vector<BenchFigure> run_relations_bench(int repeat) {
    std::vector<Position> positions;
    for (std::uint32_t i = 0; i < IndexSize / 2; ++i) {
        const Position p = position_from_index(i);
        if (is_legal(p)) positions.push_back(p);
    }
    std::vector<double> rstate_rate, instantiate_rate;
    for (int r = 0; r < repeat; ++r) {
        std::uint32_t sum = 0;
        auto start = Clock::now();
        for (const Position& p : positions) sum += krk::rstate(p);
        double s = seconds_since(start);
        rstate_rate.push_back(double(positions.size()) / s);

        start = Clock::now();
        for (const Position& p : positions) {
            const krk::Analysis a = krk::analyse(p);
            const krk::RState st = krk::rstate(p, a);
            for (const auto& ra : krk::raction_table())
                if (krk::applicable(ra, st))
                    sum += static_cast<std::uint32_t>(ra.instantiate(p, a).size());
        }
        s = seconds_since(start);
        instantiate_rate.push_back(double(positions.size()) / s);
        relations_sink = sum;
    }
    return {{"r-state (26 relations), positions per second", median(rstate_rate), "/s", ""},
            {"r-state and every applicable r-action's moves, positions per second",
             median(instantiate_rate), "/s", ""}};
}

}  // namespace rookie
