#include "ractions/ractions.hpp"

#include <cstdlib>
#include <vector>

#include "board/movegen.hpp"
#include "relations/advice.hpp"
#include "relations/geometry.hpp"
#include "rl/fingerprint.hpp"

namespace rookie::krk {

namespace {

using R = Relation;

// The legal moves of `p` for which pred(move, position after it) holds.
template <class P, class Pred>
MoveListOf<P> moves_where(const P& p, Pred pred) {
    MoveListOf<P> out;
    for (auto m : legal_moves(p))
        if (pred(m, make_move(p, m))) out.push_back(m);
    return out;
}

template <class P, class M>
bool king_move(const P& p, M m) {
    return m.from() == p.white_king;
}
template <class P, class M>
bool rook_move(const P& p, M m) {
    return m.from() == p.white_rook;
}
template <class P>
bool gives_check(const P& after) {
    return in_check(after);
}

// Black, to move, could take the rook: it stands next to the black king, undefended.
template <class P>
bool rook_takeable(const P& after) {
    return distance(after.black_king, after.white_rook) == 1 &&
           distance(after.white_king, after.white_rook) > 1;
}

// The moves of the proven steps (the first seven r-actions) the hand-made strategy would play:
// the fallback of the geometric r-actions below, so that they have a move wherever they apply.
template <class P>
MoveListOf<P> core_moves(const BasicAnalysis<P>& a) {
    for (const MoveListOf<P>* m : {&a.mates, &a.mate_in_two, &a.squeeze, &a.approach, &a.keep_room,
                                   &a.rook_home, &a.rook_safe})
        if (!m->empty()) return *m;
    return {};
}

template <class P>
MoveListOf<P> or_core(MoveListOf<P> own, const BasicAnalysis<P>& a) {
    return own.empty() ? core_moves(a) : own;
}

template <class P>
MoveListOf<P> mates(const P&, const BasicAnalysis<P>& a) {
    return a.mates;
}
template <class P>
MoveListOf<P> mate_in_2(const P&, const BasicAnalysis<P>& a) {
    return a.mate_in_two;
}
template <class P>
MoveListOf<P> squeeze(const P&, const BasicAnalysis<P>& a) {
    return a.squeeze;
}
template <class P>
MoveListOf<P> approach(const P&, const BasicAnalysis<P>& a) {
    return a.approach;
}
template <class P>
MoveListOf<P> keep_room(const P&, const BasicAnalysis<P>& a) {
    return a.keep_room;
}
template <class P>
MoveListOf<P> rook_home(const P&, const BasicAnalysis<P>& a) {
    return a.rook_home;
}
template <class P>
MoveListOf<P> rook_safe(const P&, const BasicAnalysis<P>& a) {
    return a.rook_safe;
}
template <class P>
MoveListOf<P> squeeze_any(const P&, const BasicAnalysis<P>& a) {
    return a.squeeze_any;
}
template <class P>
MoveListOf<P> approach_any(const P&, const BasicAnalysis<P>& a) {
    return a.approach_any;
}
template <class P>
MoveListOf<P> keep_room_any(const P&, const BasicAnalysis<P>& a) {
    return a.keep_room_any;
}

template <class P>
MoveListOf<P> rescue_guard(const P& p, const BasicAnalysis<P>& a) {
    return or_core<P>(moves_where(p,
                                  [&](auto m, const P& q) {
                                      return king_move(p, m) &&
                                             distance(q.white_king, q.white_rook) == 1 &&
                                             safe_after(q);
                                  }),
                      a);
}
template <class P>
MoveListOf<P> rescue_far(const P& p, const BasicAnalysis<P>&) {
    return moves_where(p, [&](auto m, const P& q) {
        return rook_move(p, m) && distance(q.black_king, q.white_rook) >= far_distance(p) &&
               has_legal_move(q);
    });
}
template <class P>
MoveListOf<P> take_opposition(const P& p, const BasicAnalysis<P>& a) {
    return or_core<P>(moves_where(p,
                                  [&](auto m, const P& q) {
                                      return king_move(p, m) && kings_in_opposition(q) &&
                                             safe_after(q);
                                  }),
                      a);
}
template <class P>
MoveListOf<P> king_to_cs(const P& p, const BasicAnalysis<P>&) {
    const int before = manhattan(p.white_king, critical_square(p));
    return moves_where(p, [&](auto m, const P& q) {
        return king_move(p, m) && manhattan(q.white_king, critical_square(q)) < before &&
               safe_after(q);
    });
}
template <class P>
MoveListOf<P> approach_bk(const P& p, const BasicAnalysis<P>& a) {
    const int before = distance(p.white_king, p.black_king);
    return or_core<P>(moves_where(p,
                                  [&](auto m, const P& q) {
                                      return king_move(p, m) &&
                                             distance(q.white_king, q.black_king) < before &&
                                             safe_after(q);
                                  }),
                      a);
}
template <class P>
MoveListOf<P> make_l_pattern(const P& p, const BasicAnalysis<P>& a) {
    return or_core<P>(
        moves_where(p, [&](auto, const P& q) { return l_pattern(q) && safe_after(q); }), a);
}
template <class P>
MoveListOf<P> rook_far_side(const P& p, const BasicAnalysis<P>& a) {
    return or_core<P>(moves_where(p,
                                  [&](auto m, const P& q) {
                                      const bool along = file_of(m.from()) == file_of(m.to()) ||
                                                         rank_of(m.from()) == rank_of(m.to());
                                      return rook_move(p, m) && along &&
                                             distance(q.black_king, q.white_rook) >=
                                                 far_distance(p) &&
                                             rook_divides(q) && safe_after(q);
                                  }),
                      a);
}
template <class P>
MoveListOf<P> safe_king_move(const P& p, const BasicAnalysis<P>&) {
    return moves_where(p, [&](auto m, const P& q) { return king_move(p, m) && safe_after(q); });
}
template <class P>
MoveListOf<P> opposition_check(const P& p, const BasicAnalysis<P>& a) {
    return or_core<P>(moves_where(p,
                                  [&](auto m, const P& q) {
                                      return rook_move(p, m) && gives_check(q) &&
                                             kings_in_opposition(q) && safe_after(q);
                                  }),
                      a);
}
template <class P>
MoveListOf<P> shuffle_king(const P& p, const BasicAnalysis<P>&) {
    return moves_where(
        p, [&](auto m, const P& q) { return king_move(p, m) && rook_divides(q) && safe_after(q); });
}
template <class P>
MoveListOf<P> rook_home_any(const P& p, const BasicAnalysis<P>&) {
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    return moves_where(p, [&](auto m, const P& q) {
        const bool next_line =
            std::abs(file_of(m.to()) - wx) == 1 || std::abs(rank_of(m.to()) - wy) == 1;
        return rook_move(p, m) && next_line && safe_after(q);
    });
}
template <class P>
MoveListOf<P> safe_rook_move(const P& p, const BasicAnalysis<P>&) {
    return moves_where(p, [&](auto m, const P& q) { return rook_move(p, m) && safe_after(q); });
}
template <class P>
MoveListOf<P> rook_retreat(const P& p, const BasicAnalysis<P>&) {
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    return moves_where(p, [&](auto m, const P& q) {
        const int x = file_of(m.to()), y = rank_of(m.to());
        const int last = last_line(p);
        const bool new_edge =
            ((x == 0 || x == last) && x != rx) || ((y == 0 || y == last) && y != ry);
        return rook_move(p, m) && new_edge && !rook_takeable(q) && has_legal_move(q);
    });
}
// The rook checks and the black king cannot take it (mates included).
template <class P>
MoveListOf<P> safe_check(const P& p, const BasicAnalysis<P>&) {
    return moves_where(p, [&](auto m, const P& q) {
        return rook_move(p, m) && gives_check(q) && !rook_takeable(q);
    });
}
template <class P>
MoveListOf<P> safe_move(const P& p, const BasicAnalysis<P>&) {
    return moves_where(p, [&](auto, const P& q) { return safe_after(q); });
}
template <class P>
MoveListOf<P> cut_off(const P& p, const BasicAnalysis<P>&) {
    return moves_where(
        p, [&](auto m, const P& q) { return rook_move(p, m) && rook_divides(q) && safe_after(q); });
}
template <class P>
MoveListOf<P> any_move(const P& p, const BasicAnalysis<P>&) {
    return legal_moves(p);
}

}  // namespace

const std::array<RActionInfo, RActionCount>& raction_table() {
    static const std::array<RActionInfo, RActionCount> table = {{
        // Janičić's proven strategy, in its order: the hand-made strategy mates from every start
        // against any defence with these seven alone.
        {"mate", "checkmate now", "moves that checkmate", bit(R::CanMate), 0, mates<Position>,
         mates<sized::Position>},
        {"mate_in_2", "force mate next move",
         "moves after which the rook is safe, black is not stalemated and every reply allows mate",
         bit(R::CanMateIn2), 0, mate_in_2<Position>, mate_in_2<sized::Position>},
        {"squeeze", "shrink the black king's box as much as possible",
         "rook moves: room shrinks to its smallest reachable value, rook not exposed and dividing, "
         "no stalemate",
         bit(R::CanSqueeze), 0, squeeze<Position>, squeeze<sized::Position>},
        {"approach", "bring the king towards the critical square, diagonally when possible",
         "king moves: md(WK, cs) shrinks, rook not exposed, dividing or L pattern, no stalemate, "
         "not crowding a room <= 3 on a shared edge; the diagonal ones if any",
         bit(R::CanApproach), 0, approach<Position>, approach<sized::Position>},
        {"keep_room", "wait with the king, keeping every achievement, diagonally when possible",
         "king moves: rook not exposed and dividing, d(WK, WR) does not grow, no stalemate, not "
         "crowding a room <= 3 on a shared edge; the diagonal ones if any",
         bit(R::CanKeepRoom), 0, keep_room<Position>, keep_room<sized::Position>},
        {"rook_home", "bring the rook next to the white king on the black king's side",
         "rook moves to file wx +- 1 or rank wy +- 1 towards the black king, rook not exposed, no "
         "stalemate",
         bit(R::CanRookHome), 0, rook_home<Position>, rook_home<sized::Position>},
        {"rook_safe", "retreat the rook to a new edge line far from the black king",
         "rook moves to an edge file or rank it is not on with d(BK, WR') >= F, no stalemate",
         bit(R::CanRookSafe), 0, rook_safe<Position>, rook_safe<sized::Position>},
        // Alternatives for the learner. Each one's moves include those of the advice its
        // precondition guarantees, so it always has a move where it applies.
        {"squeeze_any", "shrink the box by any safe amount",
         "rook moves: room shrinks, rook not exposed and dividing, no stalemate",
         bit(R::CanSqueeze), 0, squeeze_any<Position>, squeeze_any<sized::Position>},
        {"approach_any", "approach the critical square, diagonally or not",
         "the approach moves without the diagonal preference", bit(R::CanApproach), 0,
         approach_any<Position>, approach_any<sized::Position>},
        {"keep_room_any", "wait with the king, diagonally or not",
         "the keep_room moves without the diagonal preference", bit(R::CanKeepRoom), 0,
         keep_room_any<Position>, keep_room_any<sized::Position>},
        {"cut_off", "put or keep the rook between the kings",
         "rook moves after which the rook divides the kings, rook not exposed, no stalemate",
         bit(R::CanSqueeze), 0, cut_off<Position>, cut_off<sized::Position>},
        {"king_to_cs", "step towards the critical square, even without division",
         "king moves: md(WK, cs) shrinks, rook not exposed, no stalemate", bit(R::CanApproach), 0,
         king_to_cs<Position>, king_to_cs<sized::Position>},
        {"shuffle_king", "any king move that keeps the rook dividing",
         "king moves after which the rook divides, rook not exposed, no stalemate",
         bit(R::CanKeepRoom), 0, shuffle_king<Position>, shuffle_king<sized::Position>},
        {"safe_king_move", "any king move that keeps the rook and avoids stalemate",
         "king moves: rook not exposed, no stalemate", bit(R::CanKeepRoom), 0,
         safe_king_move<Position>, safe_king_move<sized::Position>},
        {"rook_beside_king", "put the rook on a line next to the white king",
         "rook moves to file wx +- 1 or rank wy +- 1, rook not exposed, no stalemate",
         bit(R::CanRookHome), 0, rook_home_any<Position>, rook_home_any<sized::Position>},
        {"safe_rook_move", "any rook move that keeps the rook and avoids stalemate",
         "rook moves: rook not exposed, no stalemate", bit(R::CanRookHome), 0,
         safe_rook_move<Position>, safe_rook_move<sized::Position>},
        {"rook_retreat", "move the rook to a new edge line",
         "rook moves to an edge file or rank it is not on, not where it can be taken, no stalemate",
         bit(R::CanRookSafe), 0, rook_retreat<Position>, rook_retreat<sized::Position>},
        {"safe_check", "check with the rook where it cannot be taken",
         "rook moves that check, the rook not next to the black king unless defended",
         bit(R::CanMate), 0, safe_check<Position>, safe_check<sized::Position>},
        {"safe_move", "any move that keeps the rook and avoids stalemate",
         "moves after which the rook is not exposed and black is not stalemated",
         bit(R::CanMateIn2), 0, safe_move<Position>, safe_move<sized::Position>},
        // Rescues and king play, applicable by geometry alone; where their own moves are missing
        // they play the proven steps' move, so that each has a move wherever it applies.
        {"rescue_far", "run the attacked rook far away",
         "rook moves to d(BK, WR') >= F, no stalemate", bit(R::RookEnPrise), 0,
         rescue_far<Position>, rescue_far<sized::Position>},
        {"rescue_guard", "defend the attacked rook with the king",
         "king moves after which d(WK, WR) = 1, rook not exposed, no stalemate; if none, the "
         "hand-made strategy's moves",
         bit(R::RookEnPrise), 0, rescue_guard<Position>, rescue_guard<sized::Position>},
        {"rook_far_side", "slide the attacked-but-defended rook away along its line",
         "rook moves along its line to d(BK, WR') >= F, still dividing, rook not exposed, no "
         "stalemate; if none, the hand-made strategy's moves",
         bit(R::RookAttacked) | bit(R::RookDefended), 0, rook_far_side<Position>,
         rook_far_side<sized::Position>},
        {"opposition_check", "check along the line of the opposition",
         "rook checks after which the kings are in opposition, rook not exposed, no stalemate; if "
         "none, "
         "the hand-made strategy's moves",
         bit(R::KingsOpposition), 0, opposition_check<Position>, opposition_check<sized::Position>},
        {"take_opposition", "put the kings in opposition",
         "king moves after which the kings are in opposition, rook not exposed, no stalemate; if "
         "none, "
         "the hand-made strategy's moves",
         bit(R::KingsClose), bit(R::KingsOpposition), take_opposition<Position>,
         take_opposition<sized::Position>},
        {"approach_bk", "step towards the black king",
         "king moves: d(WK, BK) shrinks, rook not exposed, no stalemate; if none, the hand-made "
         "strategy's moves",
         0, bit(R::KingsClose), approach_bk<Position>, approach_bk<sized::Position>},
        {"make_l_pattern", "set up the L pattern before the mating check",
         "moves after which l_pattern holds, rook not exposed, no stalemate; if none, the "
         "hand-made "
         "strategy's moves",
         bit(R::RoomLe6), bit(R::LPattern), make_l_pattern<Position>,
         make_l_pattern<sized::Position>},
        {"any_move", "any legal move (keeps every primitive move reachable)", "every legal move", 0,
         0, any_move<Position>, any_move<sized::Position>},
    }};
    return table;
}

std::string describe_precondition(const RActionInfo& r) {
    std::string out;
    for (const auto& rel : relation_table()) {
        if (r.required & bit(rel.relation))
            out += (out.empty() ? "" : ", ") + std::string(rel.name);
        if (r.excludes & bit(rel.relation))
            out += (out.empty() ? "not " : ", not ") + std::string(rel.name);
    }
    return out.empty() ? "always" : out;
}

std::string rspace_names() {
    return learn::rspace_names(relation_table(), raction_table());
}

std::string rspace_hash() {
    // Every defining text in table order: each relation's name and definition, then each
    // r-action's name, moves and precondition bits ("required/excludes" in decimal).
    std::vector<std::string> preconditions;
    for (const auto& a : raction_table())
        preconditions.push_back(std::to_string(a.required) + "/" + std::to_string(a.excludes));
    std::vector<std::string_view> texts;
    for (const auto& r : relation_table()) texts.insert(texts.end(), {r.name, r.definition});
    for (std::size_t k = 0; k < raction_table().size(); ++k) {
        const auto& a = raction_table()[k];
        texts.insert(texts.end(), {a.name, a.moves, preconditions[k]});
    }
    return learn::fingerprint(texts);
}

template <class P>
int manual_choice(const P& p, const BasicAnalysis<P>& a, RState s) {
    const auto& table = raction_table();
    for (int k = 0; k < RActionCount; ++k) {
        const auto& r = table[static_cast<std::size_t>(k)];
        if (applicable(r, s) && !r.moves_of(p, a).empty()) return k;
    }
    return RActionCount - 1;  // any_move has a move in every position white can move in
}

template int manual_choice(const Position&, const Analysis&, RState);
template int manual_choice(const sized::Position&, const SizedAnalysis&, RState);

const std::vector<std::string>& equivalent_rspace_hashes() {
    // The texts of rookie before the relations were written for any n ("bx in {0, 7}", "15 on
    // the rook's line", "d(BK, WR) >= 3"): the same r-space, since on 8x8 L = 7, 2n - 1 = 15
    // and F = 3.
    static const std::vector<std::string> hashes = {"ebf6b1904fb2dbd1"};
    return hashes;
}

}  // namespace rookie::krk
