#pragma once
// Attack sets of the two piece types of KRK.
//
// The king table is built at compile time from its 8 deltas. The rook has only the two kings
// as possible blockers, so it needs no magic bitboards: each of its four rays is a compile-time
// table, and a blocked ray is cut at its first blocker (the nearest set bit in the direction of
// the ray) by removing the part of the ray that lies beyond it.

#include <array>

#include "board/bitboard.hpp"

namespace rookie {

namespace detail {

struct Delta {
    int file;
    int rank;
};

inline constexpr std::array<Delta, 8> KingDeltas = {
    {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}}};

// The rook's four directions: the first two increase the square index, the last two decrease it.
inline constexpr std::array<Delta, 4> RookDeltas = {{{0, 1}, {1, 0}, {0, -1}, {-1, 0}}};

/// Squares reached from `from` by stepping `d` repeatedly until the edge, the origin excluded.
constexpr Bitboard ray(Square from, Delta d) {
    Bitboard out = Empty;
    int f = file_of(from) + d.file;
    int r = rank_of(from) + d.rank;
    while (on_board(f, r)) {
        out |= bb(make_square(f, r));
        f += d.file;
        r += d.rank;
    }
    return out;
}

/// Rays[direction][square] for the four rook directions.
inline constexpr auto Rays = [] {
    std::array<std::array<Bitboard, SquareCount>, 4> rays{};
    for (std::size_t d = 0; d < RookDeltas.size(); ++d)
        for (Square s : AllSquares)
            rays[d][static_cast<std::size_t>(index(s))] = ray(s, RookDeltas[d]);
    return rays;
}();

}  // namespace detail

/// KingAttacks[sq]: the squares a king on sq attacks.
inline constexpr auto KingAttacks = [] {
    std::array<Bitboard, SquareCount> table{};
    for (Square s : AllSquares) {
        Bitboard b = Empty;
        for (auto d : detail::KingDeltas) {
            const int f = file_of(s) + d.file;
            const int r = rank_of(s) + d.rank;
            if (on_board(f, r)) b |= bb(make_square(f, r));
        }
        table[static_cast<std::size_t>(index(s))] = b;
    }
    return table;
}();

[[nodiscard]] constexpr Bitboard king_attacks(Square s) {
    return KingAttacks[static_cast<std::size_t>(index(s))];
}

/// The squares a rook on `s` attacks when the squares in `occupied` block it (a blocker's own
/// square is attacked; the squares behind it are not).
[[nodiscard]] constexpr Bitboard rook_attacks(Square s, Bitboard occupied) {
    const auto i = static_cast<std::size_t>(index(s));
    Bitboard attacks = Empty;
    for (std::size_t d = 0; d < 2; ++d) {  // directions of increasing index: nearest = lowest
        Bitboard r = detail::Rays[d][i];
        if (const Bitboard blockers = r & occupied)
            r ^= detail::Rays[d][static_cast<std::size_t>(index(lowest(blockers)))];
        attacks |= r;
    }
    for (std::size_t d = 2; d < 4; ++d) {  // directions of decreasing index: nearest = highest
        Bitboard r = detail::Rays[d][i];
        if (const Bitboard blockers = r & occupied)
            r ^= detail::Rays[d][static_cast<std::size_t>(index(highest(blockers)))];
        attacks |= r;
    }
    return attacks;
}

}  // namespace rookie
