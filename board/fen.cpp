// FEN for both boards: one reader and one writer, templates over the position type and
// instantiated for the 8x8 Position and sized::Position at the end of this file. What differs
// between the boards (the number of ranks, how runs of empty squares are written, whether black
// may own the rook) is in board/text_traits.hpp.

#include "board/fen.hpp"

#include <array>
#include <string>
#include <vector>

#include "board/sized_notation.hpp"
#include "board/text_fields.hpp"
#include "board/text_traits.hpp"

namespace rookie::detail {

namespace {

// Pieces as read from the placement field, before deciding which side owns the rook.
template <class S>
struct Placement {
    int size = 0;
    S white_king = S::None;
    S black_king = S::None;
    S rook = S::None;
    Color rook_owner = Color::White;
};

std::vector<std::string_view> split(std::string_view text, char sep) {
    std::vector<std::string_view> out;
    for (std::size_t start = 0;;) {
        const std::size_t at = text.find(sep, start);
        out.push_back(text.substr(start, at - start));
        if (at == std::string_view::npos) return out;
        start = at + 1;
    }
}

// Reads the placement field: ranks from the last to the first, separated by '/'; in each, files
// from a, a piece letter or a run of empty squares. `size` > 0 asks for that board size.
template <class P>
Result<Placement<typename BoardText<P>::Square>> parse_placement(std::string_view field, int size) {
    using B = BoardText<P>;
    using S = typename B::Square;
    const auto ranks = split(field, '/');
    const int n = static_cast<int>(ranks.size());
    if (const auto why = B::rank_count_error(n, size)) return Error{*why};

    const P board = B::empty(n);
    Placement<S> pl;
    pl.size = n;
    for (int i = 0; i < n; ++i) {
        const int rank = n - 1 - i;
        const std::string_view text = ranks[static_cast<std::size_t>(i)];
        const std::string rank_name = "rank " + std::to_string(rank + 1);
        int file = 0;
        for (std::size_t k = 0; k < text.size();) {
            const char c = text[k];
            if (B::decimal_runs && c >= '0' && c <= '9') {
                if (c == '0') return Error{"placement: a run of 0 empty squares in " + rank_name};
                int run = 0;
                while (k < text.size() && text[k] >= '0' && text[k] <= '9' && run <= 99)
                    run = 10 * run + (text[k++] - '0');
                file += run;
                continue;
            }
            ++k;
            if (!B::decimal_runs && c >= '1' && c <= '8') {
                file += c - '0';
                continue;
            }
            if (std::string_view("KkRrPNBQpnbq").find(c) == std::string_view::npos)
                return Error{"placement: bad character " + quoted(std::string(1, c)) + " in " +
                             rank_name};
            if (file >= n) {
                ++file;
                continue;  // too many files: counted, reported below
            }
            const S sq = square_on(board, file++, rank);
            const std::string where = std::string(1, c) + "' on " + to_string(sq);
            switch (c) {
                case 'K':
                    if (pl.white_king != S::None) return Error{"placement: two white kings"};
                    pl.white_king = sq;
                    break;
                case 'k':
                    if (pl.black_king != S::None) return Error{"placement: two black kings"};
                    pl.black_king = sq;
                    break;
                case 'R':
                case 'r':
                    if (c == 'r' && !B::black_rook_allowed)
                        return Error{"black owns the rook on " + to_string(sq) +
                                     "; on an n x n board the rook must be white's"};
                    if (pl.rook != S::None)
                        return Error{"not a KRK position: a second rook ('" + where + ")"};
                    pl.rook = sq;
                    pl.rook_owner = c == 'R' ? Color::White : Color::Black;
                    break;
                default:  // the other pieces
                    return Error{"not a KRK position: '" + where};
            }
        }
        if (file != n)
            return Error{"placement: " + rank_name + " has " + std::to_string(file) +
                         " files; expected " + std::to_string(n)};
    }
    if (pl.white_king == S::None) return Error{"white king missing"};
    if (pl.black_king == S::None) return Error{"black king missing"};
    return pl;
}

// Mirrors the ranks of a square of p's board (the colour flip's action on squares).
template <class P, class S>
S mirror_ranks(const P& p, S s) {
    return s == S::None ? s : square_on(p, file_of(s), last_line(p) - rank_of(s));
}

}  // namespace

/// A position read from a FEN, and whether the colours were flipped to give white the rook.
template <class P>
struct FenRead {
    P position;
    bool flipped = false;
};

/// Reads a FEN of a board of P's type (of that size when `size` > 0): placement, side to move,
/// "-" "-", and the optional clocks; a legal position, or the first field found wrong.
template <class P>
Result<FenRead<P>> read_fen(std::string_view fen, int size) {
    const auto fields = split_fields(fen);
    if (fields.empty()) return Error{"empty FEN"};
    if (fields.size() != 6 && fields.size() != 4)
        return Error{"FEN has " + std::to_string(fields.size()) +
                     " fields; expected 6 (or 4 without the clocks)"};

    const auto placement = parse_placement<P>(fields[0], size);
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
        if (BoardText<P>::parse_square(fields[3], placement->size))
            return Error{"en passant square " + quoted(fields[3]) + " is impossible in KRK"};
        return Error{"en passant field " + quoted(fields[3]) + " is not valid"};
    }

    FenRead<P> out{BoardText<P>::empty(placement->size)};
    P& p = out.position;
    if (fields.size() == 6) {
        const auto halfmove = parse_counter(fields[4], "halfmove clock", 0);
        if (!halfmove) return Error{halfmove.error()};
        const auto fullmove = parse_counter(fields[5], "fullmove number", 1);
        if (!fullmove) return Error{fullmove.error()};
        p.halfmove_clock = *halfmove;
        p.fullmove_number = *fullmove;
    }

    const auto& pl = *placement;
    out.flipped = pl.rook != decltype(pl.rook)::None && pl.rook_owner == Color::Black;
    if (out.flipped) {
        // Black owns the rook: swap colours and mirror the ranks so that white owns it.
        p.white_king = mirror_ranks(p, pl.black_king);
        p.black_king = mirror_ranks(p, pl.white_king);
        p.white_rook = mirror_ranks(p, pl.rook);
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

/// The six fields of p's FEN; with `colours_flipped`, of its colour-flipped image (ranks
/// mirrored, colours swapped, the other side to move).
template <class P>
std::string write_fen(const P& p, bool colours_flipped) {
    std::string fen;
    for (int rank = last_line(p); rank >= 0; --rank) {
        int empty = 0;
        for (int file = 0; file <= last_line(p); ++file) {
            auto s = square_on(p, file, rank);
            if (colours_flipped) s = mirror_ranks(p, s);  // p's square written here
            char c = s == p.white_king   ? 'K'
                     : s == p.black_king ? 'k'
                     : s == p.white_rook ? 'R'
                                         : 0;
            if (c == 0) {
                ++empty;
                continue;
            }
            if (colours_flipped) c = static_cast<char>(c ^ ('a' ^ 'A'));  // swap the case
            if (empty) fen += std::to_string(empty);
            empty = 0;
            fen += c;
        }
        if (empty) fen += std::to_string(empty);
        if (rank) fen += '/';
    }
    const Color stm = colours_flipped ? ~p.side_to_move : p.side_to_move;
    fen += stm == Color::White ? " w - - " : " b - - ";
    return fen + std::to_string(p.halfmove_clock) + " " + std::to_string(p.fullmove_number);
}

template struct FenRead<Position>;
template struct FenRead<sized::Position>;
template Result<FenRead<Position>> read_fen<Position>(std::string_view, int);
template Result<FenRead<sized::Position>> read_fen<sized::Position>(std::string_view, int);
template std::string write_fen(const Position&, bool);
template std::string write_fen(const sized::Position&, bool);

}  // namespace rookie::detail

// ---- The 8x8 board's FEN (board/fen.hpp) -------------------------------------------------

namespace rookie {

Move OrientedPosition::to_original(Move m) const {
    return flipped ? transform(Symmetry::MirrorRanks, m) : m;
}

std::string OrientedPosition::original_fen() const {
    return to_fen(position, flipped);
}

Result<OrientedPosition> parse_fen_oriented(std::string_view fen) {
    const auto read = detail::read_fen<Position>(fen, 8);
    if (!read) return Error{read.error()};
    return OrientedPosition{read->position, read->flipped};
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
    return detail::write_fen(p, colours_flipped);
}

std::string to_fen(const Position& p) {
    return to_fen(p, false);
}

}  // namespace rookie

// ---- The n x n board's FEN (board/sized_notation.hpp) ------------------------------------

namespace rookie::sized {

Result<Position> parse_fen(std::string_view fen, int size) {
    const auto read = detail::read_fen<Position>(fen, size);
    if (!read) return Error{read.error()};
    return read->position;
}

std::string to_fen(const Position& p) {
    return detail::write_fen(p, false);
}

}  // namespace rookie::sized
