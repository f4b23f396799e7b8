#pragma once
// KRK on an n x n board, 3 <= n <= 16: squares, moves, positions and legal move generation.
//
// The 8x8 board keeps its own 64-bit bitboard types (square.hpp .. movegen.hpp): this is the
// general board the tablebase, the relations and the learner use for every other size, and
// that tests hold equal to the 8x8 code at n = 8.
//
// A square's index is 16 * rank + file for files a.. = 0..n-1 and ranks 1.. = 0..n-1, whatever
// n is, so file_of and rank_of need no size and a 16 x 16 board fills the 256 indices. Square
// names run a1 .. p16: files are letters, ranks decimal numbers ("a10", "p16").
//
// The rules are those of the 8x8 board (movegen.hpp): the rook never captures, the black king
// may take an undefended rook, after which the game goes on as K vs K.

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <utility>

#include "board/move.hpp"
#include "board/position.hpp"
#include "board/square.hpp"

namespace rookie::sized {

inline constexpr int MinSize = 3;
inline constexpr int MaxSize = 16;
inline constexpr int Stride = 16;  // index = Stride * rank + file

enum class Square : std::uint16_t { None = 256 };

using rookie::Color;

[[nodiscard]] constexpr int index(Square s) {
    return static_cast<int>(s);
}
[[nodiscard]] constexpr int file_of(Square s) {
    return index(s) & (Stride - 1);
}
[[nodiscard]] constexpr int rank_of(Square s) {
    return index(s) / Stride;
}
[[nodiscard]] constexpr Square make_square(int file, int rank) {
    return static_cast<Square>(Stride * rank + file);
}
[[nodiscard]] constexpr Square square_at(int i) {
    return static_cast<Square>(i);
}

using rookie::distance;  // board/square.hpp, for every board
using rookie::manhattan;

/// "a10"; "-" for None.
[[nodiscard]] std::string to_string(Square s);

/// Parses a file letter and a decimal rank ("a1", "p16", no leading zero) of a square on an
/// n x n board; nullopt otherwise.
[[nodiscard]] std::optional<Square> parse_square(std::string_view text, int size);

/// The 8x8 board's square and back (n = 8 only).
[[nodiscard]] constexpr Square from_8x8(rookie::Square s) {
    return s == rookie::Square::None ? Square::None
                                     : make_square(rookie::file_of(s), rookie::rank_of(s));
}
[[nodiscard]] constexpr rookie::Square to_8x8(Square s) {
    return s == Square::None ? rookie::Square::None : rookie::make_square(file_of(s), rank_of(s));
}

// ---- Moves -------------------------------------------------------------------------------

/// 16 bits: bits 0-7 the destination's index, bits 8-15 the origin's. The null move is 0.
using Move = BasicMove<Square, 8>;

/// White has at most 8 king and 2 (n - 1) = 30 rook moves.
using MoveList = BasicMoveList<Move, 40>;

// ---- Positions ---------------------------------------------------------------------------

struct Position {
    std::uint8_t size = 8;
    Square white_king = Square::None;
    Square white_rook = Square::None;
    Square black_king = Square::None;
    Color side_to_move = Color::White;
    std::uint16_t halfmove_clock = 0;
    std::uint16_t fullmove_number = 1;

    [[nodiscard]] constexpr bool has_rook() const { return white_rook != Square::None; }
    constexpr bool operator==(const Position&) const = default;
};

/// The board size of a position, and its last file and rank (n - 1).
[[nodiscard]] constexpr int board_size(const Position& p) {
    return p.size;
}
[[nodiscard]] constexpr int last_line(const Position& p) {
    return p.size - 1;
}
/// The square on a file and rank of p's board (a square type for code written for any board).
[[nodiscard]] constexpr Square square_on(const Position&, int file, int rank) {
    return make_square(file, rank);
}

[[nodiscard]] constexpr bool on_board(int size, int file, int rank) {
    return file >= 0 && file < size && rank >= 0 && rank < size;
}

/// The rook attacks `s` along its file or rank, with only the white king blocking (the black
/// king is seen through, as a black king move away along the rook's line is still check).
[[nodiscard]] constexpr bool rook_attacks_through(const Position& p, Square s) {
    if (!p.has_rook() || s == p.white_rook) return false;
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int sx = file_of(s), sy = rank_of(s);
    const int kx = file_of(p.white_king), ky = rank_of(p.white_king);
    // Blocked when the white king stands strictly between the rook and s on that line.
    if (rx == sx) return !(kx == rx && (ry < ky) == (ky < sy) && ky != ry && ky != sy);
    if (ry == sy) return !(ky == ry && (rx < kx) == (kx < sx) && kx != rx && kx != sx);
    return false;
}

[[nodiscard]] constexpr bool black_in_check(const Position& p) {
    return rook_attacks_through(p, p.black_king);
}
/// The white king can never be in check: black has no piece that gives check.
[[nodiscard]] constexpr bool in_check(const Position& p) {
    return p.side_to_move == Color::Black && black_in_check(p);
}

/// Why a position is illegal, or nullopt: size in range, pieces on the board, then as on 8x8
/// (board/position.hpp's placement_error).
[[nodiscard]] std::optional<std::string_view> legality_error(const Position& p);
[[nodiscard]] inline bool is_legal(const Position& p) {
    return !legality_error(p).has_value();
}

/// All legal moves of the side to move: white king moves first, then rook moves, each in
/// square order (as the 8x8 generator orders them).
[[nodiscard]] MoveList legal_moves(const Position& p);

/// The number of legal moves of the side to move.
[[nodiscard]] int count_moves(const Position& p);

/// The side to move has a legal move (count_moves(p) > 0), found without counting them all.
[[nodiscard]] bool has_legal_move(const Position& p);

using rookie::make_move;  // board/position.hpp, for every board

[[nodiscard]] inline bool is_checkmate(const Position& p) {
    return in_check(p) && !has_legal_move(p);
}
[[nodiscard]] inline bool is_stalemate(const Position& p) {
    return !has_legal_move(p) && !in_check(p);
}

/// Leaves of the legal move tree `depth` plies below p, counted as board/perft.hpp does.
[[nodiscard]] std::uint64_t perft(const Position& p, int depth);

/// A uniformly random legal placement on the n x n board with the given side to move (rejection
/// sampling over the n^6 placements, as board/random_position.hpp on 8x8).
[[nodiscard]] Position random_position(std::mt19937_64& rng, int size, Color side_to_move);

/// The 8x8 position as a position of this board (size 8) and back.
[[nodiscard]] Position from_8x8(const rookie::Position& p);
[[nodiscard]] rookie::Position to_8x8(const Position& p);

/// The image under a symmetry of the n x n board (as board/square.hpp's, with n - 1 for 7).
[[nodiscard]] constexpr Square transform(Symmetry sym, Square s, int size) {
    if (s == Square::None) return s;
    const int bits = static_cast<int>(sym);
    int f = file_of(s), r = rank_of(s);
    if (bits & 4) std::swap(f, r);
    if (bits & 1) f = size - 1 - f;
    if (bits & 2) r = size - 1 - r;
    return make_square(f, r);
}
[[nodiscard]] constexpr Position transform(Symmetry sym, const Position& p) {
    Position q = p;
    q.white_king = transform(sym, p.white_king, p.size);
    q.white_rook = transform(sym, p.white_rook, p.size);
    q.black_king = transform(sym, p.black_king, p.size);
    return q;
}

}  // namespace rookie::sized
