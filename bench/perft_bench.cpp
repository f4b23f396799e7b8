#include "bench/perft_bench.hpp"

#include <algorithm>
#include <chrono>

#include "base/statistics.hpp"
#include "bench/stockfish.hpp"
#include "board/fen.hpp"
#include "board/perft.hpp"

namespace rookie {

namespace {

std::vector<PerftBenchRow> time_positions(int depth, int repeat, bool with_stockfish) {
    std::vector<std::string> fens(PerftBenchPositions.begin(), PerftBenchPositions.end());
    std::vector<PerftBenchRow> rows;
    for (const auto& fen : fens) {
        const Position p = parse_fen_oriented(fen).value().position;
        PerftBenchRow row{fen, {}, std::nullopt};
        std::vector<double> times;
        for (int i = 0; i < repeat; ++i) {
            const auto start = std::chrono::steady_clock::now();
            row.rookie.nodes = perft(p, depth);
            times.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        row.rookie.seconds = median(times);
        rows.push_back(row);
    }
    if (with_stockfish && stockfish_available()) {
        std::vector<std::vector<double>> times(fens.size());
        for (int i = 0; i < repeat; ++i) {
            const auto results = stockfish_perft(fens, depth);
            for (std::size_t k = 0; k < fens.size(); ++k) {
                times[k].push_back(results[k].seconds);
                rows[k].stockfish = PerftTiming{results[k].nodes, 0};
            }
        }
        for (std::size_t k = 0; k < fens.size(); ++k) rows[k].stockfish->seconds = median(times[k]);
    }
    return rows;
}

}  // namespace

PerftBench run_perft_bench(int depth, int repeat, bool with_stockfish) {
    PerftBench b{depth, repeat, time_positions(depth, repeat, with_stockfish), {}, {}, false};
    for (const auto& row : b.rows) {
        b.rookie.nodes += row.rookie.nodes;
        b.rookie.seconds += row.rookie.seconds;
        if (const auto& sf = row.stockfish) {
            b.stockfish.nodes += sf->nodes;
            b.stockfish.seconds += sf->seconds;
            b.mismatch |= sf->nodes != row.rookie.nodes;
        }
    }
    return b;
}

}  // namespace rookie
