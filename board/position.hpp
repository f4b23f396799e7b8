#pragma once
// A KRK position: white king, white rook or none, black king.
//
// The rook always belongs to white; a position where black owns the rook is handled by the
// colour flip in fen.hpp. After the black king takes the rook the game goes on as K vs K (as in
// Stockfish's perft), so `white_rook` may be Square::None. A Position is a small trivially
// copyable value: making a move returns a new one (movegen.hpp).

#include <concepts>
#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>
#include <utility>

#include "board/bitboard.hpp"

namespace rookie {

struct Position {
    Square white_king = Square::None;
    Square white_rook = Square::None;
    Square black_king = Square::None;
    Color side_to_move = Color::White;
    std::uint16_t halfmove_clock = 0;   // plies since the last capture (no pawns in KRK)
    std::uint16_t fullmove_number = 1;  // starts at 1, incremented after black's move

    [[nodiscard]] constexpr bool has_rook() const { return white_rook != Square::None; }
    [[nodiscard]] constexpr Bitboard occupied() const {
        return bb(white_king) | bb(white_rook) | bb(black_king);
    }
    constexpr bool operator==(const Position&) const = default;
};

static_assert(std::is_trivially_copyable_v<Position>);

/// The 8x8 board's size, last file and rank, and squares, as board/sized.hpp gives them for
/// every n: code written for any board (the relations, the r-actions) asks the position.
[[nodiscard]] constexpr int board_size(const Position&) {
    return 8;
}
[[nodiscard]] constexpr int last_line(const Position&) {
    return 7;
}
[[nodiscard]] constexpr Square square_on(const Position&, int file, int rank) {
    return make_square(file, rank);
}

/// True when the black king is attacked by the rook (the white king cannot give check).
[[nodiscard]] bool black_in_check(const Position& p);

/// True when the side to move is in check.
[[nodiscard]] bool in_check(const Position& p);

/// A KRK position of any board (this one, sized::Position): the three pieces, the side to move
/// and the clocks, with squares of one type. The rules below are written once for every board.
template <class P>
concept KrkPosition = requires(P p) {
    { p.white_king == p.white_rook } -> std::same_as<bool>;
    { p.black_king == p.white_rook } -> std::same_as<bool>;
    { p.has_rook() } -> std::same_as<bool>;
    { p.side_to_move } -> std::convertible_to<Color>;
    {++p.halfmove_clock};
    {++p.fullmove_number};
};

/// Why the pieces of p, each on its board, do not stand legally, or nullopt: kings present,
/// three distinct squares, kings not adjacent, the side not to move not in check.
template <KrkPosition P>
[[nodiscard]] constexpr std::optional<std::string_view> placement_error(const P& p) {
    using S = decltype(P::white_king);
    if (p.white_king == S::None) return "white king missing";
    if (p.black_king == S::None) return "black king missing";
    if (p.white_king == p.black_king || p.white_rook == p.white_king ||
        p.white_rook == p.black_king)
        return "two pieces on one square";
    if (distance(p.white_king, p.black_king) <= 1) return "kings are adjacent";
    if (p.side_to_move == Color::White && black_in_check(p)) return "side not to move is in check";
    return std::nullopt;
}

/// Why a position is illegal, or nullopt when it is legal: kings and rook on distinct squares,
/// kings not adjacent, the side not to move not in check.
[[nodiscard]] std::optional<std::string_view> legality_error(const Position& p);

[[nodiscard]] inline bool is_legal(const Position& p) {
    return !legality_error(p).has_value();
}

/// The position after a legal move of p, on any board: pieces moved, a rook taken by the black
/// king removed, halfmove clock reset on that capture, fullmove number advanced after black's
/// move.
template <KrkPosition P, class M>
requires std::same_as<decltype(std::declval<M>().to()), decltype(P::white_king)>
[[nodiscard]] constexpr P make_move(const P& p, M m) {
    P q = p;
    ++q.halfmove_clock;
    if (p.side_to_move == Color::White) {
        if (m.from() == p.white_king)
            q.white_king = m.to();
        else
            q.white_rook = m.to();
        q.side_to_move = Color::Black;
    } else {
        q.black_king = m.to();
        if (m.to() == p.white_rook) {
            q.white_rook = decltype(P::white_rook)::None;
            q.halfmove_clock = 0;
        }
        q.side_to_move = Color::White;
        ++q.fullmove_number;
    }
    return q;
}

/// The image of a position under a symmetry of the board (side to move and clocks unchanged).
[[nodiscard]] Position transform(Symmetry sym, const Position& p);

}  // namespace rookie
