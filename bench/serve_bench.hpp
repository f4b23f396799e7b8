#pragma once
// `rookie bench serve`: the real `rookie serve` under load, as a client sees it. The binary
// (this one, /proc/self/exe) is started on a scratch database holding the 8x8 table, on a port
// of its choosing, with 8 server threads; then
//   - 8 concurrent keep-alive clients send /standard probes of random positions: requests per
//     second and the p50 and p99 latency of one request;
//   - 100,000 requests spread over the same 8 clients, one in four hostile (malformed FENs,
//     illegal positions, bad sizes and strategies, paths outside the files, 9 KB URLs, POSTs):
//     how many got a wrong status or no answer, whether the server still runs after, and
//     whether the database is byte-identical.

#include <vector>

#include "bench/tablebase_bench.hpp"  // BenchFigure

namespace rookie {

/// The figures, each the median of `repeat` runs of the probe load (the hostile mix runs once).
[[nodiscard]] std::vector<BenchFigure> run_serve_bench(int repeat);

}  // namespace rookie
