#pragma once
// What the Python module's KRK parts share: the 8x8 tablebase (built in memory, a few
// milliseconds), the game graph and the per-position r-states, r-actions and replies
// (domains/krk/domain.hpp's KrkTables, about a second), built once on first use.
//
// The board view's fixed move encoding: action = 64 * piece + to, piece 0 the white king and 1
// the rook, `to` the target square (a1 = 0, b1 = 1, ..., h8 = 63): 128 actions, of which a
// position offers its legal moves.

#include <cstdint>

#include "board/move.hpp"
#include "board/position.hpp"
#include "domains/krk/domain.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie::python {

inline constexpr int BoardActions = 128;
inline constexpr int BoardPlanes = 3;  // white king, white rook, black king

struct KrkContext {
    KrkContext();
    Tablebase tb;
    PositionGraph graph;
    krk::KrkTables tables;
};

/// The shared context, built on the first call (thread-safe).
[[nodiscard]] const KrkContext& krk_context();

[[nodiscard]] constexpr int encode_move(const Position& p, Move m) {
    return (m.from() == p.white_king ? 0 : 64) + index(m.to());
}

/// Writes p's planes (BoardPlanes x 64 bytes, square a1 = 0 in each) to `out`.
void write_planes(const Position& p, std::uint8_t* out);

}  // namespace rookie::python
