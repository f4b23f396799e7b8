#pragma once
// A dense index of KRK positions (rook present), for tables over all positions.
//
//   index = ((stm * 64 + wk) * 64 + wr) * 64 + bk        stm: 0 white, 1 black; squares 0..63
//
// so IndexSize = 2 * 64^3 = 524,288 slots, of which 399,112 hold legal positions (175,168 with
// white to move, 223,944 with black to move); the other slots decode to illegal placements.
// Example: Ka1 Rb2 kc3, white to move -> ((0 * 64 + 0) * 64 + 9) * 64 + 18 = 594.
// Clocks are not part of the index. position_from_index() inverts index() on every legal
// position; tablebase/ explains how the 8 symmetries fold this space.

#include <cstdint>

#include "board/position.hpp"

namespace rookie {

inline constexpr std::uint32_t IndexSize = 2u * 64u * 64u * 64u;

[[nodiscard]] constexpr std::uint32_t position_index(const Position& p) {
    return ((static_cast<std::uint32_t>(index(p.side_to_move)) * 64u +
             static_cast<std::uint32_t>(index(p.white_king))) *
                64u +
            static_cast<std::uint32_t>(index(p.white_rook))) *
               64u +
           static_cast<std::uint32_t>(index(p.black_king));
}

/// The placement stored at an index (clocks zero and one); it may be illegal.
[[nodiscard]] constexpr Position position_from_index(std::uint32_t i) {
    Position p;
    p.black_king = square_at(static_cast<int>(i & 63));
    p.white_rook = square_at(static_cast<int>(i >> 6 & 63));
    p.white_king = square_at(static_cast<int>(i >> 12 & 63));
    p.side_to_move = (i >> 18) != 0 ? Color::Black : Color::White;
    return p;
}

}  // namespace rookie
