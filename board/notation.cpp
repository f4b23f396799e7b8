#include "board/notation.hpp"

#include "board/movegen.hpp"
#include "board/text_fields.hpp"

namespace rookie {

using detail::check_legal;
using detail::quoted;

std::string to_uci(Move m) {
    if (m.is_null()) return "0000";
    return to_string(m.from()) + to_string(m.to());
}

std::string to_san(const Position& p, Move m) {
    std::string san = m.from() == p.white_rook ? "R" : "K";
    if (p.side_to_move == Color::Black && m.to() == p.white_rook) san += 'x';
    san += to_string(m.to());
    const Position q = make_move(p, m);
    if (in_check(q)) san += count_moves(q) == 0 ? '#' : '+';
    return san;
}

std::string to_san(const OrientedPosition& o, Move m) {
    std::string san = to_san(o.position, m);
    const std::size_t at = san.find(to_string(m.to()));
    return san.replace(at, 2, to_string(o.to_original(m).to()));
}

Result<Move> parse_uci_move(const Position& p, std::string_view text) {
    if (text == "0000") return Error{"the null move '0000' is not a legal move"};
    if (text.size() != 4 && text.size() != 5)
        return Error{"move " + quoted(text) + " is not in UCI notation (like e1e2)"};
    const auto from = parse_square(text.substr(0, 2));
    const auto to = parse_square(text.substr(2, 2));
    if (!from) return Error{"move " + quoted(text) + ": bad square " + quoted(text.substr(0, 2))};
    if (!to) return Error{"move " + quoted(text) + ": bad square " + quoted(text.substr(2, 2))};
    if (text.size() == 5) return Error{"move " + quoted(text) + ": no promotions in KRK"};
    return check_legal(p, *from, *to, text);
}

Result<Move> parse_san_move(const Position& p, std::string_view text) {
    std::string_view s = text;
    while (!s.empty() && (s.back() == '+' || s.back() == '#' || s.back() == '!' || s.back() == '?'))
        s.remove_suffix(1);
    if (s.empty()) return Error{"empty move"};
    if (s == "O-O" || s == "O-O-O" || s == "0-0" || s == "0-0-0")
        return Error{"illegal move " + quoted(text) + ": no castling in KRK"};

    const std::string not_a_move =
        "move " + quoted(text) + " is neither UCI (like e1e2) nor SAN (like Kd2 or Ra8+)";
    if (s.front() < 'A' || s.front() > 'Z') return Error{not_a_move};
    const char piece = s.front();
    s.remove_prefix(1);
    const bool capture = !s.empty() && s.front() == 'x';
    if (capture) s.remove_prefix(1);
    const auto to = parse_square(s);
    if (!to) return Error{not_a_move};
    if (piece != 'K' && piece != 'R')
        return Error{"illegal move " + quoted(text) + ": no " + std::string(1, piece) +
                     " in KRK, only K and R"};

    Square from = Square::None;
    if (p.side_to_move == Color::White)
        from = piece == 'K' ? p.white_king : p.white_rook;
    else if (piece == 'K')
        from = p.black_king;
    if (from == Square::None)
        return Error{"illegal move " + quoted(text) + ": " +
                     (p.side_to_move == Color::White ? "white has no rook" : "black has no rook")};

    const auto move = check_legal(p, from, *to, text);
    if (move && capture && !(p.side_to_move == Color::Black && *to == p.white_rook))
        return Error{"illegal move " + quoted(text) + ": nothing to capture on " + to_string(*to)};
    return move;
}

Result<Move> parse_move(const Position& p, std::string_view text) {
    const bool uci_shape = text == "0000" || ((text.size() == 4 || text.size() == 5) &&
                                              text[0] >= 'a' && text[0] <= 'h' && text[1] >= '1' &&
                                              text[1] <= '8' && text[2] >= 'a' && text[2] <= 'h');
    return uci_shape ? parse_uci_move(p, text) : parse_san_move(p, text);
}

}  // namespace rookie
