#pragma once
// The JSON forms of the tablebase service's answers (experiments/probe.hpp): what `rookie
// tablebase ... --json` writes, one document a line, and what a server would send. docs/cli.md
// lists the fields.

#include <nlohmann/json.hpp>

#include "experiments/probe.hpp"

namespace rookie {

/// {"fen", "error"} for a bad FEN, else {"fen", "size" (n x n only), "stm", "result": "win" |
/// "draw" | "mated", "dtm" (null for a draw), "best": the best moves in UCI}.
[[nodiscard]] nlohmann::ordered_json probe_json(const ProbeAnswer& a);

/// The table's figures: the counts, the longest mates, the mean DTM and the histograms.
[[nodiscard]] nlohmann::ordered_json stats_json(const TablebaseStats& s);
[[nodiscard]] nlohmann::ordered_json stats_json(const sized::SizedStats& s);

/// A build: the database, the phases in ms, the rounds, and stats_json of the table.
[[nodiscard]] nlohmann::ordered_json build_json(const TablebaseBuild& b);
[[nodiscard]] nlohmann::ordered_json build_json(const SizedTablebaseBuild& b);

}  // namespace rookie
