#pragma once
// Stockfish as an oracle: perft counts of arbitrary positions through its `go perft` command.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rookie {

inline constexpr const char* StockfishPath = "/usr/games/stockfish";

/// True when Stockfish is installed at `path`.
[[nodiscard]] bool stockfish_available(const std::string& path = StockfishPath);

struct StockfishPerft {
    std::uint64_t nodes = 0;
    double seconds = 0;  // wall time from sending `go perft` to reading its node count
};

/// Runs `position fen F` + `go perft depth` for each FEN in one Stockfish process (one thread).
/// Throws std::runtime_error if Stockfish cannot be started or stops answering.
[[nodiscard]] std::vector<StockfishPerft> stockfish_perft(const std::vector<std::string>& fens,
                                                          int depth,
                                                          const std::string& path = StockfishPath);

}  // namespace rookie
