#include "bench/tablebase_bench.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>

#include "bench/median.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

volatile unsigned probe_sink = 0;

template <class F>
double time_ms(F&& f) {
    const auto start = Clock::now();
    f();
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

std::vector<BenchFigure> run_tablebase_bench(int repeat) {
    namespace fs = std::filesystem;
    std::vector<BenchFigure> out;
    std::vector<double> t;
    Tablebase tb;

    for (int i = 0; i < std::max(repeat, 5); ++i)
        t.push_back(time_ms([&] { tb = build_tablebase(); }));
    out.push_back({"retrograde build in memory", median(t), "ms", "<= 10 ms"});

    const fs::path dir =
        fs::temp_directory_path() / ("rookie-bench-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir);
    t.clear();
    for (int i = 0; i < repeat; ++i) {
        fs::remove(dir / "tb.db");
        t.push_back(time_ms([&] {
            auto db = store::open_for_writing(dir / "tb.db");
            store::write_tablebase(db, tb.values(), 0);
        }));
    }
    out.push_back({"write to a new SQLite file", median(t), "ms", "<= 500 ms"});

    t.clear();
    Tablebase loaded;
    for (int i = 0; i < std::max(repeat, 5); ++i)
        t.push_back(time_ms([&] {
            auto db = store::open_for_reading(dir / "tb.db");
            loaded = Tablebase(store::read_tablebase(*db)->values);
        }));
    out.push_back({"load from SQLite into memory", median(t), "ms", "<= 50 ms"});
    fs::remove_all(dir);

    // Probes of random legal positions, the index computed each time.
    std::vector<Position> positions;
    for (std::uint32_t i = 0; i < IndexSize && positions.size() < 4096; i += 61)
        if (tb.value(i) != IllegalValue) positions.push_back(position_from_index(i));
    if (positions.size() != 4096) throw std::logic_error("probe sample is not 4096 positions");
    t.clear();
    constexpr int Probes = 10'000'000;
    for (int i = 0; i < repeat; ++i) {
        unsigned sum = 0;
        const double ms = time_ms([&] {
            for (int k = 0; k < Probes; ++k)
                sum += tb.value(position_index(positions[static_cast<std::size_t>(k) & 4095]));
        });
        probe_sink = sum;  // keeps the loop from being optimised away
        t.push_back(ms * 1e6 / Probes);
    }
    out.push_back({"in-memory probe", median(t), "ns", "<= 5 ns"});

    std::unique_ptr<PositionGraph> graph;
    t.clear();
    for (int i = 0; i < repeat; ++i)
        t.push_back(time_ms([&] { graph = std::make_unique<PositionGraph>(tb); }));
    out.push_back({"position graph (once per process)", median(t), "ms", ""});
    t.clear();
    for (int i = 0; i < repeat; ++i)
        t.push_back(time_ms([&] {
            static_cast<void>(evaluate_exact(*graph, tablebase_policy(tb), Defender::Random));
        }));
    out.push_back(
        {"exact evaluation, tablebase policy vs random king", median(t), "ms", "<= 1000 ms"});
    t.clear();
    for (int i = 0; i < repeat; ++i)
        t.push_back(time_ms([&] {
            static_cast<void>(evaluate_exact(*graph, tablebase_policy(tb), Defender::Optimal));
        }));
    out.push_back(
        {"exact evaluation, tablebase policy vs optimal defender", median(t), "ms", "<= 1000 ms"});
    return out;
}

}  // namespace rookie
