#include "bench/tablebase_bench.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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

// The median of `runs` timings of `f`, in ms.
template <class F>
double median_ms(int runs, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) t.push_back(time_ms(f));
    return median(t);
}

// What one board's build, store and load figures are called, their targets, and how many runs
// each takes (the median is kept).
struct TableFigures {
    std::string build, build_target;
    std::string write, write_target;
    std::string load, load_target;
    int builds = 1, writes = 1, loads = 1;
};

// Times `build()` (the table in memory), `write(db)` (stored in a new SQLite file) and
// `load(db)` (read back), the same way on every board.
template <class Build, class Write, class Load>
void time_table(const TableFigures& f, Build build, Write write, Load load,
                std::vector<BenchFigure>& out) {
    namespace fs = std::filesystem;
    out.push_back({f.build, median_ms(f.builds, build), "ms", f.build_target});
    const fs::path dir =
        fs::temp_directory_path() / ("rookie-bench-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir);
    std::vector<double> t;
    for (int i = 0; i < f.writes; ++i) {
        fs::remove(dir / "tb.db");
        t.push_back(time_ms([&] {
            auto db = store::open_for_writing(dir / "tb.db");
            write(db);
        }));
    }
    out.push_back({f.write, median(t), "ms", f.write_target});
    out.push_back({f.load,
                   median_ms(f.loads,
                             [&] {
                                 auto db = store::open_for_reading(dir / "tb.db");
                                 load(*db);
                             }),
                   "ms", f.load_target});
    fs::remove_all(dir);
}

// The 16 x 16 table (one core), stored and loaded; the hand-made strategy evaluated exactly on
// 12 x 12 (every core) and 16 x 16 (one core, as issue 25's target is set).
void sized_figures(int repeat, std::vector<BenchFigure>& out) {
    sized::SizedTablebase tb;
    const TableFigures figures{"16x16 retrograde build in memory (one core)",
                               "<= 1000 ms",
                               "16x16 write to a new SQLite file",
                               "build + write <= 5000 ms",
                               "16x16 load from SQLite into memory",
                               "",
                               std::max(repeat, 3),
                               repeat,
                               repeat};
    time_table(
        figures, [&] { tb = sized::build_sized_tablebase(16); },
        [&](auto& db) {
            store::write_sized_tablebase(db, 16, tb.values(Color::White), tb.values(Color::Black),
                                         0);
        },
        [&](auto& db) {
            const auto stored = store::read_sized_tablebase(db, 16);
            tb = sized::SizedTablebase(16, stored->white, stored->black);
        },
        out);

    const sized::SizedTablebase twelve = sized::build_sized_tablebase(12);
    const sized::SizedGraph graph(twelve);
    out.push_back({"12x12 exact evaluation, hand-made strategy vs random king (every core)",
                   median_ms(repeat,
                             [&] {
                                 static_cast<void>(evaluate_exact(graph, krk::sized_manual_policy(),
                                                                  Defender::Random,
                                                                  PolicySymmetry::Symmetric));
                             }),
                   "ms", ""});
    // Once, whatever the repeat count: some ten seconds, most of it the graph's components and
    // the relations of the 1.8 million starts that represent the 14 million.
    const sized::SizedGraph sixteen(tb);
    out.push_back(
        {"16x16 exact evaluation, hand-made strategy vs optimal defender (one core)", time_ms([&] {
             static_cast<void>(evaluate_exact(sixteen, krk::sized_manual_policy(),
                                              Defender::Optimal, PolicySymmetry::Symmetric, 1));
         }),
         "ms", "<= 15000 ms (goal 5000)"});
}

// The median over `repeat` runs of the mean time of one probe of a random legal position (4096
// of them, the index computed each time), in ns.
double median_probe_ns(const Tablebase& tb, int repeat) {
    std::vector<Position> positions;
    for (std::uint32_t i = 0; i < IndexSize && positions.size() < 4096; i += 61)
        if (tb.value(i) != IllegalValue) positions.push_back(position_from_index(i));
    if (positions.size() != 4096) throw std::logic_error("probe sample is not 4096 positions");
    std::vector<double> t;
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
    return median(t);
}

}  // namespace

std::vector<BenchFigure> run_tablebase_bench(int repeat) {
    std::vector<BenchFigure> out;
    Tablebase tb, loaded;
    const TableFigures figures{"retrograde build in memory",
                               "<= 10 ms",
                               "write to a new SQLite file",
                               "<= 500 ms",
                               "load from SQLite into memory",
                               "<= 50 ms",
                               std::max(repeat, 5),
                               repeat,
                               std::max(repeat, 5)};
    time_table(
        figures, [&] { tb = build_tablebase(); },
        [&](auto& db) { store::write_tablebase(db, tb.values(), 0); },
        [&](auto& db) { loaded = Tablebase(store::read_tablebase(db)->values); }, out);

    out.push_back({"in-memory probe", median_probe_ns(tb, repeat), "ns", "<= 5 ns"});

    std::unique_ptr<PositionGraph> graph;
    out.push_back({"position graph (once per process)",
                   median_ms(repeat, [&] { graph = std::make_unique<PositionGraph>(tb); }), "ms",
                   ""});
    const std::pair<Defender, const char*> defenders[] = {{Defender::Random, "random king"},
                                                          {Defender::Optimal, "optimal defender"}};
    for (const auto& [d, name] : defenders)
        out.push_back({"exact evaluation, tablebase policy vs " + std::string(name),
                       median_ms(repeat,
                                 [&, d = d] {
                                     static_cast<void>(
                                         evaluate_exact(*graph, tablebase_policy(tb), d));
                                 }),
                       "ms", "<= 1000 ms"});
    for (const auto& [d, name] : defenders)
        out.push_back({"8x8 exact evaluation, hand-made strategy vs " + std::string(name),
                       median_ms(repeat,
                                 [&, d = d] {
                                     static_cast<void>(evaluate_exact(*graph, krk::manual_policy(),
                                                                      d,
                                                                      PolicySymmetry::Symmetric));
                                 }),
                       "ms", "<= 300 ms"});
    sized_figures(repeat, out);
    return out;
}

}  // namespace rookie
