#include "bench/train_bench.hpp"

#include <chrono>

#include "bench/median.hpp"
#include "domains/krk/domain.hpp"
#include "learner/train.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

std::vector<BenchFigure> run_train_bench(int repeat) {
    using Clock = std::chrono::steady_clock;
    auto seconds = [](Clock::time_point t) {
        return std::chrono::duration<double>(Clock::now() - t).count();
    };
    const Tablebase tb = build_tablebase();
    const PositionGraph graph(tb);
    auto start = Clock::now();
    const krk::KrkTables tables(graph, tb);
    const double tabulate = seconds(start);

    learn::LearnerSettings set;
    set.schedule = learn::AlphaSchedule::Visits;
    std::vector<double> fast, slow;
    for (int r = 0; r < repeat; ++r) {
        constexpr long Games = 50'000;
        krk::KrkTableDomain domain(Defender::Random, tables);
        learn::QTable q;
        learn::Rng rng(static_cast<std::uint64_t>(r + 1));
        start = Clock::now();
        static_cast<void>(learn::train(domain, q, set, rng, 0, Games));
        fast.push_back(double(Games) / seconds(start));

        constexpr long SlowGames = 1'000;
        krk::KrkDomain direct(Defender::Random, tb);
        learn::QTable q2;
        start = Clock::now();
        static_cast<void>(learn::train(direct, q2, set, rng, 0, SlowGames));
        slow.push_back(double(SlowGames) / seconds(start));
    }
    return {
        {"tabulate r-states and r-actions of all positions", tabulate * 1e3, "ms", ""},
        {"KRK training games per second, tables, one core", median(fast), "/s", ">= 100000 /s"},
        {"KRK training games per second, relations computed each step", median(slow), "/s", ""}};
}

}  // namespace rookie
