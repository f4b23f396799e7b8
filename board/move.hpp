#pragma once
// Moves and fixed-capacity move lists.
//
// A Move is 16 bits: bits 0-5 the destination square, bits 6-11 the origin square, bits 12-15
// zero. The moving piece is whatever stands on the origin square (KRK has no promotions,
// castling or en passant), so nothing else needs encoding. The null move (a1a1, value 0) is
// written "0000" in UCI.

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>

#include "board/square.hpp"

namespace rookie {

class Move {
  public:
    constexpr Move() = default;
    constexpr Move(Square from, Square to)
        : bits_(static_cast<std::uint16_t>(index(from) << 6 | index(to))) {}

    [[nodiscard]] static constexpr Move null() { return Move(); }

    [[nodiscard]] constexpr Square from() const { return square_at(bits_ >> 6 & 63); }
    [[nodiscard]] constexpr Square to() const { return square_at(bits_ & 63); }
    [[nodiscard]] constexpr bool is_null() const { return bits_ == 0; }
    [[nodiscard]] constexpr std::uint16_t raw() const { return bits_; }

    constexpr bool operator==(const Move&) const = default;
    constexpr auto operator<=>(const Move&) const = default;

  private:
    std::uint16_t bits_ = 0;
};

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
