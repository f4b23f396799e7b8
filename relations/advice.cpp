#include "relations/advice.hpp"

#include <algorithm>
#include <cstdlib>

#include "board/movegen.hpp"
#include "relations/geometry.hpp"

namespace rookie::krk {

namespace {

// The room is small and the kings stand on one edge: a king move there risks stalemate or
// handing black the tempo it needs.
template <class P>
bool crowded(const P& after) {
    return room(after) <= 3 && on_common_edge(after, after.white_king, after.black_king);
}

// The rook may move from its square to t: along its file or rank, onto an empty square, with
// no king in between.
template <class P, class S>
bool rook_reaches(const P& p, S t) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int tx = file_of(t), ty = rank_of(t);
    if ((rx != tx && ry != ty) || t == p.white_rook || t == p.white_king || t == p.black_king)
        return false;
    auto between = [&](S k) {
        const int kx = file_of(k), ky = rank_of(k);
        if (rx == tx) return kx == rx && std::min(ry, ty) < ky && ky < std::max(ry, ty);
        return ky == ry && std::min(rx, tx) < kx && kx < std::max(rx, tx);
    };
    return !between(p.white_king) && !between(p.black_king);
}

// Some legal move of p checkmates (mating_moves(p) is not empty), found without listing every
// move. A mate gives check and only the rook checks, so a mating move is a rook move to the
// black king's file or rank, onto (rx, by) or (bx, ry), or a king move that uncovers the rook
// (the white king stood between the rook and the black king on their line).
template <class P>
bool has_mating_move(const P& p) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    for (const auto t : {square_on(p, rx, by), square_on(p, bx, ry)})
        if (rook_reaches(p, t) && is_checkmate(make_move(p, MoveOf<P>(p.white_rook, t))))
            return true;
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const bool shields = (rx == bx && wx == rx && std::min(ry, by) < wy && wy < std::max(ry, by)) ||
                         (ry == by && wy == ry && std::min(rx, bx) < wx && wx < std::max(rx, bx));
    if (!shields) return false;
    for (auto m : legal_moves(p))
        if (m.from() == p.white_king && is_checkmate(make_move(p, m))) return true;
    return false;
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
            if (!next.has_rook() || !has_mating_move(next)) {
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
MoveListOf<P> maximal_squeeze(const P& p, const MoveListOf<P>& squeeze) {
    int best = 2 * board_size(p);
    for (auto m : squeeze) best = std::min(best, room(make_move(p, m)));
    MoveListOf<P> out;
    for (auto m : squeeze)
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
        if (new_edge && distance(m.to(), p.black_king) >= far_distance(p) &&
            count_moves(make_move(p, m)) > 0)
            out.push_back(m);
    }
    return out;
}

// The two boards' instantiations.
template bool safe_after(const Position&);
template MoveListOf<Position> mating_moves(const Position&);
template MoveListOf<Position> mate_in_two_moves(const Position&);
template MoveListOf<Position> squeeze_moves(const Position&, bool);
template MoveListOf<Position> maximal_squeeze(const Position&, const MoveListOf<Position>&);
template MoveListOf<Position> approach_moves(const Position&, bool);
template MoveListOf<Position> keep_room_moves(const Position&, bool);
template MoveListOf<Position> rook_home_moves(const Position&);
template MoveListOf<Position> rook_safe_moves(const Position&);
template bool safe_after(const sized::Position&);
template MoveListOf<sized::Position> mating_moves(const sized::Position&);
template MoveListOf<sized::Position> mate_in_two_moves(const sized::Position&);
template MoveListOf<sized::Position> squeeze_moves(const sized::Position&, bool);
template MoveListOf<sized::Position> maximal_squeeze(const sized::Position&,
                                                     const MoveListOf<sized::Position>&);
template MoveListOf<sized::Position> approach_moves(const sized::Position&, bool);
template MoveListOf<sized::Position> keep_room_moves(const sized::Position&, bool);
template MoveListOf<sized::Position> rook_home_moves(const sized::Position&);
template MoveListOf<sized::Position> rook_safe_moves(const sized::Position&);

}  // namespace rookie::krk
