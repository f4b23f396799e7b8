// Move notation for both boards. Writing a move (UCI or coordinates, SAN) and reading SAN are
// written once, as templates over the position type instantiated for the 8x8 Position and
// sized::Position at the end of the namespace; reading coordinates differs (the 8x8 board's
// squares are two characters, the n x n board's two or three) and is written per board below.

#include "board/notation.hpp"

#include "board/movegen.hpp"
#include "board/sized_notation.hpp"
#include "board/text_fields.hpp"
#include "board/text_traits.hpp"

namespace rookie::detail {

/// "e1e2", "a10b10"; "0000" for the null move.
template <class M>
std::string write_uci(M m) {
    if (m.is_null()) return "0000";
    return to_string(m.from()) + to_string(m.to());
}

/// The SAN of a legal move of p: the piece, "x" when the black king takes the rook, the
/// destination, and "+" or "#" when it checks or mates.
template <class P, class M>
std::string write_san(const P& p, M m) {
    std::string san = m.from() == p.white_rook ? "R" : "K";
    if (p.side_to_move == Color::Black && m.to() == p.white_rook) san += 'x';
    san += to_string(m.to());
    const P q = make_move(p, m);
    if (in_check(q)) san += count_moves(q) == 0 ? '#' : '+';
    return san;
}

/// Reads a move of p in SAN ("Kd2", "Ra10+", "Kxa1"), checked to be legal. A trailing "+",
/// "#", "!" or "?" is accepted and not checked; "x" is accepted only on a capture.
template <class P>
Result<typename BoardText<P>::Move> read_san(const P& p, std::string_view text) {
    using B = BoardText<P>;
    using S = typename B::Square;
    std::string_view s = text;
    while (!s.empty() && (s.back() == '+' || s.back() == '#' || s.back() == '!' || s.back() == '?'))
        s.remove_suffix(1);
    if (s.empty()) return Error{"empty move"};
    if (s == "O-O" || s == "O-O-O" || s == "0-0" || s == "0-0-0")
        return Error{"illegal move " + quoted(text) + ": no castling in KRK"};

    const std::string not_a_move =
        "move " + quoted(text) + " is neither " + std::string(B::notations);
    if (s.front() < 'A' || s.front() > 'Z') return Error{not_a_move};
    const char piece = s.front();
    s.remove_prefix(1);
    const bool capture = !s.empty() && s.front() == 'x';
    if (capture) s.remove_prefix(1);
    const auto to = B::parse_square(s, board_size(p));
    if (!to) return Error{not_a_move};
    if (piece != 'K' && piece != 'R')
        return Error{"illegal move " + quoted(text) + ": no " + std::string(1, piece) +
                     " in KRK, only K and R"};

    S from = S::None;
    if (p.side_to_move == Color::White)
        from = piece == 'K' ? p.white_king : p.white_rook;
    else if (piece == 'K')
        from = p.black_king;
    if (from == S::None)
        return Error{"illegal move " + quoted(text) + ": " +
                     (p.side_to_move == Color::White ? "white has no rook" : "black has no rook")};

    const auto move = check_legal(p, from, *to, text);
    if (move && capture && !(p.side_to_move == Color::Black && *to == p.white_rook))
        return Error{"illegal move " + quoted(text) + ": nothing to capture on " + to_string(*to)};
    return move;
}

template std::string write_uci(Move);
template std::string write_uci(sized::Move);
template std::string write_san(const Position&, Move);
template std::string write_san(const sized::Position&, sized::Move);
template Result<Move> read_san(const Position&, std::string_view);
template Result<sized::Move> read_san(const sized::Position&, std::string_view);

}  // namespace rookie::detail

// ---- The 8x8 board (board/notation.hpp) ----------------------------------------------------

namespace rookie {

using detail::check_legal;
using detail::quoted;

std::string to_uci(Move m) {
    return detail::write_uci(m);
}

std::string to_san(const Position& p, Move m) {
    return detail::write_san(p, m);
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
    return detail::read_san(p, text);
}

Result<Move> parse_move(const Position& p, std::string_view text) {
    const bool uci_shape = text == "0000" || ((text.size() == 4 || text.size() == 5) &&
                                              text[0] >= 'a' && text[0] <= 'h' && text[1] >= '1' &&
                                              text[1] <= '8' && text[2] >= 'a' && text[2] <= 'h');
    return uci_shape ? parse_uci_move(p, text) : parse_san_move(p, text);
}

}  // namespace rookie

// ---- The n x n board (board/sized_notation.hpp) --------------------------------------------

namespace rookie::sized {

namespace {

// The length of the square name at the start of text ("a10b10" -> 3), 0 if none.
std::size_t square_length(std::string_view text) {
    if (text.empty() || text[0] < 'a' || text[0] > 'p') return 0;
    std::size_t k = 1;
    while (k < text.size() && k < 3 && text[k] >= '0' && text[k] <= '9') ++k;
    return k > 1 ? k : 0;
}

}  // namespace

std::string to_uci(Move m) {
    return detail::write_uci(m);
}

std::string to_san(const Position& p, Move m) {
    return detail::write_san(p, m);
}

Result<Move> parse_move(const Position& p, std::string_view text) {
    const std::size_t first = square_length(text);
    if (first > 0 && first < text.size()) {
        const std::size_t second = square_length(text.substr(first));
        if (second > 0 && first + second == text.size()) {
            const auto from = parse_square(text.substr(0, first), p.size);
            const auto to = parse_square(text.substr(first), p.size);
            if (!from)
                return Error{"move " + detail::quoted(text) + ": no square " +
                             detail::quoted(text.substr(0, first)) + " on this board"};
            if (!to)
                return Error{"move " + detail::quoted(text) + ": no square " +
                             detail::quoted(text.substr(first)) + " on this board"};
            return detail::check_legal(p, *from, *to, text);
        }
    }
    return detail::read_san(p, text);
}

}  // namespace rookie::sized
