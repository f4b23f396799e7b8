#include "relations/advice.hpp"

#include <algorithm>
#include <cstdlib>

#include "board/movegen.hpp"
#include "relations/geometry.hpp"

namespace rookie::krk {

namespace {

bool diagonal(Move m) {
    return file_of(m.from()) != file_of(m.to()) && rank_of(m.from()) != rank_of(m.to());
}

// Diagonal moves of `all` if there are any, else the others.
MoveList diagonal_first(const MoveList& all) {
    MoveList diag, orth;
    for (Move m : all) (diagonal(m) ? diag : orth).push_back(m);
    return diag.empty() ? orth : diag;
}

// The room is small and the kings stand on one edge: a king move there risks stalemate or
// handing black the tempo it needs.
bool crowded(const Position& after) {
    return room(after) <= 3 && on_common_edge(after.white_king, after.black_king);
}

}  // namespace

bool safe_after(const Position& after) {
    return !rook_exposed(after) && count_moves(after) > 0;
}

MoveList mating_moves(const Position& p) {
    MoveList out;
    for (Move m : legal_moves(p))
        if (is_checkmate(make_move(p, m))) out.push_back(m);
    return out;
}

MoveList mate_in_two_moves(const Position& p) {
    MoveList out;
    for (Move m : legal_moves(p)) {
        const Position after = make_move(p, m);
        if (!safe_after(after)) continue;
        bool every_reply_mates = true;
        for (Move r : legal_moves(after)) {
            const Position next = make_move(after, r);
            if (!next.has_rook() || mating_moves(next).empty()) {
                every_reply_mates = false;
                break;
            }
        }
        if (every_reply_mates) out.push_back(m);
    }
    return out;
}

MoveList squeeze_moves(const Position& p, bool maximal) {
    MoveList candidates;
    int best = 16;
    const int before = room(p);
    for (Move m : legal_moves(p)) {
        if (m.from() != p.white_rook) continue;
        const Position after = make_move(p, m);
        const int r = room(after);
        if (r < before && safe_after(after) && rook_divides(after)) {
            candidates.push_back(m);
            best = std::min(best, r);
        }
    }
    if (!maximal) return candidates;
    MoveList out;
    for (Move m : candidates)
        if (room(make_move(p, m)) == best) out.push_back(m);
    return out;
}

MoveList approach_moves(const Position& p, bool prefer_diagonal) {
    MoveList all;
    const int before = manhattan(p.white_king, critical_square(p));
    for (Move m : legal_moves(p)) {
        if (m.from() != p.white_king) continue;
        const Position after = make_move(p, m);
        if (manhattan(after.white_king, critical_square(after)) >= before) continue;
        if (!safe_after(after) || !(rook_divides(after) || l_pattern(after))) continue;
        if (crowded(after)) continue;
        all.push_back(m);
    }
    return prefer_diagonal ? diagonal_first(all) : all;
}

MoveList keep_room_moves(const Position& p, bool prefer_diagonal) {
    MoveList all;
    const int apart = distance(p.white_king, p.white_rook);
    for (Move m : legal_moves(p)) {
        if (m.from() != p.white_king) continue;
        const Position after = make_move(p, m);
        if (!safe_after(after) || !rook_divides(after)) continue;
        if (distance(after.white_king, after.white_rook) > apart) continue;
        if (crowded(after)) continue;
        all.push_back(m);
    }
    return prefer_diagonal ? diagonal_first(all) : all;
}

MoveList rook_home_moves(const Position& p) {
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const int home_file = bx > wx ? wx + 1 : bx < wx ? wx - 1 : -1;
    const int home_rank = by > wy ? wy + 1 : by < wy ? wy - 1 : -1;
    MoveList out;
    for (Move m : legal_moves(p)) {
        if (m.from() != p.white_rook) continue;
        const bool home = file_of(m.to()) == home_file || rank_of(m.to()) == home_rank;
        if (home && safe_after(make_move(p, m))) out.push_back(m);
    }
    return out;
}

MoveList rook_safe_moves(const Position& p) {
    MoveList out;
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    for (Move m : legal_moves(p)) {
        if (m.from() != p.white_rook) continue;
        const int x = file_of(m.to()), y = rank_of(m.to());
        const bool new_edge = ((x == 0 || x == 7) && x != rx) || ((y == 0 || y == 7) && y != ry);
        if (new_edge && distance(m.to(), p.black_king) > 2 && count_moves(make_move(p, m)) > 0)
            out.push_back(m);
    }
    return out;
}

}  // namespace rookie::krk
