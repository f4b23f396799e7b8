#pragma once
// What the Python module's KRK parts share: the 8x8 tablebase (built in memory, a few
// milliseconds), the game graph and the per-position r-states, r-actions and replies
// (domains/krk/domain.hpp's KrkTables, about a second), built once on first use; and the
// n x n boards' tablebases, each built once on first use (under a second on 16 x 16).
//
// The board view, written once for both boards (board/position.hpp, board/sized.hpp):
//   planes   3 x n x n bytes: the white king, the white rook, the black king; square (file,
//            rank) at [plane, rank, file], so a1 = [.., 0, 0].
//   actions  2 n^2: action = n^2 * piece + to, piece 0 the white king and 1 the rook, `to` the
//            target square n * rank + file (a1 = 0, b1 = 1, ...). On 8x8 that is the encoding
//            the module always had: 64 * piece + to, h8 = 63, 128 actions.
// A position offers its legal moves.

#include <cstdint>
#include <cstring>
#include <string>

#include "board/move.hpp"
#include "board/position.hpp"
#include "board/sized.hpp"
#include "domains/krk/domain.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie::python {

inline constexpr int BoardPlanes = 3;  // white king, white rook, black king

[[nodiscard]] constexpr int board_actions(int size) {
    return 2 * size * size;
}
inline constexpr int BoardActions = board_actions(8);

struct KrkContext {
    KrkContext();
    Tablebase tb;
    PositionGraph graph;
    krk::KrkTables tables;
};

/// The shared 8x8 context, built on the first call (thread-safe).
[[nodiscard]] const KrkContext& krk_context();

/// The n x n board's tablebase (sized::MinSize <= n <= sized::MaxSize), built in memory on the
/// first call for that n and kept (thread-safe).
[[nodiscard]] const sized::SizedTablebase& sized_tablebase(int size);

/// A start on the n x n board given as a FEN: legal, of that size, white to move, the rook on
/// the board, white with a legal move. Throws std::invalid_argument naming what is wrong.
[[nodiscard]] sized::Position parse_start(const std::string& fen, int size);

/// A square's cell in the board view: n * rank + file.
template <class P, class Sq>
[[nodiscard]] constexpr int cell(const P& p, Sq s) {
    return board_size(p) * rank_of(s) + file_of(s);
}

/// The board view's action of a legal white move of p.
template <class P, class M>
[[nodiscard]] constexpr int encode_move(const P& p, M m) {
    const int n = board_size(p);
    return (m.from() == p.white_king ? 0 : n * n) + cell(p, m.to());
}

/// Writes p's planes (BoardPlanes x n x n bytes) to `out`.
template <class P>
void write_planes(const P& p, std::uint8_t* out) {
    const int cells = board_size(p) * board_size(p);
    std::memset(out, 0, std::size_t(BoardPlanes * cells));
    out[cell(p, p.white_king)] = 1;
    if (p.has_rook()) out[cells + cell(p, p.white_rook)] = 1;
    out[2 * cells + cell(p, p.black_king)] = 1;
}

}  // namespace rookie::python
