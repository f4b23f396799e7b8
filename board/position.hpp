#pragma once
// A KRK position: white king, white rook or none, black king.
//
// The rook always belongs to white; a position where black owns the rook is handled by the
// colour flip in fen.hpp. After the black king takes the rook the game goes on as K vs K (as in
// Stockfish's perft), so `white_rook` may be Square::None. A Position is a small trivially
// copyable value: making a move returns a new one (movegen.hpp).

#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>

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

/// Why a position is illegal, or nullopt when it is legal: kings and rook on distinct squares,
/// kings not adjacent, the side not to move not in check.
[[nodiscard]] std::optional<std::string_view> legality_error(const Position& p);

[[nodiscard]] inline bool is_legal(const Position& p) {
    return !legality_error(p).has_value();
}

/// The image of a position under a symmetry of the board (side to move and clocks unchanged).
[[nodiscard]] Position transform(Symmetry sym, const Position& p);

}  // namespace rookie
