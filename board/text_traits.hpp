#pragma once
// What the text formats (FEN, UCI and SAN moves) need to know of a board, and the little in
// which they differ between the 8x8 board and the n x n one (internal to board/). FEN and move
// notation are each written once, as templates over the position type (fen.cpp, notation.cpp),
// and instantiated for both boards.

#include <optional>
#include <string>
#include <string_view>

#include "board/position.hpp"
#include "board/sized.hpp"

namespace rookie::detail {

template <class P>
struct BoardText;

/// The 8x8 board: exactly 8 ranks, squares "a1".."h8", runs of empty squares as the digits
/// 1..8, the rook of either side (black's is read by the colour flip).
template <>
struct BoardText<Position> {
    using Square = rookie::Square;
    using Move = rookie::Move;
    static constexpr bool decimal_runs = false;
    static constexpr bool black_rook_allowed = true;
    static constexpr std::string_view notations = "UCI (like e1e2) nor SAN (like Kd2 or Ra8+)";

    static std::optional<std::string> rank_count_error(int ranks, int /*size*/) {
        if (ranks == 8) return std::nullopt;
        return "placement: " + std::to_string(ranks) + " ranks; expected 8";
    }
    [[nodiscard]] static Position empty(int /*size*/) { return Position{}; }
    [[nodiscard]] static std::optional<Square> parse_square(std::string_view text, int /*size*/) {
        return rookie::parse_square(text);
    }
};

/// The n x n board: n ranks (the size asked for, or any MinSize..MaxSize), squares "a1".."p16",
/// runs of empty squares as decimal numbers (10 and more, no 0), the rook white's.
template <>
struct BoardText<sized::Position> {
    using Square = sized::Square;
    using Move = sized::Move;
    static constexpr bool decimal_runs = true;
    static constexpr bool black_rook_allowed = false;
    static constexpr std::string_view notations = "coordinates (like a10b10) nor SAN (like Ra10+)";

    static std::optional<std::string> rank_count_error(int ranks, int size) {
        if (size > 0 && ranks != size)
            return "placement: " + std::to_string(ranks) + " ranks; expected " +
                   std::to_string(size) + " (--size " + std::to_string(size) + ")";
        if (ranks < sized::MinSize || ranks > sized::MaxSize)
            return "placement: " + std::to_string(ranks) + " ranks; boards from " +
                   std::to_string(sized::MinSize) + "x" + std::to_string(sized::MinSize) + " to " +
                   std::to_string(sized::MaxSize) + "x" + std::to_string(sized::MaxSize) +
                   " are supported";
        return std::nullopt;
    }
    [[nodiscard]] static sized::Position empty(int size) {
        sized::Position p;
        p.size = static_cast<std::uint8_t>(size);
        return p;
    }
    [[nodiscard]] static std::optional<Square> parse_square(std::string_view text, int size) {
        return sized::parse_square(text, size);
    }
};

}  // namespace rookie::detail
