#pragma once
// `rookie bench perft`: rookie's perft against Stockfish's on the docs/reference.md positions.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rookie {

/// The five perft positions of docs/reference.md.
inline constexpr std::array<const char*, 5> PerftBenchPositions = {
    "8/8/8/4k3/8/8/8/R3K3 w - - 0 1", "8/8/8/8/8/2k5/1R6/K7 w - - 0 1",
    "8/8/8/8/8/8/1Rk5/K7 b - - 0 1", "4k3/8/8/8/8/8/8/4K2R w - - 0 1",
    "8/8/3k4/8/8/3K4/8/7R w - - 0 1"};

struct PerftTiming {
    std::uint64_t nodes = 0;
    double seconds = 0;  // median over the repeats
    [[nodiscard]] double leaves_per_second() const {
        return seconds > 0 ? double(nodes) / seconds : 0;
    }
};

struct PerftBenchRow {
    std::string fen;
    PerftTiming rookie;
    std::optional<PerftTiming> stockfish;  // absent when Stockfish is not installed or not asked
};

/// perft on the reference positions, rookie's timings beside Stockfish's where it ran.
struct PerftBench {
    int depth = 0, repeat = 0;
    std::vector<PerftBenchRow> rows;
    PerftTiming rookie, stockfish;  // totals; stockfish.seconds = 0 when it did not run
    bool mismatch = false;          // a node count differs from Stockfish's
};

/// Times perft(depth) on each position `repeat` times with rookie and, if `with_stockfish`,
/// as many times with Stockfish's `go perft`, keeping the median time of each.
[[nodiscard]] PerftBench run_perft_bench(int depth, int repeat, bool with_stockfish);

}  // namespace rookie
