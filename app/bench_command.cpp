#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "bench/perft_bench.hpp"
#include "bench/relations_bench.hpp"
#include "bench/stockfish.hpp"
#include "bench/tablebase_bench.hpp"
#include "bench/train_bench.hpp"

namespace rookie {

namespace {

int bench_perft(const BenchOptions& options, bool& first_json_field) {
    if (!options.json && options.stockfish && !stockfish_available())
        fmt::print(stderr, "rookie bench: {} not found; timing rookie alone\n", StockfishPath);
    const auto rows = run_perft_bench(options.perft_depth, options.repeat, options.stockfish);

    bool mismatch = false;
    double rookie_nodes = 0, rookie_seconds = 0, sf_nodes = 0, sf_seconds = 0;
    std::string json_rows;
    for (const auto& row : rows) {
        rookie_nodes += double(row.rookie.nodes);
        rookie_seconds += row.rookie.seconds;
        std::string line = fmt::format("perft {} {:<34} {:>11} leaves {:7.3f} s {:7.1f} M/s",
                                       options.perft_depth, row.fen, row.rookie.nodes,
                                       row.rookie.seconds, row.rookie.leaves_per_second() / 1e6);
        std::string json =
            fmt::format("{{\"fen\":{},\"nodes\":{},\"seconds\":{:.6f},\"leaves_per_second\":{:.0f}",
                        json_string(row.fen), row.rookie.nodes, row.rookie.seconds,
                        row.rookie.leaves_per_second());
        if (const auto& sf = row.stockfish) {
            sf_nodes += double(sf->nodes);
            sf_seconds += sf->seconds;
            const double ratio = row.rookie.leaves_per_second() / sf->leaves_per_second();
            const bool same = sf->nodes == row.rookie.nodes;
            mismatch |= !same;
            line += fmt::format(" | stockfish {:7.3f} s {:7.1f} M/s | {:5.2f}x{}", sf->seconds,
                                sf->leaves_per_second() / 1e6, ratio,
                                same ? "" : fmt::format("  MISMATCH: stockfish {}", sf->nodes));
            json += fmt::format(
                ",\"stockfish_nodes\":{},\"stockfish_seconds\":{:.6f},"
                "\"stockfish_leaves_per_second\":{:.0f},\"ratio\":{:.3f}",
                sf->nodes, sf->seconds, sf->leaves_per_second(), ratio);
        }
        if (!json_rows.empty()) json_rows += ",";
        json_rows += json + "}";
        if (!options.json) fmt::print("{}\n", line);
    }

    const double rookie_rate = rookie_nodes / rookie_seconds;
    std::string total =
        fmt::format("perft {} total {:>41.0f} leaves {:7.3f} s {:7.1f} M/s", options.perft_depth,
                    rookie_nodes, rookie_seconds, rookie_rate / 1e6);
    std::string json_total = fmt::format("\"leaves_per_second\":{:.0f}", rookie_rate);
    if (sf_seconds > 0) {
        const double sf_rate = sf_nodes / sf_seconds;
        total += fmt::format(" | stockfish {:7.3f} s {:7.1f} M/s | {:5.2f}x", sf_seconds,
                             sf_rate / 1e6, rookie_rate / sf_rate);
        json_total += fmt::format(",\"stockfish_leaves_per_second\":{:.0f},\"ratio\":{:.3f}",
                                  sf_rate, rookie_rate / sf_rate);
    }
    if (options.json) {
        fmt::print(
            "{}\"perft\":{{\"depth\":{},\"repeat\":{},\"positions\":[{}],{},\"mismatch\":{}}}",
            first_json_field ? "" : ",", options.perft_depth, options.repeat, json_rows, json_total,
            mismatch ? "true" : "false");
        first_json_field = false;
    } else {
        fmt::print("{}\n", total);
    }
    if (mismatch) {
        fmt::print(stderr, "rookie bench: perft counts differ from Stockfish's\n");
        return code(ExitCode::Verification);
    }
    return code(ExitCode::Success);
}

}  // namespace

int print_figures(std::string_view group, const std::vector<BenchFigure>& figures,
                  const BenchOptions& options, bool& first_json_field) {
    std::string json;
    for (const auto& f : figures) {
        if (!options.json)
            fmt::print("{} {:<68} {:>12.3f} {:<2}{}\n", group, f.name, f.value, f.unit,
                       f.target.empty() ? "" : "  (target " + f.target + ")");
        json += fmt::format("{}{{\"name\":{},\"value\":{:.6f},\"unit\":\"{}\"}}",
                            json.empty() ? "" : ",", json_string(f.name), f.value, f.unit);
    }
    if (options.json) {
        fmt::print("{}\"{}\":[{}]", first_json_field ? "" : ",", group, json);
        first_json_field = false;
    }
    return code(ExitCode::Success);
}

int run_bench(const BenchOptions& options) {
    bool first = true;
    if (options.json) fmt::print("{{");
    int status = code(ExitCode::Success);
    try {
        if (options.what == "perft" || options.what == "all") status = bench_perft(options, first);
        if (options.what == "tablebase" || options.what == "all")
            status = std::max(
                status,
                print_figures("tablebase", run_tablebase_bench(options.repeat), options, first));
        if (options.what == "train" || options.what == "all")
            status = std::max(
                status, print_figures("train", run_train_bench(options.repeat), options, first));
        if (options.what == "relations" || options.what == "all")
            status = std::max(
                status,
                print_figures("relations", run_relations_bench(options.repeat), options, first));
    } catch (const std::exception& e) {
        if (options.json) fmt::print("}}\n");
        fmt::print(stderr, "rookie bench: {}\n", e.what());
        return code(ExitCode::Failure);
    }
    if (options.json) fmt::print("}}\n");
    return status;
}

}  // namespace rookie
