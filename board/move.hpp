#pragma once
// Moves and fixed-capacity move lists, for the 8x8 board and (with wider fields) the n x n one.
//
// A Move of this board is 16 bits: bits 0-5 the destination square, bits 6-11 the origin
// square, bits 12-15 zero. The moving piece is whatever stands on the origin square (KRK has no
// promotions, castling or en passant), so nothing else needs encoding. The null move (a1a1,
// value 0) is written "0000" in UCI. The n x n board's sized::Move is the same class with 8-bit
// fields (its squares' indices run to 255).

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>

#include "board/square.hpp"

namespace rookie {

/// A move as two squares of type S, each `Bits` wide: the origin above the destination.
template <class S, int Bits>
class BasicMove {
    static_assert(2 * Bits <= 16);
    static constexpr int Mask = (1 << Bits) - 1;

  public:
    constexpr BasicMove() = default;
    constexpr BasicMove(S from, S to)
        : bits_(static_cast<std::uint16_t>(static_cast<int>(from) << Bits | static_cast<int>(to))) {
    }

    [[nodiscard]] static constexpr BasicMove null() { return BasicMove(); }

    [[nodiscard]] constexpr S from() const { return static_cast<S>(bits_ >> Bits & Mask); }
    [[nodiscard]] constexpr S to() const { return static_cast<S>(bits_ & Mask); }
    [[nodiscard]] constexpr bool is_null() const { return bits_ == 0; }
    [[nodiscard]] constexpr std::uint16_t raw() const { return bits_; }

    constexpr bool operator==(const BasicMove&) const = default;
    constexpr auto operator<=>(const BasicMove&) const = default;

  private:
    std::uint16_t bits_ = 0;
};

using Move = BasicMove<Square, 6>;

/// The image of a move under a symmetry of the board.
[[nodiscard]] constexpr Move transform(Symmetry sym, Move m) {
    return m.is_null() ? m : Move(transform(sym, m.from()), transform(sym, m.to()));
}

/// A fixed-capacity list of moves (of this board's Move or the n x n board's).
template <class M, std::size_t N>
class BasicMoveList {
  public:
    static constexpr std::size_t Capacity = N;

    constexpr void push_back(M m) {
        assert(size_ < Capacity);
        moves_[size_++] = m;
    }
    [[nodiscard]] constexpr std::size_t size() const { return size_; }
    [[nodiscard]] constexpr bool empty() const { return size_ == 0; }
    [[nodiscard]] constexpr M operator[](std::size_t i) const { return moves_[i]; }
    [[nodiscard]] constexpr const M* begin() const { return moves_.data(); }
    [[nodiscard]] constexpr const M* end() const { return moves_.data() + size_; }
    [[nodiscard]] constexpr bool contains(M m) const {
        for (M x : *this)
            if (x == m) return true;
        return false;
    }

  private:
    std::array<M, Capacity> moves_{};
    std::size_t size_ = 0;
};

/// Legal moves of one position. White has at most 8 king + 14 rook moves, black at most 8.
using MoveList = BasicMoveList<Move, 24>;

}  // namespace rookie
