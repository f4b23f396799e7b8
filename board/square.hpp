#pragma once
// Squares, colours and the 8 symmetries of the board.
//
// Square numbering is little-endian rank-file: a1 = 0, b1 = 1, ..., h1 = 7, a2 = 8, ..., h8 = 63,
// so index = 8 * rank + file with files a..h = 0..7 and ranks 1..8 = 0..7.

#include <array>
#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace rookie {

enum class Square : std::uint8_t {
    // clang-format off
    A1, B1, C1, D1, E1, F1, G1, H1,
    A2, B2, C2, D2, E2, F2, G2, H2,
    A3, B3, C3, D3, E3, F3, G3, H3,
    A4, B4, C4, D4, E4, F4, G4, H4,
    A5, B5, C5, D5, E5, F5, G5, H5,
    A6, B6, C6, D6, E6, F6, G6, H6,
    A7, B7, C7, D7, E7, F7, G7, H7,
    A8, B8, C8, D8, E8, F8, G8, H8,
    // clang-format on
    None = 64,
};

inline constexpr int SquareCount = 64;

enum class Color : std::uint8_t { White, Black };

[[nodiscard]] constexpr Color operator~(Color c) {
    return c == Color::White ? Color::Black : Color::White;
}

/// The array index of a square, 0..63 (64 for Square::None).
[[nodiscard]] constexpr int index(Square s) {
    return static_cast<int>(s);
}
[[nodiscard]] constexpr int index(Color c) {
    return static_cast<int>(c);
}

/// File 0..7 (a..h) and rank 0..7 (1..8) of a square other than None.
[[nodiscard]] constexpr int file_of(Square s) {
    return index(s) & 7;
}
[[nodiscard]] constexpr int rank_of(Square s) {
    return index(s) >> 3;
}

[[nodiscard]] constexpr bool on_board(int file, int rank) {
    return file >= 0 && file < 8 && rank >= 0 && rank < 8;
}

/// The square on a file and rank, both 0..7.
[[nodiscard]] constexpr Square make_square(int file, int rank) {
    return static_cast<Square>(8 * rank + file);
}

/// The square with index 0..63.
[[nodiscard]] constexpr Square square_at(int i) {
    return static_cast<Square>(i);
}

/// All 64 squares in index order, for range-for loops.
inline constexpr std::array<Square, SquareCount> AllSquares = [] {
    std::array<Square, SquareCount> all{};
    for (int i = 0; i < SquareCount; ++i) all[static_cast<std::size_t>(i)] = square_at(i);
    return all;
}();

/// A square of any board: a value with a file and a rank (this board's Square, and
/// sized::Square of the n x n board), so that the distances below serve both.
template <class S>
concept BoardSquare = std::is_enum_v<S> && requires(S s) {
    { file_of(s) } -> std::same_as<int>;
    { rank_of(s) } -> std::same_as<int>;
};

/// Chebyshev (king-move) distance and Manhattan distance between two squares of a board.
template <BoardSquare S>
[[nodiscard]] constexpr int distance(S a, S b) {
    const int df = file_of(a) > file_of(b) ? file_of(a) - file_of(b) : file_of(b) - file_of(a);
    const int dr = rank_of(a) > rank_of(b) ? rank_of(a) - rank_of(b) : rank_of(b) - rank_of(a);
    return df > dr ? df : dr;
}
template <BoardSquare S>
[[nodiscard]] constexpr int manhattan(S a, S b) {
    const int df = file_of(a) > file_of(b) ? file_of(a) - file_of(b) : file_of(b) - file_of(a);
    const int dr = rank_of(a) > rank_of(b) ? rank_of(a) - rank_of(b) : rank_of(b) - rank_of(a);
    return df + dr;
}

/// "e4"; "-" for Square::None.
[[nodiscard]] std::string to_string(Square s);

/// Parses "a1".."h8" (lower-case file letter); nullopt otherwise.
[[nodiscard]] std::optional<Square> parse_square(std::string_view text);

// ---- The 8 symmetries of the board --------------------------------------------------------
//
// Without pawns or castling rights, every element of the dihedral group of the square maps a
// KRK position to one with the same game tree. Symmetry k (0..7) is written as three bits:
// bit 0 mirrors files (a <-> h), bit 1 mirrors ranks (1 <-> 8), bit 2 transposes about a1-h8
// (file <-> rank), applied in that order: transpose first, then the mirrors.
//   0 identity          1 mirror files        2 mirror ranks        3 rotate 180
//   4 transpose a1-h8   5 quarter turn anticlockwise   6 quarter turn clockwise   7 transpose a8-h1
enum class Symmetry : std::uint8_t {
    Identity,
    MirrorFiles,
    MirrorRanks,
    Rotate180,
    Transpose,
    RotateAnticlockwise,
    RotateClockwise,
    AntiTranspose
};

inline constexpr int SymmetryCount = 8;

inline constexpr std::array<Symmetry, SymmetryCount> AllSymmetries = {
    Symmetry::Identity,        Symmetry::MirrorFiles,  Symmetry::MirrorRanks,
    Symmetry::Rotate180,       Symmetry::Transpose,    Symmetry::RotateAnticlockwise,
    Symmetry::RotateClockwise, Symmetry::AntiTranspose};

/// The image of a square under a symmetry (None stays None).
[[nodiscard]] constexpr Square transform(Symmetry sym, Square s) {
    if (s == Square::None) return s;
    const int bits = static_cast<int>(sym);
    int f = file_of(s);
    int r = rank_of(s);
    if (bits & 4) {
        const int t = f;
        f = r;
        r = t;
    }
    if (bits & 1) f = 7 - f;
    if (bits & 2) r = 7 - r;
    return make_square(f, r);
}

/// The symmetry that undoes `sym`.
[[nodiscard]] constexpr Symmetry inverse(Symmetry sym) {
    // Only the two rotations by a quarter turn are not their own inverse.
    if (sym == Symmetry::RotateClockwise) return Symmetry::RotateAnticlockwise;
    if (sym == Symmetry::RotateAnticlockwise) return Symmetry::RotateClockwise;
    return sym;
}

}  // namespace rookie
