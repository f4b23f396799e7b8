#include "relations/advice.hpp"

#include <algorithm>
#include <cstdlib>

#include "board/movegen.hpp"
#include "relations/geometry.hpp"

namespace rookie::krk {

namespace {

template <class M>
bool diagonal(M m) {
    return file_of(m.from()) != file_of(m.to()) && rank_of(m.from()) != rank_of(m.to());
}

// Diagonal moves of `all` if there are any, else the others.
template <class L>
L diagonal_first(const L& all) {
    L diag, orth;
    for (auto m : all) (diagonal(m) ? diag : orth).push_back(m);
    return diag.empty() ? orth : diag;
}

// The room is small and the kings stand on one edge: a king move there risks stalemate or
// handing black the tempo it needs.
template <class P>
bool crowded(const P& after) {
    return room(after) <= 3 && on_common_edge(after, after.white_king, after.black_king);
}

}  // namespace

template <class P>
bool safe_after(const P& after) {
    return !rook_exposed(after) && count_moves(after) > 0;
}

template <class P>
MoveListOf<P> mating_moves(const P& p) {
    MoveListOf<P> out;
    for (auto m : legal_moves(p))
        if (is_checkmate(make_move(p, m))) out.push_back(m);
    return out;
}

template <class P>
MoveListOf<P> mate_in_two_moves(const P& p) {
    MoveListOf<P> out;
    for (auto m : legal_moves(p)) {
        const P after = make_move(p, m);
        if (!safe_after(after)) continue;
        bool every_reply_mates = true;
        for (auto r : legal_moves(after)) {
            const P next = make_move(after, r);
            if (!next.has_rook() || mating_moves(next).empty()) {
                every_reply_mates = false;
                break;
            }
        }
        if (every_reply_mates) out.push_back(m);
    }
    return out;
}

template <class P>
MoveListOf<P> squeeze_moves(const P& p, bool maximal) {
    MoveListOf<P> candidates;
    int best = 2 * board_size(p);  // above any room
    const int before = room(p);
    for (auto m : legal_moves(p)) {
        if (m.from() != p.white_rook) continue;
        const P after = make_move(p, m);
        const int r = room(after);
        if (r < before && safe_after(after) && rook_divides(after)) {
            candidates.push_back(m);
            best = std::min(best, r);
        }
    }
    if (!maximal) return candidates;
    MoveListOf<P> out;
    for (auto m : candidates)
        if (room(make_move(p, m)) == best) out.push_back(m);
    return out;
}

template <class P>
MoveListOf<P> approach_moves(const P& p, bool prefer_diagonal) {
    MoveListOf<P> all;
    const int before = manhattan(p.white_king, critical_square(p));
    for (auto m : legal_moves(p)) {
        if (m.from() != p.white_king) continue;
        const P after = make_move(p, m);
        if (manhattan(after.white_king, critical_square(after)) >= before) continue;
        if (!safe_after(after) || !(rook_divides(after) || l_pattern(after))) continue;
        if (crowded(after)) continue;
        all.push_back(m);
    }
    return prefer_diagonal ? diagonal_first(all) : all;
}

template <class P>
MoveListOf<P> keep_room_moves(const P& p, bool prefer_diagonal) {
    MoveListOf<P> all;
    const int apart = distance(p.white_king, p.white_rook);
    for (auto m : legal_moves(p)) {
        if (m.from() != p.white_king) continue;
        const P after = make_move(p, m);
        if (!safe_after(after) || !rook_divides(after)) continue;
        if (distance(after.white_king, after.white_rook) > apart) continue;
        if (crowded(after)) continue;
        all.push_back(m);
    }
    return prefer_diagonal ? diagonal_first(all) : all;
}

template <class P>
MoveListOf<P> rook_home_moves(const P& p) {
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const int home_file = bx > wx ? wx + 1 : bx < wx ? wx - 1 : -1;
    const int home_rank = by > wy ? wy + 1 : by < wy ? wy - 1 : -1;
    MoveListOf<P> out;
    for (auto m : legal_moves(p)) {
        if (m.from() != p.white_rook) continue;
        const bool home = file_of(m.to()) == home_file || rank_of(m.to()) == home_rank;
        if (home && safe_after(make_move(p, m))) out.push_back(m);
    }
    return out;
}

template <class P>
MoveListOf<P> rook_safe_moves(const P& p) {
    MoveListOf<P> out;
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    for (auto m : legal_moves(p)) {
        if (m.from() != p.white_rook) continue;
        const int x = file_of(m.to()), y = rank_of(m.to());
        const int last = last_line(p);
        const bool new_edge =
            ((x == 0 || x == last) && x != rx) || ((y == 0 || y == last) && y != ry);
        if (new_edge && distance(m.to(), p.black_king) > 2 && count_moves(make_move(p, m)) > 0)
            out.push_back(m);
    }
    return out;
}

// The two boards' instantiations.
template bool safe_after(const Position&);
template MoveListOf<Position> mating_moves(const Position&);
template MoveListOf<Position> mate_in_two_moves(const Position&);
template MoveListOf<Position> squeeze_moves(const Position&, bool);
template MoveListOf<Position> approach_moves(const Position&, bool);
template MoveListOf<Position> keep_room_moves(const Position&, bool);
template MoveListOf<Position> rook_home_moves(const Position&);
template MoveListOf<Position> rook_safe_moves(const Position&);
template bool safe_after(const sized::Position&);
template MoveListOf<sized::Position> mating_moves(const sized::Position&);
template MoveListOf<sized::Position> mate_in_two_moves(const sized::Position&);
template MoveListOf<sized::Position> squeeze_moves(const sized::Position&, bool);
template MoveListOf<sized::Position> approach_moves(const sized::Position&, bool);
template MoveListOf<sized::Position> keep_room_moves(const sized::Position&, bool);
template MoveListOf<sized::Position> rook_home_moves(const sized::Position&);
template MoveListOf<sized::Position> rook_safe_moves(const sized::Position&);

}  // namespace rookie::krk
