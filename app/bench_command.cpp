// `rookie bench`: speed figures, one line each (or one JSON object): perft beside Stockfish's,
// the tablebase, the relations and training.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "bench/perft_bench.hpp"
#include "bench/relations_bench.hpp"
#include "bench/serve_bench.hpp"
#include "bench/stockfish.hpp"
#include "bench/tablebase_bench.hpp"
#include "bench/train_bench.hpp"

namespace rookie {

namespace {

double rate(const PerftTiming& t) {
    return double(t.nodes) / t.seconds;
}

Json to_json(const PerftBench& b) {
    Json positions = Json::array();
    for (const auto& row : b.rows) {
        Json p = {{"fen", row.fen},
                  {"nodes", row.rookie.nodes},
                  {"seconds", row.rookie.seconds},
                  {"leaves_per_second", row.rookie.leaves_per_second()}};
        if (const auto& sf = row.stockfish) {
            p["stockfish_nodes"] = sf->nodes;
            p["stockfish_seconds"] = sf->seconds;
            p["stockfish_leaves_per_second"] = sf->leaves_per_second();
            p["ratio"] = finite_or_null(row.rookie.leaves_per_second() / sf->leaves_per_second());
        }
        positions.push_back(std::move(p));
    }
    Json j = {{"depth", b.depth}, {"repeat", b.repeat}, {"positions", std::move(positions)}};
    j["leaves_per_second"] = finite_or_null(rate(b.rookie));
    if (b.stockfish.seconds > 0) {
        j["stockfish_leaves_per_second"] = finite_or_null(rate(b.stockfish));
        j["ratio"] = finite_or_null(rate(b.rookie) / rate(b.stockfish));
    }
    j["mismatch"] = b.mismatch;
    return j;
}

void print_text(const PerftBench& b) {
    for (const auto& row : b.rows) {
        std::string line =
            fmt::format("perft {} {:<34} {:>11} leaves {:7.3f} s {:7.1f} M/s", b.depth, row.fen,
                        row.rookie.nodes, row.rookie.seconds, row.rookie.leaves_per_second() / 1e6);
        if (const auto& sf = row.stockfish) {
            const bool same = sf->nodes == row.rookie.nodes;
            line += fmt::format(" | stockfish {:7.3f} s {:7.1f} M/s | {:5.2f}x{}", sf->seconds,
                                sf->leaves_per_second() / 1e6,
                                row.rookie.leaves_per_second() / sf->leaves_per_second(),
                                same ? "" : fmt::format("  MISMATCH: stockfish {}", sf->nodes));
        }
        fmt::print("{}\n", line);
    }
    std::string total =
        fmt::format("perft {} total {:>41.0f} leaves {:7.3f} s {:7.1f} M/s", b.depth,
                    double(b.rookie.nodes), b.rookie.seconds, rate(b.rookie) / 1e6);
    if (b.stockfish.seconds > 0)
        total += fmt::format(" | stockfish {:7.3f} s {:7.1f} M/s | {:5.2f}x", b.stockfish.seconds,
                             rate(b.stockfish) / 1e6, rate(b.rookie) / rate(b.stockfish));
    fmt::print("{}\n", total);
}

Json to_json(const std::vector<BenchFigure>& figures) {
    Json j = Json::array();
    for (const auto& f : figures)
        j.push_back({{"name", f.name}, {"value", finite_or_null(f.value)}, {"unit", f.unit}});
    return j;
}

void print_text(std::string_view group, const std::vector<BenchFigure>& figures) {
    for (const auto& f : figures)
        fmt::print("{} {:<68} {:>12.3f} {:<2}{}\n", group, f.name, f.value, f.unit,
                   f.target.empty() ? "" : "  (target " + f.target + ")");
}

struct FigureGroup {
    std::string_view name;
    std::vector<BenchFigure> (*run)(int repeat);
};

constexpr std::array<FigureGroup, 4> FigureGroups = {{{"tablebase", run_tablebase_bench},
                                                      {"train", run_train_bench},
                                                      {"relations", run_relations_bench},
                                                      {"serve", run_serve_bench}}};

// Runs what was asked, printing text as each part ends, or collecting the JSON object in
// `json`; the exit code.
int bench(const BenchOptions& options, Json& json) {
    const auto wanted = [&](std::string_view what) {
        return options.what == what || options.what == "all";
    };
    int status = code(ExitCode::Success);
    if (wanted("perft")) {
        if (!options.json && options.stockfish && !stockfish_available())
            fmt::print(stderr, "rookie bench: {} not found; timing rookie alone\n", StockfishPath);
        const PerftBench b =
            run_perft_bench(options.perft_depth, options.repeat, options.stockfish);
        if (options.json)
            json["perft"] = to_json(b);
        else
            print_text(b);
        if (b.mismatch) {
            fmt::print(stderr, "rookie bench: perft counts differ from Stockfish's\n");
            status = code(ExitCode::Verification);
        }
    }
    for (const auto& group : FigureGroups) {
        if (!wanted(group.name)) continue;
        const auto figures = group.run(options.repeat);
        if (options.json)
            json[std::string(group.name)] = to_json(figures);
        else
            print_text(group.name, figures);
    }
    return status;
}

}  // namespace

int run_bench(const BenchOptions& options) {
    Json json = Json::object();
    try {
        const int status = bench(options, json);
        if (options.json) print_json(json);
        return status;
    } catch (const std::exception& e) {
        if (options.json) print_json(json);  // what was measured before the failure
        fmt::print(stderr, "rookie bench: {}\n", e.what());
        return code(ExitCode::Failure);
    }
}

}  // namespace rookie
