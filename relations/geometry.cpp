#include "relations/geometry.hpp"

#include <cstdlib>

#include "board/movegen.hpp"

namespace rookie::krk {

namespace {

int side_extent(int rook, int king) {
    return king < rook ? rook : 7 - rook;
}

}  // namespace

int room(const Position& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    if (rx == bx || ry == by) return 15;
    return side_extent(rx, bx) + side_extent(ry, by);
}

Square critical_square(const Position& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const int cx = bx == rx ? rx : bx < rx ? rx - 1 : rx + 1;
    const int cy = by == ry ? ry : by < ry ? ry - 1 : ry + 1;
    return make_square(cx, cy);
}

bool rook_divides(const Position& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const bool files = (wx < rx && rx < bx) || (bx < rx && rx < wx);
    const bool ranks = (wy < ry && ry < by) || (by < ry && ry < wy);
    return files || ranks;
}

bool rook_exposed(const Position& p) {
    const int guard = distance(p.white_king, p.white_rook);
    const int threat = distance(p.black_king, p.white_rook);
    return p.side_to_move == Color::White ? guard > threat + 1 : guard > threat;
}

bool l_pattern(const Position& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const bool along_rank =
        wy == by && std::abs(wx - bx) == 2 && rx == wx && std::abs(ry - wy) == 1;
    const bool along_file =
        wx == bx && std::abs(wy - by) == 2 && ry == wy && std::abs(rx - wx) == 1;
    return along_rank || along_file;
}

bool kings_in_opposition(const Position& p) {
    const bool same_line = file_of(p.white_king) == file_of(p.black_king) ||
                           rank_of(p.white_king) == rank_of(p.black_king);
    return same_line && distance(p.white_king, p.black_king) == 2;
}

bool on_edge(Square s) {
    return file_of(s) == 0 || file_of(s) == 7 || rank_of(s) == 0 || rank_of(s) == 7;
}

bool on_common_edge(Square a, Square b) {
    return (file_of(a) == 0 && file_of(b) == 0) || (file_of(a) == 7 && file_of(b) == 7) ||
           (rank_of(a) == 0 && rank_of(b) == 0) || (rank_of(a) == 7 && rank_of(b) == 7);
}

bool bk_edge_confined(const Position& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    // Each edge e: the black king on it, the rook on the line next to it, the white king not
    // between them (on the edge line itself).
    return (bx == 0 && rx == 1 && wx >= 1) || (bx == 7 && rx == 6 && wx <= 6) ||
           (by == 0 && ry == 1 && wy >= 1) || (by == 7 && ry == 6 && wy <= 6);
}

int black_mobility(const Position& p) {
    Position q = p;
    q.side_to_move = Color::Black;
    return popcount(black_king_targets(q));
}

}  // namespace rookie::krk
