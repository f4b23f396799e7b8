#include "relations/relations.hpp"

#include <cstdlib>

#include "relations/advice.hpp"
#include "relations/geometry.hpp"

namespace rookie::krk {

const std::array<RelationInfo, RelationCount>& relation_table() {
    using R = Relation;
    static const std::array<RelationInfo, RelationCount> table = {{
        {R::BkOnEdge, "bk_on_edge", "the black king is on the edge of the board",
         "bx in {0, L} or by in {0, L}"},
        {R::BkInCorner, "bk_in_corner", "the black king is in a corner",
         "bx in {0, L} and by in {0, L}"},
        {R::WkOnEdge, "wk_on_edge", "the white king is on the edge of the board",
         "wx in {0, L} or wy in {0, L}"},
        {R::KingsSameEdge, "kings_same_edge", "both kings stand on one edge line",
         "wx = bx in {0, L} or wy = by in {0, L}"},
        {R::KingsOpposition, "kings_opposition", "the kings are in opposition",
         "(wx = bx or wy = by) and d(WK, BK) = 2"},
        {R::KingsKnight, "kings_knight", "the kings are a knight's move apart",
         "{|wx - bx|, |wy - by|} = {1, 2}"},
        {R::KingsClose, "kings_close", "the kings are close", "d(WK, BK) <= 3"},
        {R::RookAttacked, "rook_attacked", "the black king attacks the rook", "d(BK, WR) = 1"},
        {R::RookDefended, "rook_defended", "the white king defends the rook", "d(WK, WR) = 1"},
        {R::RookEnPrise, "rook_en_prise", "the rook is attacked and not defended",
         "d(BK, WR) = 1 and d(WK, WR) > 1"},
        {R::RookExposed, "rook_exposed", "the black king is nearer the rook than white's (Bratko)",
         "d(WK, WR) > d(BK, WR) + 1"},
        {R::RookFar, "rook_far", "the rook is far from the black king",
         "d(BK, WR) >= F, F = min(3, n / 2)"},
        {R::RookDivides, "rook_divides", "the rook's file or rank lies between the kings",
         "min(wx, bx) < rx < max(wx, bx) or min(wy, by) < ry < max(wy, by)"},
        {R::BkEdgeConfined, "bk_edge_confined",
         "the black king is held on an edge line by the rook on the next line",
         "for some edge: BK on it, WR on the adjacent parallel line, WK not on the edge side"},
        {R::LPattern, "l_pattern",
         "kings in opposition with the rook beside the white king (Janičić)",
         "(wy = by, |wx - bx| = 2, rx = wx, |ry - wy| = 1) or files and ranks swapped"},
        {R::RoomLe3, "room_le_3", "the black king's box is tiny",
         "room <= 3, room = (rx if bx < rx else L - rx) + (ry if by < ry else L - ry), 2n - 1 on "
         "the rook's line"},
        {R::RoomLe6, "room_le_6", "the black king's box is small", "room <= 6"},
        {R::WkNearCs, "wk_near_cs", "the white king is at or next to the critical square",
         "md(WK, cs) <= 1, cs = the square next to WR diagonally on the black king's side"},
        {R::BkCramped, "bk_cramped", "the black king has at most two moves",
         "black's legal king moves in this placement <= 2"},
        {R::CanMate, "can_mate", "white can mate in one", "some legal move checkmates"},
        {R::CanMateIn2, "can_mate_in_2", "white can force mate in two",
         "some move keeps the rook safe, does not stalemate, and every reply allows a mate"},
        {R::CanSqueeze, "can_squeeze", "a safe rook move shrinks the room",
         "some rook move: room(P') < room(P), not rook_exposed(P'), rook_divides(P'), no "
         "stalemate"},
        {R::CanApproach, "can_approach", "the white king can approach the critical square",
         "some king move: md(WK', cs(P')) < md(WK, cs(P)), not rook_exposed(P'), rook_divides(P') "
         "or l_pattern(P'), no stalemate, not (room(P') <= 3 and kings on one edge)"},
        {R::CanKeepRoom, "can_keeproom", "a waiting king move keeps everything",
         "some king move: not rook_exposed(P'), rook_divides(P'), d(WK', WR) <= d(WK, WR), no "
         "stalemate, not (room(P') <= 3 and kings on one edge)"},
        {R::CanRookHome, "can_rook_home", "the rook can go next to the white king, on black's side",
         "some safe rook move to file wx +- 1 or rank wy +- 1 towards the black king"},
        {R::CanRookSafe, "can_rook_safe", "the rook can retreat to a new edge line",
         "some rook move to an edge file or rank it is not on, d(BK, WR') >= F, no stalemate"},
    }};
    return table;
}

template <class P>
RState rstate(const P& p, const BasicAnalysis<P>& a) {
    const auto wk = p.white_king, wr = p.white_rook, bk = p.black_king;
    const int dx = std::abs(file_of(wk) - file_of(bk)), dy = std::abs(rank_of(wk) - rank_of(bk));
    const int r = room(p);
    RState s = 0;
    auto set = [&](Relation rel, bool v) {
        if (v) s |= bit(rel);
    };
    const int last = last_line(p);
    set(Relation::BkOnEdge, on_edge(p, bk));
    set(Relation::BkInCorner,
        (file_of(bk) == 0 || file_of(bk) == last) && (rank_of(bk) == 0 || rank_of(bk) == last));
    set(Relation::WkOnEdge, on_edge(p, wk));
    set(Relation::KingsSameEdge, on_common_edge(p, wk, bk));
    set(Relation::KingsOpposition, kings_in_opposition(p));
    set(Relation::KingsKnight, (dx == 1 && dy == 2) || (dx == 2 && dy == 1));
    set(Relation::KingsClose, distance(wk, bk) <= 3);
    set(Relation::RookAttacked, distance(bk, wr) == 1);
    set(Relation::RookDefended, distance(wk, wr) == 1);
    set(Relation::RookEnPrise, distance(bk, wr) == 1 && distance(wk, wr) > 1);
    set(Relation::RookExposed, rook_exposed(p));
    set(Relation::RookFar, distance(bk, wr) >= far_distance(p));
    set(Relation::RookDivides, rook_divides(p));
    set(Relation::BkEdgeConfined, bk_edge_confined(p));
    set(Relation::LPattern, l_pattern(p));
    set(Relation::RoomLe3, r <= 3);
    set(Relation::RoomLe6, r <= 6);
    set(Relation::WkNearCs, manhattan(wk, critical_square(p)) <= 1);
    set(Relation::BkCramped, black_mobility(p) <= 2);
    set(Relation::CanMate, !a.mates.empty());
    set(Relation::CanMateIn2, !a.mate_in_two.empty());
    set(Relation::CanSqueeze, !a.squeeze.empty());
    set(Relation::CanApproach, !a.approach.empty());
    set(Relation::CanKeepRoom, !a.keep_room.empty());
    set(Relation::CanRookHome, !a.rook_home.empty());
    set(Relation::CanRookSafe, !a.rook_safe.empty());
    return s;
}

template RState rstate(const Position&, const Analysis&);
template RState rstate(const sized::Position&, const SizedAnalysis&);

std::string describe_rstate(RState s) {
    std::string out;
    for (const auto& r : relation_table())
        if (holds(s, r.relation)) {
            if (!out.empty()) out += ' ';
            out += r.name;
        }
    return out.empty() ? "(none)" : out;
}

}  // namespace rookie::krk
