#include "bench/tablebase_bench.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "base/statistics.hpp"
#include "domains/krk/policies.hpp"
#include "store/rookie_db.hpp"
#include "store/sized_tablebase_table.hpp"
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

// The 16 x 16 table (one core), stored and loaded; the hand-made strategy evaluated exactly on
// 12 x 12 and 16 x 16 (its relations tabulated on all cores).
void sized_figures(int repeat, std::vector<BenchFigure>& out) {
    namespace fs = std::filesystem;
    std::vector<double> t;
    sized::SizedTablebase tb;
    for (int i = 0; i < std::max(repeat, 3); ++i)
        t.push_back(time_ms([&] { tb = sized::build_sized_tablebase(16); }));
    out.push_back({"16x16 retrograde build in memory (one core)", median(t), "ms", "<= 1000 ms"});
    const fs::path dir =
        fs::temp_directory_path() / ("rookie-bench-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir);
    t.clear();
    for (int i = 0; i < repeat; ++i) {
        fs::remove(dir / "tb.db");
        t.push_back(time_ms([&] {
            auto db = store::open_for_writing(dir / "tb.db");
            store::write_sized_tablebase(db, 16, tb.values(Color::White), tb.values(Color::Black),
                                         0);
        }));
    }
    out.push_back(
        {"16x16 write to a new SQLite file", median(t), "ms", "build + write <= 5000 ms"});
    t.clear();
    for (int i = 0; i < repeat; ++i)
        t.push_back(time_ms([&] {
            auto db = store::open_for_reading(dir / "tb.db");
            const auto stored = store::read_sized_tablebase(*db, 16);
            tb = sized::SizedTablebase(16, stored->white, stored->black);
        }));
    out.push_back({"16x16 load from SQLite into memory", median(t), "ms", ""});
    fs::remove_all(dir);

    const sized::SizedTablebase twelve = sized::build_sized_tablebase(12);
    const sized::SizedGraph graph(twelve);
    t.clear();
    for (int i = 0; i < repeat; ++i)
        t.push_back(time_ms([&] {
            static_cast<void>(evaluate_exact(graph, krk::sized_manual_policy(), Defender::Random,
                                             PolicySymmetry::Symmetric));
        }));
    out.push_back({"12x12 exact evaluation, hand-made strategy vs random king", median(t), "ms",
                   "16x16 <= 30000 ms"});
    // Once, whatever the repeat count: a minute or more, most of it the policy's relations
    // of 14 million starts.
    const sized::SizedGraph sixteen(tb);
    out.push_back({"16x16 exact evaluation, hand-made strategy vs optimal defender", time_ms([&] {
                       static_cast<void>(evaluate_exact(sixteen, krk::sized_manual_policy(),
                                                        Defender::Optimal,
                                                        PolicySymmetry::Symmetric));
                   }),
                   "ms", "<= 15000 ms"});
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
    for (Defender d : {Defender::Random, Defender::Optimal}) {
        t.clear();
        for (int i = 0; i < repeat; ++i)
            t.push_back(time_ms([&] {
                static_cast<void>(
                    evaluate_exact(*graph, krk::manual_policy(), d, PolicySymmetry::Symmetric));
            }));
        out.push_back({"8x8 exact evaluation, hand-made strategy vs " +
                           std::string(d == Defender::Random ? "random king" : "optimal defender"),
                       median(t), "ms", "<= 300 ms"});
    }
    sized_figures(repeat, out);
    return out;
}

}  // namespace rookie
