#pragma once
// Bitboards: a set of squares as a 64-bit word, bit i = the square with index i.

#include <array>
#include <bit>
#include <cstdint>
#include <iterator>

#include "board/square.hpp"

namespace rookie {

using Bitboard = std::uint64_t;

inline constexpr Bitboard Empty = 0;

/// The squares of file 0..7 (a..h) and of rank 0..7 (1..8), in the numbering of square.hpp.
[[nodiscard]] constexpr Bitboard file_bb(int file) {
    return Bitboard{0x0101010101010101} << file;
}
[[nodiscard]] constexpr Bitboard rank_bb(int rank) {
    return Bitboard{0xFF} << (8 * rank);
}

/// The edge lines.
inline constexpr Bitboard FileA = file_bb(0);
inline constexpr Bitboard FileH = file_bb(7);
inline constexpr Bitboard Rank1 = rank_bb(0);
inline constexpr Bitboard Rank8 = rank_bb(7);

[[nodiscard]] constexpr Bitboard bb(Square s) {
    return s == Square::None ? Empty : Bitboard{1} << index(s);
}

[[nodiscard]] constexpr bool contains(Bitboard b, Square s) {
    return (b & bb(s)) != 0;
}

[[nodiscard]] constexpr int popcount(Bitboard b) {
    return std::popcount(b);
}

/// The lowest and highest squares of a non-empty bitboard.
[[nodiscard]] constexpr Square lowest(Bitboard b) {
    return square_at(std::countr_zero(b));
}
[[nodiscard]] constexpr Square highest(Bitboard b) {
    return square_at(63 - std::countl_zero(b));
}

/// Iterates over the squares of a bitboard, lowest first: `for (Square s : squares(b))`.
class SquareRange {
  public:
    class Iterator {
      public:
        using value_type = Square;
        using difference_type = std::ptrdiff_t;
        constexpr Iterator() = default;
        constexpr explicit Iterator(Bitboard b) : bits_(b) {}
        constexpr Square operator*() const { return lowest(bits_); }
        constexpr Iterator& operator++() {
            bits_ &= bits_ - 1;
            return *this;
        }
        constexpr Iterator operator++(int) {
            Iterator old = *this;
            ++*this;
            return old;
        }
        constexpr bool operator==(const Iterator&) const = default;

      private:
        Bitboard bits_ = 0;
    };

    constexpr explicit SquareRange(Bitboard b) : bits_(b) {}
    [[nodiscard]] constexpr Iterator begin() const { return Iterator(bits_); }
    [[nodiscard]] constexpr Iterator end() const { return Iterator(0); }

  private:
    Bitboard bits_;
};

[[nodiscard]] constexpr SquareRange squares(Bitboard b) {
    return SquareRange(b);
}

/// The image of a bitboard under a symmetry.
[[nodiscard]] constexpr Bitboard transform(Symmetry sym, Bitboard b) {
    Bitboard out = Empty;
    for (Square s : squares(b)) out |= bb(transform(sym, s));
    return out;
}

}  // namespace rookie
