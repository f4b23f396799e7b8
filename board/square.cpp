#include "board/square.hpp"

namespace rookie {

std::string to_string(Square s) {
    if (s == Square::None) return "-";
    return {static_cast<char>('a' + file_of(s)), static_cast<char>('1' + rank_of(s))};
}

std::optional<Square> parse_square(std::string_view text) {
    if (text.size() != 2) return std::nullopt;
    const int file = text[0] - 'a';
    const int rank = text[1] - '1';
    if (!on_board(file, rank)) return std::nullopt;
    return make_square(file, rank);
}

}  // namespace rookie
