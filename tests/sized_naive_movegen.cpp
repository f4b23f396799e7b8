#include "tests/sized_naive_movegen.hpp"

#include <algorithm>

namespace rookie::testing {

namespace {

using sized::Square;

bool occupied(const sized::Position& p, Square s) {
    return s == p.white_king || s == p.black_king || s == p.white_rook;
}

// The rook on `from` reaches `to`: the same file or rank, every square strictly between empty.
bool rook_reaches(const sized::Position& p, Square from, Square to) {
    const int fx = sized::file_of(from), fy = sized::rank_of(from);
    const int tx = sized::file_of(to), ty = sized::rank_of(to);
    if (from == Square::None || from == to || (fx != tx && fy != ty)) return false;
    const int dx = (tx > fx) - (tx < fx), dy = (ty > fy) - (ty < fy);
    for (int x = fx + dx, y = fy + dy; x != tx || y != ty; x += dx, y += dy)
        if (occupied(p, sized::make_square(x, y))) return false;
    return true;
}

}  // namespace

bool naive_in_check(const sized::Position& p) {
    return p.side_to_move == Color::Black && rook_reaches(p, p.white_rook, p.black_king);
}

std::vector<sized::Move> naive_moves(const sized::Position& p) {
    std::vector<sized::Move> out;
    auto keep = [&](Square from, Square to, sized::Position after) {
        after.side_to_move = ~p.side_to_move;
        if (sized::is_legal(after)) out.push_back(sized::Move(from, to));
    };
    for (int y = 0; y < p.size; ++y)
        for (int x = 0; x < p.size; ++x) {
            const Square to = sized::make_square(x, y);
            if (p.side_to_move == Color::White) {
                if (sized::distance(p.white_king, to) == 1 && !occupied(p, to)) {
                    sized::Position q = p;
                    q.white_king = to;
                    keep(p.white_king, to, q);
                }
                if (p.has_rook() && !occupied(p, to) && rook_reaches(p, p.white_rook, to)) {
                    sized::Position q = p;
                    q.white_rook = to;
                    keep(p.white_rook, to, q);
                }
            } else if (sized::distance(p.black_king, to) == 1 && to != p.white_king) {
                sized::Position q = p;
                q.black_king = to;
                if (to == p.white_rook) q.white_rook = Square::None;
                // Black may not stand in check after its move: with white to move, legality
                // asks exactly that (and the kings apart).
                keep(p.black_king, to, q);
            }
        }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace rookie::testing
