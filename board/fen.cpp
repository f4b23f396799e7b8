#include "board/fen.hpp"

#include "board/text_fields.hpp"

#include <charconv>
#include <cstdint>
#include <limits>
#include <vector>

namespace rookie {

namespace {

using detail::parse_counter;
using detail::quoted;
using detail::split_fields;

// Pieces as read from the placement field, before deciding which side owns the rook.
struct Placement {
    Square white_king = Square::None;
    Square black_king = Square::None;
    Square rook = Square::None;
    Color rook_owner = Color::White;
};

Result<Placement> parse_placement(std::string_view field) {
    std::vector<std::string_view> ranks;
    for (std::size_t start = 0;;) {
        const std::size_t slash = field.find('/', start);
        ranks.push_back(field.substr(start, slash - start));
        if (slash == std::string_view::npos) break;
        start = slash + 1;
    }
    if (ranks.size() != 8)
        return Error{"placement: " + std::to_string(ranks.size()) + " ranks; expected 8"};

    Placement pl;
    for (std::size_t i = 0; i < ranks.size(); ++i) {
        const int rank = 7 - static_cast<int>(i);
        const std::string rank_name = "rank " + std::to_string(rank + 1);
        int file = 0;
        for (char c : ranks[i]) {
            if (c >= '1' && c <= '8') {
                file += c - '0';
                continue;
            }
            if (std::string_view("KkRrPNBQpnbq").find(c) == std::string_view::npos)
                return Error{"placement: bad character " + quoted(std::string(1, c)) + " in " +
                             rank_name};
            const Square sq = file < 8 ? make_square(file, rank) : Square::None;
            ++file;
            if (sq == Square::None) continue;  // too many files: counted, reported below
            const std::string where = std::string(1, c) + "' on " + to_string(sq);
            switch (c) {
                case 'K':
                    if (pl.white_king != Square::None) return Error{"placement: two white kings"};
                    pl.white_king = sq;
                    break;
                case 'k':
                    if (pl.black_king != Square::None) return Error{"placement: two black kings"};
                    pl.black_king = sq;
                    break;
                case 'R':
                case 'r':
                    if (pl.rook != Square::None)
                        return Error{"not a KRK position: a second rook ('" + where + ")"};
                    pl.rook = sq;
                    pl.rook_owner = c == 'R' ? Color::White : Color::Black;
                    break;
                default:  // the other pieces
                    return Error{"not a KRK position: '" + where};
            }
        }
        if (file != 8)
            return Error{"placement: " + rank_name + " has " + std::to_string(file) + " files"};
    }
    if (pl.white_king == Square::None) return Error{"white king missing"};
    if (pl.black_king == Square::None) return Error{"black king missing"};
    return pl;
}

// Mirrors the ranks of a square (the colour flip's action on squares).
Square mirror_ranks(Square s) {
    return transform(Symmetry::MirrorRanks, s);
}

}  // namespace

Move OrientedPosition::to_original(Move m) const {
    return flipped ? transform(Symmetry::MirrorRanks, m) : m;
}

std::string OrientedPosition::original_fen() const {
    return to_fen(position, flipped);
}

Result<OrientedPosition> parse_fen_oriented(std::string_view fen) {
    const auto fields = split_fields(fen);
    if (fields.empty()) return Error{"empty FEN"};
    if (fields.size() != 6 && fields.size() != 4)
        return Error{"FEN has " + std::to_string(fields.size()) +
                     " fields; expected 6 (or 4 without the clocks)"};

    const auto placement = parse_placement(fields[0]);
    if (!placement) return Error{placement.error()};

    Color stm;
    if (fields[1] == "w")
        stm = Color::White;
    else if (fields[1] == "b")
        stm = Color::Black;
    else
        return Error{"side to move " + quoted(fields[1]) + " must be 'w' or 'b'"};

    if (fields[2] != "-") {
        if (fields[2].find_first_not_of("KQkq") == std::string_view::npos)
            return Error{"castling rights " + quoted(fields[2]) + " are not supported in KRK"};
        return Error{"castling field " + quoted(fields[2]) + " is not valid"};
    }
    if (fields[3] != "-") {
        if (parse_square(fields[3]))
            return Error{"en passant square " + quoted(fields[3]) + " is impossible in KRK"};
        return Error{"en passant field " + quoted(fields[3]) + " is not valid"};
    }

    OrientedPosition out;
    Position& p = out.position;
    if (fields.size() == 6) {
        const auto halfmove = parse_counter(fields[4], "halfmove clock", 0);
        if (!halfmove) return Error{halfmove.error()};
        const auto fullmove = parse_counter(fields[5], "fullmove number", 1);
        if (!fullmove) return Error{fullmove.error()};
        p.halfmove_clock = *halfmove;
        p.fullmove_number = *fullmove;
    }

    const Placement& pl = *placement;
    out.flipped = pl.rook != Square::None && pl.rook_owner == Color::Black;
    if (out.flipped) {
        // Black owns the rook: swap colours and mirror the ranks so that white owns it.
        p.white_king = mirror_ranks(pl.black_king);
        p.black_king = mirror_ranks(pl.white_king);
        p.white_rook = mirror_ranks(pl.rook);
        p.side_to_move = ~stm;
    } else {
        p.white_king = pl.white_king;
        p.black_king = pl.black_king;
        p.white_rook = pl.rook;
        p.side_to_move = stm;
    }
    if (const auto why = legality_error(p)) return Error{std::string(*why)};
    return out;
}

Result<Position> parse_fen(std::string_view fen) {
    const auto oriented = parse_fen_oriented(fen);
    if (!oriented) return Error{oriented.error()};
    if (oriented->flipped)
        return Error{
            "black owns the rook; only positions with the rook on white's side are "
            "accepted here"};
    return oriented->position;
}

std::string to_fen(const Position& p, bool colours_flipped) {
    // The pieces as they stand on the board to be written, with FEN letters.
    std::array<char, SquareCount> board{};
    auto put = [&](Square s, char c) {
        if (s != Square::None)
            board[static_cast<std::size_t>(index(colours_flipped ? mirror_ranks(s) : s))] = c;
    };
    put(p.white_king, colours_flipped ? 'k' : 'K');
    put(p.black_king, colours_flipped ? 'K' : 'k');
    put(p.white_rook, colours_flipped ? 'r' : 'R');
    const Color stm = colours_flipped ? ~p.side_to_move : p.side_to_move;

    std::string fen;
    for (int rank = 7; rank >= 0; --rank) {
        int empty = 0;
        for (int file = 0; file < 8; ++file) {
            const char c = board[static_cast<std::size_t>(index(make_square(file, rank)))];
            if (c == 0) {
                ++empty;
                continue;
            }
            if (empty) fen += static_cast<char>('0' + empty);
            empty = 0;
            fen += c;
        }
        if (empty) fen += static_cast<char>('0' + empty);
        if (rank) fen += '/';
    }
    fen += stm == Color::White ? " w - - " : " b - - ";
    fen += std::to_string(p.halfmove_clock) + " " + std::to_string(p.fullmove_number);
    return fen;
}

std::string to_fen(const Position& p) {
    return to_fen(p, false);
}

}  // namespace rookie
