#pragma once
// The tablebase in the shape of the Lichess tablebase API (tablebase.lichess.ovh/standard), so
// that a client written for Lichess can point at `rookie serve`. The same conventions as the
// Python module's `Tablebase.probe` (python/rookie/__init__.py), field for field:
//
//   category   "win", "loss" or "draw" for the side to move (the KRK mates are at most 16
//              moves deep, so the fifty-move rule never makes a win cursed: none of Lichess's
//              other categories occurs)
//   dtm        signed plies, the side to move's view: 2D-1 when it mates in D moves, -2D when it
//              is mated after D moves of the winner, 0 when checkmated, null for a draw
//   dtz        equal to dtm for a win or loss (the winner's only zeroing event is the mate: the
//              rook never captures, and the lone king takes the rook only where that draws),
//              0 for a draw or a checkmate; precise_dtz the same (KRK's DTZ is never rounded)
//   checkmate, stalemate, insufficient_material (no rook), variant_win/variant_loss (false)
//   moves      every legal move, best first for the mover, each valued for the opponent after
//              it, with uci, san and zeroing (the rook taken)
//
// Nothing here values a position: the table's probe does (tablebase/tablebase.hpp); this only
// turns the rook side's depth into the side to move's plies.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "tablebase/sized_tablebase.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie::serve {

/// A Lichess-shaped answer, or the parser's message for a FEN it refuses.
struct LichessAnswer {
    nlohmann::ordered_json body;
    std::optional<std::string> error;
};

/// The answer for a FEN on 8x8 (either side may own the rook) or on the table's n x n board.
[[nodiscard]] LichessAnswer lichess_probe(const Tablebase& tb, const std::string& fen);
[[nodiscard]] LichessAnswer lichess_probe(const sized::SizedTablebase& tb, const std::string& fen);

}  // namespace rookie::serve
