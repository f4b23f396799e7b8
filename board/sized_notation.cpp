#include "board/sized_notation.hpp"

#include "board/text_fields.hpp"

#include <charconv>
#include <limits>
#include <vector>

namespace rookie::sized {

namespace {

using detail::check_legal;
using detail::parse_counter;
using detail::quoted;
using detail::split_fields;

std::vector<std::string_view> split(std::string_view text, char sep) {
    std::vector<std::string_view> out;
    for (std::size_t start = 0;;) {
        const std::size_t at = text.find(sep, start);
        out.push_back(text.substr(start, at - start));
        if (at == std::string_view::npos) return out;
        start = at + 1;
    }
}

// Reads the placement field into p (pieces and size).
std::optional<std::string> parse_placement(std::string_view field, int size, Position& p) {
    const auto ranks = split(field, '/');
    const int n = static_cast<int>(ranks.size());
    if (size > 0 && n != size)
        return "placement: " + std::to_string(n) + " ranks; expected " + std::to_string(size) +
               " (--size " + std::to_string(size) + ")";
    if (n < MinSize || n > MaxSize)
        return "placement: " + std::to_string(n) + " ranks; boards from " +
               std::to_string(MinSize) + "x" + std::to_string(MinSize) + " to " +
               std::to_string(MaxSize) + "x" + std::to_string(MaxSize) + " are supported";
    p.size = static_cast<std::uint8_t>(n);
    for (int i = 0; i < n; ++i) {
        const int rank = n - 1 - i;
        const std::string_view text = ranks[static_cast<std::size_t>(i)];
        const std::string rank_name = "rank " + std::to_string(rank + 1);
        int file = 0;
        for (std::size_t k = 0; k < text.size();) {
            const char c = text[k];
            if (c >= '0' && c <= '9') {
                if (c == '0') return "placement: a run of 0 empty squares in " + rank_name;
                int run = 0;
                while (k < text.size() && text[k] >= '0' && text[k] <= '9' && run <= 99)
                    run = 10 * run + (text[k++] - '0');
                file += run;
                continue;
            }
            ++k;
            if (file >= n) {
                ++file;
                continue;  // too many files: reported below
            }
            const Square sq = make_square(file++, rank);
            switch (c) {
                case 'K':
                    if (p.white_king != Square::None)
                        return std::string("placement: two white kings");
                    p.white_king = sq;
                    break;
                case 'k':
                    if (p.black_king != Square::None)
                        return std::string("placement: two black kings");
                    p.black_king = sq;
                    break;
                case 'R':
                    if (p.white_rook != Square::None)
                        return "not a KRK position: a second rook on " + to_string(sq);
                    p.white_rook = sq;
                    break;
                case 'r':
                    return "black owns the rook on " + to_string(sq) +
                           "; on an n x n board the rook must be white's";
                default:
                    if (std::string_view("PNBQpnbq").find(c) != std::string_view::npos)
                        return "not a KRK position: '" + std::string(1, c) + "' on " +
                               to_string(sq);
                    return "placement: bad character " + quoted(std::string(1, c)) + " in " +
                           rank_name;
            }
        }
        if (file != n)
            return "placement: " + rank_name + " has " + std::to_string(file) +
                   " files; expected " + std::to_string(n);
    }
    if (p.white_king == Square::None) return std::string("white king missing");
    if (p.black_king == Square::None) return std::string("black king missing");
    return std::nullopt;
}

// The length of the square name at the start of text ("a10b10" -> 3), 0 if none.
std::size_t square_length(std::string_view text) {
    if (text.empty() || text[0] < 'a' || text[0] > 'p') return 0;
    std::size_t k = 1;
    while (k < text.size() && k < 3 && text[k] >= '0' && text[k] <= '9') ++k;
    return k > 1 ? k : 0;
}

}  // namespace

Result<Position> parse_fen(std::string_view fen, int size) {
    const auto fields = split_fields(fen);
    if (fields.empty()) return Error{"empty FEN"};
    if (fields.size() != 6 && fields.size() != 4)
        return Error{"FEN has " + std::to_string(fields.size()) +
                     " fields; expected 6 (or 4 without the clocks)"};
    Position p;
    if (const auto why = parse_placement(fields[0], size, p)) return Error{*why};
    if (fields[1] == "w")
        p.side_to_move = Color::White;
    else if (fields[1] == "b")
        p.side_to_move = Color::Black;
    else
        return Error{"side to move " + quoted(fields[1]) + " must be 'w' or 'b'"};
    if (fields[2] != "-")
        return Error{"castling field " + quoted(fields[2]) + " must be '-' in KRK"};
    if (fields[3] != "-")
        return Error{"en passant field " + quoted(fields[3]) + " must be '-' in KRK"};
    if (fields.size() == 6) {
        const auto halfmove = parse_counter(fields[4], "halfmove clock", 0);
        if (!halfmove) return Error{halfmove.error()};
        const auto fullmove = parse_counter(fields[5], "fullmove number", 1);
        if (!fullmove) return Error{fullmove.error()};
        p.halfmove_clock = *halfmove;
        p.fullmove_number = *fullmove;
    }
    if (const auto why = legality_error(p)) return Error{std::string(*why)};
    return p;
}

std::string to_fen(const Position& p) {
    std::string fen;
    for (int rank = p.size - 1; rank >= 0; --rank) {
        int empty = 0;
        for (int file = 0; file < p.size; ++file) {
            const Square s = make_square(file, rank);
            const char c = s == p.white_king   ? 'K'
                           : s == p.black_king ? 'k'
                           : s == p.white_rook ? 'R'
                                               : 0;
            if (c == 0) {
                ++empty;
                continue;
            }
            if (empty) fen += std::to_string(empty);
            empty = 0;
            fen += c;
        }
        if (empty) fen += std::to_string(empty);
        if (rank) fen += '/';
    }
    fen += p.side_to_move == Color::White ? " w - - " : " b - - ";
    return fen + std::to_string(p.halfmove_clock) + " " + std::to_string(p.fullmove_number);
}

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

Result<Move> parse_move(const Position& p, std::string_view text) {
    const std::size_t first = square_length(text);
    if (first > 0 && first < text.size()) {
        const std::size_t second = square_length(text.substr(first));
        if (second > 0 && first + second == text.size()) {
            const auto from = parse_square(text.substr(0, first), p.size);
            const auto to = parse_square(text.substr(first), p.size);
            if (!from)
                return Error{"move " + quoted(text) + ": no square " +
                             quoted(text.substr(0, first)) + " on this board"};
            if (!to)
                return Error{"move " + quoted(text) + ": no square " + quoted(text.substr(first)) +
                             " on this board"};
            return check_legal(p, *from, *to, text);
        }
    }
    std::string_view s = text;
    while (!s.empty() && (s.back() == '+' || s.back() == '#' || s.back() == '!' || s.back() == '?'))
        s.remove_suffix(1);
    const std::string not_a_move =
        "move " + quoted(text) + " is neither coordinates (like a10b10) nor SAN (like Ra10+)";
    if (s.size() < 3 || (s.front() != 'K' && s.front() != 'R')) return Error{not_a_move};
    const char piece = s.front();
    s.remove_prefix(1);
    const bool capture = s.front() == 'x';
    if (capture) s.remove_prefix(1);
    const auto to = parse_square(s, p.size);
    if (!to) return Error{not_a_move};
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

}  // namespace rookie::sized
