#include "bench/stockfish.hpp"

#include <chrono>
#include <stdexcept>

#include <unistd.h>

#include "base/child_process.hpp"

namespace rookie {

namespace {

// Reads lines until one starts with `prefix`; throws when Stockfish goes quiet for too long.
std::string expect_line(ChildProcess& sf, const std::string& prefix) {
    for (;;) {
        const auto line = sf.read_line(std::chrono::minutes(5));
        if (!line)
            throw std::runtime_error("stockfish stopped answering (waiting for '" + prefix + "')");
        if (line->rfind(prefix, 0) == 0) return *line;
    }
}

}  // namespace

bool stockfish_available(const std::string& path) {
    return access(path.c_str(), X_OK) == 0;
}

std::vector<StockfishPerft> stockfish_perft(const std::vector<std::string>& fens, int depth,
                                            const std::string& path) {
    if (!stockfish_available(path)) throw std::runtime_error("stockfish not found at " + path);
    ChildProcess sf({path});
    sf.write_line("uci");
    expect_line(sf, "uciok");
    sf.write_line("setoption name Threads value 1");
    sf.write_line("isready");
    expect_line(sf, "readyok");

    std::vector<StockfishPerft> results;
    for (const auto& fen : fens) {
        sf.write_line("position fen " + fen);
        const auto start = std::chrono::steady_clock::now();
        sf.write_line("go perft " + std::to_string(depth));
        const std::string line = expect_line(sf, "Nodes searched:");
        const auto stop = std::chrono::steady_clock::now();
        StockfishPerft r;
        r.nodes = std::stoull(line.substr(line.find(':') + 1));
        r.seconds = std::chrono::duration<double>(stop - start).count();
        results.push_back(r);
    }
    sf.write_line("quit");
    sf.wait();
    return results;
}

}  // namespace rookie
