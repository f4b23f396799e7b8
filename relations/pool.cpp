#include "relations/pool.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

#include "relations/geometry.hpp"

namespace rookie::krk {

namespace {

constexpr std::array<std::pair<Piece, Piece>, 3> Pairs = {{{Piece::WhiteKing, Piece::BlackKing},
                                                           {Piece::WhiteKing, Piece::WhiteRook},
                                                           {Piece::WhiteRook, Piece::BlackKing}}};
constexpr std::array<Piece, 3> Pieces = {Piece::WhiteKing, Piece::WhiteRook, Piece::BlackKing};

std::string_view short_name(Piece x) {
    switch (x) {
        case Piece::WhiteKing:
            return "wk";
        case Piece::WhiteRook:
            return "wr";
        case Piece::BlackKing:
            return "bk";
    }
    return "";
}

std::string_view long_name(Piece x) {
    switch (x) {
        case Piece::WhiteKing:
            return "the white king";
        case Piece::WhiteRook:
            return "the rook";
        case Piece::BlackKing:
            return "the black king";
    }
    return "";
}

struct Square2 {
    int x = 0, y = 0;
};

template <class P>
Square2 where(const P& p, Piece x) {
    const auto s = x == Piece::WhiteKing   ? p.white_king
                   : x == Piece::WhiteRook ? p.white_rook
                                           : p.black_king;
    return {file_of(s), rank_of(s)};
}

int chebyshev(Square2 a, Square2 b) {
    return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y));
}

template <class P>
bool evaluate(const PoolPredicate& c, const P& p) {
    const int last = last_line(p), n = board_size(p);
    const Square2 a = where(p, c.a), b = where(p, c.b);
    const Square2 wk = where(p, Piece::WhiteKing), wr = where(p, Piece::WhiteRook),
                  bk = where(p, Piece::BlackKing);
    const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
    const auto edge = [&](Square2 s) { return std::min({s.x, s.y, last - s.x, last - s.y}); };
    const auto corner = [&](Square2 s) {
        return std::max(std::min(s.x, last - s.x), std::min(s.y, last - s.y));
    };
    const bool unconfined = wr.x == bk.x || wr.y == bk.y;
    const int width = detail::side_extent(wr.x, bk.x, last);
    const int height = detail::side_extent(wr.y, bk.y, last);
    switch (c.kind) {
        case PoolKind::Distance:
            return std::max(dx, dy) <= c.t;
        case PoolKind::Manhattan:
            return dx + dy <= c.t;
        case PoolKind::SameLine:
            return dx == 0 || dy == 0;
        case PoolKind::SameDiagonal:
            return dx == dy;
        case PoolKind::EdgeWithin:
            return edge(a) <= c.t;
        case PoolKind::CornerWithin:
            return corner(a) <= c.t;
        case PoolKind::BoxArea:
            return (unconfined ? n * n : width * height) <= c.t;
        case PoolKind::BoxSide:
            return !unconfined && std::min(width, height) <= c.t;
        case PoolKind::Opposition:
            return (wk.x == bk.x && std::abs(wk.y - bk.y) == 2) ||
                   (wk.y == bk.y && std::abs(wk.x - bk.x) == 2);
        case PoolKind::DiagonalOpposition:
            return std::abs(wk.x - bk.x) == 2 && std::abs(wk.y - bk.y) == 2;
        case PoolKind::WkInBox:
            return !unconfined && (wk.x - wr.x) * (bk.x - wr.x) > 0 &&
                   (wk.y - wr.y) * (bk.y - wr.y) > 0;
        case PoolKind::WkNearerRook:
            return chebyshev(wk, wr) < chebyshev(bk, wr);
    }
    return false;
}

std::vector<PoolPredicate> generate() {
    std::vector<PoolPredicate> out;
    for (const auto& [a, b] : Pairs)  // the kings are never adjacent: 2..5 for them
        for (int t = 1; t <= 4; ++t)
            out.push_back({PoolKind::Distance, a, b,
                           a == Piece::WhiteKing && b == Piece::BlackKing ? t + 1 : t});
    for (const auto& [a, b] : Pairs)
        for (int t : {2, 3, 4, 6}) out.push_back({PoolKind::Manhattan, a, b, t});
    for (const auto& [a, b] : Pairs) out.push_back({PoolKind::SameLine, a, b, 0});
    for (const auto& [a, b] : Pairs) out.push_back({PoolKind::SameDiagonal, a, b, 0});
    for (Piece x : Pieces)
        for (int t = 0; t <= 2; ++t) out.push_back({PoolKind::EdgeWithin, x, x, t});
    for (Piece x : Pieces)
        for (int t = 0; t <= 2; ++t) out.push_back({PoolKind::CornerWithin, x, x, t});
    for (int t : {2, 4, 6, 9, 12, 16, 20, 25, 36}) out.push_back({PoolKind::BoxArea, {}, {}, t});
    for (int t = 1; t <= 3; ++t) out.push_back({PoolKind::BoxSide, {}, {}, t});
    for (PoolKind k : {PoolKind::Opposition, PoolKind::DiagonalOpposition, PoolKind::WkInBox,
                       PoolKind::WkNearerRook})
        out.push_back({k, {}, {}, 0});
    return out;
}

}  // namespace

std::string PoolPredicate::name() const {
    const std::string x(short_name(a)), y(short_name(b)), ts = std::to_string(t);
    switch (kind) {
        case PoolKind::Distance:
            return "d_" + x + "_" + y + "_le_" + ts;
        case PoolKind::Manhattan:
            return "m_" + x + "_" + y + "_le_" + ts;
        case PoolKind::SameLine:
            return "line_" + x + "_" + y;
        case PoolKind::SameDiagonal:
            return "diag_" + x + "_" + y;
        case PoolKind::EdgeWithin:
            return "edge_" + x + "_le_" + ts;
        case PoolKind::CornerWithin:
            return "corner_" + x + "_le_" + ts;
        case PoolKind::BoxArea:
            return "box_le_" + ts;
        case PoolKind::BoxSide:
            return "box_side_le_" + ts;
        case PoolKind::Opposition:
            return "opposition";
        case PoolKind::DiagonalOpposition:
            return "diag_opposition";
        case PoolKind::WkInBox:
            return "wk_in_box";
        case PoolKind::WkNearerRook:
            return "wk_nearer_rook";
    }
    return "";
}

std::string PoolPredicate::meaning() const {
    const std::string x(long_name(a)), y(long_name(b)), ts = std::to_string(t);
    switch (kind) {
        case PoolKind::Distance:
            return x + " and " + y + " are at most " + ts + " king's moves apart";
        case PoolKind::Manhattan:
            return x + " and " + y + " are at most " + ts + " files and ranks apart in all";
        case PoolKind::SameLine:
            return x + " and " + y + " share a file or rank";
        case PoolKind::SameDiagonal:
            return x + " and " + y + " share a diagonal";
        case PoolKind::EdgeWithin:
            return x + " is at most " + ts + " lines from an edge";
        case PoolKind::CornerWithin:
            return x + " is at most " + ts + " king's moves from a corner";
        case PoolKind::BoxArea:
            return "the black king's box has at most " + ts + " squares";
        case PoolKind::BoxSide:
            return "the black king's box is at most " + ts + " lines wide one way";
        case PoolKind::Opposition:
            return "the kings stand on a file or rank, two apart";
        case PoolKind::DiagonalOpposition:
            return "the kings stand on a diagonal, two apart";
        case PoolKind::WkInBox:
            return "the white king stands in the black king's box";
        case PoolKind::WkNearerRook:
            return "the white king is nearer the rook than the black king is";
    }
    return "";
}

const std::vector<PoolPredicate>& predicate_pool() {
    static const std::vector<PoolPredicate> pool = generate();
    return pool;
}

bool holds(const PoolPredicate& c, const Position& p) {
    return evaluate(c, p);
}

bool holds(const PoolPredicate& c, const sized::Position& p) {
    return evaluate(c, p);
}

}  // namespace rookie::krk
