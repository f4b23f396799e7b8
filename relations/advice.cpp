#include "relations/advice.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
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

// A position in which white might mate: the black king on the edge. Off the edge it has eight
// squares round it. A checking rook covers the two on its line; from farther away nothing else
// round the king, and the white king (at least two squares off) covers at most three of the
// other six. From next to the king the rook covers two more on its file, but then it must be
// defended, and the white king beside it covers no other square round the black king.
template <class P>
bool mate_possible(const P& p) {
    const int last = last_line(p);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    return bx == 0 || bx == last || by == 0 || by == last;
}

// Some legal move of p checkmates (mating_moves(p) is not empty), found without listing every
// move. A mate gives check and only the rook checks, so a mating move is a rook move to the
// black king's file or rank, onto (rx, by) or (bx, ry), or a king move that uncovers the rook
// (the white king stood between the rook and the black king on their line).
template <class P>
bool has_mating_move(const P& p) {
    if (!mate_possible(p)) return false;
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

// White's legal moves in a position and the positions they lead to, with the post-conditions
// the kinds of advice share, each judged once on first use: analyse asks them all of the same
// position, and most moves are judged by several kinds.
template <class P>
class Successors {
  public:
    explicit Successors(const P& p) : p_(p), moves_(legal_moves(p)) {
        for (std::size_t i = 0; i < moves_.size(); ++i) after_[i] = make_move(p, moves_[i]);
    }
    [[nodiscard]] const P& position() const { return p_; }
    [[nodiscard]] std::size_t size() const { return moves_.size(); }
    [[nodiscard]] auto move(std::size_t i) const { return moves_[i]; }
    [[nodiscard]] const P& after(std::size_t i) const { return after_[i]; }
    [[nodiscard]] bool king_move(std::size_t i) const { return moves_[i].from() == p_.white_king; }
    /// safe_after(after(i)).
    [[nodiscard]] bool safe(std::size_t i) const {
        return judged(safe_[i], [&] { return !rook_exposed(after_[i]) && replies(i); });
    }
    /// Black has a legal move after move i.
    [[nodiscard]] bool replies(std::size_t i) const {
        return judged(replies_[i], [&] { return has_legal_move(after_[i]); });
    }

  private:
    static constexpr std::size_t Capacity = MoveListOf<P>::Capacity;
    enum : std::uint8_t { Unknown, No, Yes };
    template <class Judge>
    static bool judged(std::uint8_t& cache, Judge judge) {
        if (cache == Unknown) cache = judge() ? Yes : No;
        return cache == Yes;
    }

    const P& p_;
    MoveListOf<P> moves_;
    std::array<P, Capacity> after_{};
    mutable std::array<std::uint8_t, Capacity> safe_{}, replies_{};
};

// The moves i of s for which keep(i) holds.
template <class P, class Keep>
MoveListOf<P> moves_where(const Successors<P>& s, Keep keep) {
    MoveListOf<P> out;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (keep(i)) out.push_back(s.move(i));
    return out;
}

template <class P>
MoveListOf<P> mating_moves(const Successors<P>& s) {
    if (!mate_possible(s.position())) return {};
    return moves_where(s, [&](std::size_t i) { return is_checkmate(s.after(i)); });
}

template <class P>
MoveListOf<P> mate_in_two_moves(const Successors<P>& s) {
    // Every black reply must allow a mate, so end on the edge: the king must stand next to it.
    const P& p = s.position();
    const int near = last_line(p) - 1;
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    if (bx > 1 && bx < near && by > 1 && by < near) return {};
    return moves_where(s, [&](std::size_t i) {
        if (!s.safe(i)) return false;
        for (auto r : legal_moves(s.after(i))) {
            const P next = make_move(s.after(i), r);
            if (!next.has_rook() || !has_mating_move(next)) return false;
        }
        return true;
    });
}

template <class P>
MoveListOf<P> squeeze_moves(const Successors<P>& s) {
    const int before = room(s.position());
    return moves_where(s, [&](std::size_t i) {
        return !s.king_move(i) && room(s.after(i)) < before && s.safe(i) &&
               rook_divides(s.after(i));
    });
}

template <class P>
MoveListOf<P> approach_moves(const Successors<P>& s) {
    const P& p = s.position();
    const int before = manhattan(p.white_king, critical_square(p));
    return moves_where(s, [&](std::size_t i) {
        const P& after = s.after(i);
        return s.king_move(i) && manhattan(after.white_king, critical_square(after)) < before &&
               s.safe(i) && (rook_divides(after) || l_pattern(after)) && !crowded(after);
    });
}

template <class P>
MoveListOf<P> keep_room_moves(const Successors<P>& s) {
    const P& p = s.position();
    const int apart = distance(p.white_king, p.white_rook);
    return moves_where(s, [&](std::size_t i) {
        const P& after = s.after(i);
        return s.king_move(i) && s.safe(i) && rook_divides(after) &&
               distance(after.white_king, after.white_rook) <= apart && !crowded(after);
    });
}

template <class P>
MoveListOf<P> rook_home_moves(const Successors<P>& s) {
    const P& p = s.position();
    const int wx = file_of(p.white_king), wy = rank_of(p.white_king);
    const int bx = file_of(p.black_king), by = rank_of(p.black_king);
    const int home_file = bx > wx ? wx + 1 : bx < wx ? wx - 1 : -1;
    const int home_rank = by > wy ? wy + 1 : by < wy ? wy - 1 : -1;
    return moves_where(s, [&](std::size_t i) {
        const auto to = s.move(i).to();
        const bool home = file_of(to) == home_file || rank_of(to) == home_rank;
        return !s.king_move(i) && home && s.safe(i);
    });
}

template <class P>
MoveListOf<P> rook_safe_moves(const Successors<P>& s) {
    const P& p = s.position();
    const int rx = file_of(p.white_rook), ry = rank_of(p.white_rook);
    const int last = last_line(p);
    return moves_where(s, [&](std::size_t i) {
        const auto to = s.move(i).to();
        const int x = file_of(to), y = rank_of(to);
        const bool new_edge =
            ((x == 0 || x == last) && x != rx) || ((y == 0 || y == last) && y != ry);
        return !s.king_move(i) && new_edge && distance(to, p.black_king) >= far_distance(p) &&
               s.replies(i);
    });
}

}  // namespace

template <class P>
bool safe_after(const P& after) {
    return !rook_exposed(after) && has_legal_move(after);
}

template <class P>
MoveListOf<P> mating_moves(const P& p) {
    return mating_moves(Successors<P>(p));
}

template <class P>
MoveListOf<P> mate_in_two_moves(const P& p) {
    return mate_in_two_moves(Successors<P>(p));
}

template <class P>
MoveListOf<P> squeeze_moves(const P& p, bool maximal) {
    const MoveListOf<P> all = squeeze_moves(Successors<P>(p));
    return maximal ? maximal_squeeze(p, all) : all;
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
    const MoveListOf<P> all = approach_moves(Successors<P>(p));
    return prefer_diagonal ? diagonal_first(all) : all;
}

template <class P>
MoveListOf<P> keep_room_moves(const P& p, bool prefer_diagonal) {
    const MoveListOf<P> all = keep_room_moves(Successors<P>(p));
    return prefer_diagonal ? diagonal_first(all) : all;
}

template <class P>
MoveListOf<P> rook_home_moves(const P& p) {
    return rook_home_moves(Successors<P>(p));
}

template <class P>
MoveListOf<P> rook_safe_moves(const P& p) {
    return rook_safe_moves(Successors<P>(p));
}

template <class P>
BasicAnalysis<P> analyse(const P& p) {
    const Successors<P> s(p);  // shared by every kind of advice
    BasicAnalysis<P> a;
    a.mates = mating_moves(s);
    a.mate_in_two = mate_in_two_moves(s);
    // The maximal and diagonal-first lists are filters of the others.
    a.squeeze_any = squeeze_moves(s);
    a.squeeze = maximal_squeeze(p, a.squeeze_any);
    a.approach_any = approach_moves(s);
    a.approach = diagonal_first(a.approach_any);
    a.keep_room_any = keep_room_moves(s);
    a.keep_room = diagonal_first(a.keep_room_any);
    a.rook_home = rook_home_moves(s);
    a.rook_safe = rook_safe_moves(s);
    return a;
}

// The two boards' instantiations.
template Analysis analyse(const Position&);
template bool safe_after(const Position&);
template MoveListOf<Position> mating_moves(const Position&);
template MoveListOf<Position> mate_in_two_moves(const Position&);
template MoveListOf<Position> squeeze_moves(const Position&, bool);
template MoveListOf<Position> maximal_squeeze(const Position&, const MoveListOf<Position>&);
template MoveListOf<Position> approach_moves(const Position&, bool);
template MoveListOf<Position> keep_room_moves(const Position&, bool);
template MoveListOf<Position> rook_home_moves(const Position&);
template MoveListOf<Position> rook_safe_moves(const Position&);
template SizedAnalysis analyse(const sized::Position&);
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
