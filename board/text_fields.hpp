#pragma once
// What the board's parsers share (internal to board/): FEN fields, quoting, counters, and why a
// move is illegal, for the 8x8 position and the n x n one alike.

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "base/result.hpp"
#include "board/square.hpp"

namespace rookie::detail {

/// The fields of a line separated by spaces or tabs.
inline std::vector<std::string_view> split_fields(std::string_view text) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
        if (i > start) fields.push_back(text.substr(start, i - start));
    }
    return fields;
}

/// A token as error messages quote it: 'e9'.
inline std::string quoted(std::string_view s) {
    return "'" + std::string(s) + "'";
}

/// A FEN clock: a number from `minimum` to 65535, or a message naming the field.
inline Result<std::uint16_t> parse_counter(std::string_view field, std::string_view name,
                                           int minimum) {
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc{} && end == field.data() + field.size() &&
         value > std::numeric_limits<std::uint16_t>::max()))
        return Error{std::string(name) + " " + quoted(field) + " is out of range"};
    if (ec != std::errc{} || end != field.data() + field.size() ||
        static_cast<int>(value) < minimum)
        return Error{std::string(name) + " " + quoted(field) +
                     " is not a number >= " + std::to_string(minimum)};
    return static_cast<std::uint16_t>(value);
}

/// Why from-to is not a legal move of p, for a move already known to be illegal; for either
/// position type (the 8x8 one, sized::Position).
template <class P, class S>
std::string illegal_reason(const P& p, S from, S to) {
    const bool white = p.side_to_move == Color::White;
    if (from == p.black_king && white) return "it is white's move";
    if ((from == p.white_king || from == p.white_rook) && !white) return "it is black's move";
    if (from != p.white_king && from != p.black_king && from != p.white_rook)
        return "no piece on " + to_string(from);
    if (from == to) return "a piece cannot stay on its square";
    if (from == p.white_rook) {
        if (file_of(from) != file_of(to) && rank_of(from) != rank_of(to))
            return "a rook moves along a file or rank";
        if (to == p.white_king || to == p.black_king) return "the square is occupied";
        return "the rook's path is blocked";
    }
    if (distance(from, to) != 1) return "a king moves one square";
    if (from == p.white_king) {
        if (to == p.white_rook) return "the square is occupied by its own rook";
        return "the king would stand next to the other king";
    }
    if (to == p.white_king) return "the square is occupied";
    if (to == p.white_rook) return "the rook is defended by the white king";
    return "the king would be in check";
}

/// The move from-to of p if it is legal, else why not.
template <class P, class S>
auto check_legal(const P& p, S from, S to, std::string_view text)
    -> Result<std::remove_cvref_t<decltype(legal_moves(p)[0])>> {
    using M = std::remove_cvref_t<decltype(legal_moves(p)[0])>;
    const M m(from, to);
    if (legal_moves(p).contains(m)) return m;
    return Error{"illegal move " + quoted(text) + ": " + illegal_reason(p, from, to)};
}

}  // namespace rookie::detail
