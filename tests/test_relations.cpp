// The relations: their table, each against a brute-force reference on every 8x8 position, what
// holds on both boards (template tests over the 8x8 Position and sized::Position), and the n x n
// relations held equal to the 8x8 ones at n = 8 and following n at the edges.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "board/fen.hpp"
#include "board/index.hpp"
#include "board/movegen.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "ractions/ractions.hpp"
#include "relations/geometry.hpp"
#include "relations/pool.hpp"
#include "relations/relations.hpp"
#include "tests/boards.hpp"
#include "tests/naive_movegen.hpp"
#include "tests/sanitized.hpp"

using namespace rookie;
using namespace rookie::krk;

// An independent reference for every relation, from coordinates and the naive move generator
// of tests/, never from relations/ or board/'s bitboards.
namespace {

struct Xy {
    int x, y;
};
Xy xy(Square s) {
    return {static_cast<int>(s) % 8, static_cast<int>(s) / 8};
}
int cheb(Xy a, Xy b) {
    return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y));
}
int manh(Xy a, Xy b) {
    return std::abs(a.x - b.x) + std::abs(a.y - b.y);
}
bool edge(Xy a) {
    return a.x == 0 || a.x == 7 || a.y == 0 || a.y == 7;
}
bool between(int a, int m, int b) {
    return (a < m && m < b) || (b < m && m < a);
}

struct Ref {
    Xy wk, wr, bk;
    bool white;
};
Ref ref(const Position& p) {
    return {xy(p.white_king), xy(p.white_rook), xy(p.black_king), p.side_to_move == Color::White};
}

int ref_room(const Ref& r) {
    if (r.wr.x == r.bk.x || r.wr.y == r.bk.y) return 15;
    const int w = r.bk.x < r.wr.x ? r.wr.x : 7 - r.wr.x;
    const int h = r.bk.y < r.wr.y ? r.wr.y : 7 - r.wr.y;
    return w + h;
}
Xy ref_cs(const Ref& r) {
    auto side = [](int rook, int king) {
        return king == rook ? rook : king < rook ? rook - 1 : rook + 1;
    };
    return {side(r.wr.x, r.bk.x), side(r.wr.y, r.bk.y)};
}
bool ref_divides(const Ref& r) {
    return between(r.wk.x, r.wr.x, r.bk.x) || between(r.wk.y, r.wr.y, r.bk.y);
}
bool ref_exposed(const Ref& r) {
    return r.white ? cheb(r.wk, r.wr) > cheb(r.bk, r.wr) + 1 : cheb(r.wk, r.wr) > cheb(r.bk, r.wr);
}
bool ref_opposition(const Ref& r) {
    return (r.wk.x == r.bk.x && std::abs(r.wk.y - r.bk.y) == 2) ||
           (r.wk.y == r.bk.y && std::abs(r.wk.x - r.bk.x) == 2);
}
bool ref_lpatt(const Ref& r) {
    return (r.wk.y == r.bk.y && std::abs(r.wk.x - r.bk.x) == 2 && r.wr.x == r.wk.x &&
            std::abs(r.wr.y - r.wk.y) == 1) ||
           (r.wk.x == r.bk.x && std::abs(r.wk.y - r.bk.y) == 2 && r.wr.y == r.wk.y &&
            std::abs(r.wr.x - r.wk.x) == 1);
}
bool ref_same_edge(const Ref& r) {
    return (r.wk.x == r.bk.x && (r.wk.x == 0 || r.wk.x == 7)) ||
           (r.wk.y == r.bk.y && (r.wk.y == 0 || r.wk.y == 7));
}

// P' after a naive move, and what the advice asks of it.
Position after(const Position& p, Move m) {
    Position q = p;
    if (m.from() == p.white_king)
        q.white_king = m.to();
    else
        q.white_rook = m.to();
    q.side_to_move = Color::Black;
    return q;
}
bool no_moves(const Position& q) {
    return testing::naive_moves(q).empty();
}
bool mated(const Position& q) {
    return no_moves(q) && testing::naive_in_check(q);
}
bool safe(const Position& q) {
    return !ref_exposed(ref(q)) && !no_moves(q);
}
bool crowded(const Position& q) {
    return ref_room(ref(q)) <= 3 && ref_same_edge(ref(q));
}

bool any_mate(const Position& p) {
    for (Move m : testing::naive_moves(p))
        if (mated(after(p, m))) return true;
    return false;
}

std::vector<bool> reference(const Position& p) {
    const Ref r = ref(p);
    const auto moves = testing::naive_moves(p);
    bool mate = false, mate2 = false, squeeze = false, approach = false, keep = false, home = false,
         safe_edge = false;
    const int hx = r.bk.x > r.wk.x ? r.wk.x + 1 : r.bk.x < r.wk.x ? r.wk.x - 1 : -1;
    const int hy = r.bk.y > r.wk.y ? r.wk.y + 1 : r.bk.y < r.wk.y ? r.wk.y - 1 : -1;
    for (Move m : moves) {
        const Position q = after(p, m);
        const Ref s = ref(q);
        const bool king = m.from() == p.white_king;
        mate |= mated(q);
        if (!mate2 && safe(q)) {
            bool all = true;
            for (Move reply : testing::naive_moves(q)) {
                if (!all) break;
                Position n = q;
                n.black_king = reply.to();
                if (reply.to() == q.white_rook) n.white_rook = Square::None;
                n.side_to_move = Color::White;
                all &= n.has_rook() && any_mate(n);
            }
            mate2 |= all;
        }
        if (!king) {
            squeeze |= ref_room(s) < ref_room(r) && safe(q) && ref_divides(s);
            home |= (s.wr.x == hx || s.wr.y == hy) && safe(q);
            const bool new_edge = ((s.wr.x == 0 || s.wr.x == 7) && s.wr.x != r.wr.x) ||
                                  ((s.wr.y == 0 || s.wr.y == 7) && s.wr.y != r.wr.y);
            safe_edge |= new_edge && cheb(s.wr, s.bk) > 2 && !no_moves(q);
        } else {
            approach |= manh(s.wk, ref_cs(s)) < manh(r.wk, ref_cs(r)) && safe(q) &&
                        (ref_divides(s) || ref_lpatt(s)) && !crowded(q);
            keep |=
                safe(q) && ref_divides(s) && cheb(s.wk, s.wr) <= cheb(r.wk, r.wr) && !crowded(q);
        }
    }
    int black_moves = 0;
    {
        Position b = p;
        b.side_to_move = Color::Black;
        black_moves = static_cast<int>(testing::naive_moves(b).size());
    }
    const int dx = std::abs(r.wk.x - r.bk.x), dy = std::abs(r.wk.y - r.bk.y);
    return {edge(r.bk),
            (r.bk.x == 0 || r.bk.x == 7) && (r.bk.y == 0 || r.bk.y == 7),
            edge(r.wk),
            ref_same_edge(r),
            ref_opposition(r),
            (dx == 1 && dy == 2) || (dx == 2 && dy == 1),
            cheb(r.wk, r.bk) <= 3,
            cheb(r.bk, r.wr) == 1,
            cheb(r.wk, r.wr) == 1,
            cheb(r.bk, r.wr) == 1 && cheb(r.wk, r.wr) > 1,
            ref_exposed(r),
            cheb(r.bk, r.wr) >= 3,
            ref_divides(r),
            (r.bk.x == 0 && r.wr.x == 1 && r.wk.x >= 1) ||
                (r.bk.x == 7 && r.wr.x == 6 && r.wk.x <= 6) ||
                (r.bk.y == 0 && r.wr.y == 1 && r.wk.y >= 1) ||
                (r.bk.y == 7 && r.wr.y == 6 && r.wk.y <= 6),
            ref_lpatt(r),
            ref_room(r) <= 3,
            ref_room(r) <= 6,
            manh(r.wk, ref_cs(r)) <= 1,
            black_moves <= 2,
            mate,
            mate2,
            squeeze,
            approach,
            keep,
            home,
            safe_edge};
}

}  // namespace

TEST_CASE("there are 26 relations with distinct snake_case names", "[relations]") {
    const auto& table = relation_table();
    REQUIRE(table.size() == 26);
    std::set<std::string_view> names;
    for (std::size_t i = 0; i < table.size(); ++i) {
        REQUIRE(static_cast<std::size_t>(table[i].relation) == i);
        REQUIRE(table[i].name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_0123456789") ==
                std::string_view::npos);
        REQUIRE_FALSE(table[i].meaning.empty());
        REQUIRE_FALSE(table[i].definition.empty());
        names.insert(table[i].name);
    }
    REQUIRE(names.size() == 26);
}

TEST_CASE(
    "every relation equals its brute-force reference on all 175,168 positions (one in "
    "5 under the sanitizers)",
    "[relations][slow]") {
    std::array<long, RelationCount> held{};
    long positions = 0, checked = 0;
    for (std::uint32_t i = 0; i < IndexSize / 2; ++i) {
        const Position p = position_from_index(i);
        if (!is_legal(p)) continue;
        if (positions++ % testing::SanitizedStride != 0) continue;
        ++checked;
        const RState s = rstate(p);
        const auto expected = reference(p);
        for (int k = 0; k < RelationCount; ++k) {
            const bool got = holds(s, static_cast<Relation>(k));
            if (got != expected[static_cast<std::size_t>(k)])
                FAIL(relation_table()[static_cast<std::size_t>(k)].name << " differs in "
                                                                        << to_fen(p));
            held[static_cast<std::size_t>(k)] += got;
        }
    }
    REQUIRE(positions == 175'168);
    // Every relation both holds and fails somewhere, or it would tell the learner nothing.
    for (int k = 0; k < RelationCount; ++k) {
        INFO(relation_table()[static_cast<std::size_t>(k)].name);
        CHECK(held[static_cast<std::size_t>(k)] > 0);
        CHECK(held[static_cast<std::size_t>(k)] < checked);
    }
}

// On n x n the positions cycle through every size 3..16.
TEMPLATE_TEST_CASE("relations are invariant under the 8 symmetries", "[relations]", Position,
                   sized::Position) {
    long checked = 0;
    for (const TestType& p : testing::Board<TestType>::random(37, 6'000)) {
        if (p.side_to_move != Color::White) continue;  // relations describe white to move
        ++checked;
        const RState s = rstate(p);
        for (Symmetry sym : AllSymmetries) REQUIRE(rstate(transform(sym, p)) == s);
    }
    REQUIRE(checked > 2'000);
}

TEMPLATE_TEST_CASE("a few relations by hand", "[relations]", Position, sized::Position) {
    auto parse = [](const char* fen) { return testing::Board<TestType>::parse(fen).value(); };
    REQUIRE(describe_rstate(rstate(parse("8/8/8/4k3/8/8/8/R3K3 w - - 0 1"))) ==
            "wk_on_edge rook_far can_squeeze can_rook_home can_rook_safe");
    const TestType mate = parse("k7/8/1K6/8/8/8/8/7R w - - 0 1");
    REQUIRE(holds(rstate(mate), Relation::CanMate));
    REQUIRE(holds(rstate(mate), Relation::BkInCorner));
}

TEST_CASE("at n = 8 every n x n r-state, offer and move is the 8x8 code's", "[relations][sized]") {
    const auto& table = raction_table();
    long compared = 0, differences = 0;
    std::string first;  // the first position that differs
    for (std::uint32_t i = 0; i < IndexSize / 2; ++i) {
        const Position p = position_from_index(i);
        if (!is_legal(p)) continue;
        const sized::Position q = sized::from_8x8(p);
        const Analysis a = analyse(p);
        const SizedAnalysis b = analyse(q);
        const RState s = rstate(p, a);
        bool same = rstate(q, b) == s && manual_choice(q, b, s) == manual_choice(p, a, s);
        for (const auto& r : table) {
            const MoveList ours = r.moves_of(p, a);
            const sized::MoveList theirs = r.moves_of(q, b);
            same &= ours.size() == theirs.size();
            for (std::size_t k = 0; same && k < ours.size(); ++k)
                same &= sized::to_8x8(theirs[k].from()) == ours[k].from() &&
                        sized::to_8x8(theirs[k].to()) == ours[k].to();
        }
        if (!same && differences++ == 0) first = sized::to_fen(q);
        ++compared;
    }
    INFO("first difference: " << first);
    REQUIRE(differences == 0);
    REQUIRE(compared == 175'168);
}

TEST_CASE("the board's edges, corners and room follow n", "[relations][sized]") {
    const auto p =
        sized::parse_fen("12/12/12/12/12/12/12/4k7/12/12/1K10/R11 w - - 0 1", 12).value();
    const RState s = rstate(p);
    CHECK_FALSE(holds(s, Relation::BkOnEdge));
    CHECK(holds(s, Relation::WkOnEdge) == false);
    const auto corner = sized::parse_fen("11k/12/12/12/12/12/12/12/12/9K2/12/R11 w - - 0 1", 12);
    REQUIRE(corner.ok());
    CHECK(holds(rstate(*corner), Relation::BkInCorner));
    CHECK(holds(rstate(*corner), Relation::BkOnEdge));
    // The rook on a1 confines the king on l12 to the whole board less the rook's lines: a
    // room of 11 + 11, where 8x8's formula with 7 would give 14.
    CHECK(room(*corner) == 22);
    CHECK(unconfined_room(*corner) == 23);
}

// ---- the candidate pool (relations/pool.hpp) ----

TEST_CASE("the candidate pool has 64 predicates with distinct names and meanings", "[relations]") {
    const auto& pool = predicate_pool();
    REQUIRE(pool.size() == 64);
    std::set<std::string> names, meanings;
    for (const auto& c : pool) {
        names.insert(c.name());
        meanings.insert(c.meaning());
    }
    CHECK(names.size() == pool.size());
    CHECK(meanings.size() == pool.size());
    CHECK(names.count("d_wr_bk_le_1"));
    CHECK(!names.count("d_wk_bk_le_1"));  // the kings are never adjacent
    CHECK(names.count("box_le_9"));
}

// Invariant under the 8 symmetries, as the relations are; on n x n the positions cycle through
// every size 3..16.
TEMPLATE_TEST_CASE("the pool's predicates are invariant under the 8 symmetries", "[relations]",
                   Position, sized::Position) {
    long checked = 0;
    for (const TestType& p : testing::Board<TestType>::random(41, 3'000)) {
        ++checked;
        for (const auto& c : predicate_pool())
            for (Symmetry sym : AllSymmetries)
                if (holds(c, transform(sym, p)) != holds(c, p))
                    FAIL(c.name() << " is not invariant in " << to_fen(p));
    }
    REQUIRE(checked == 3'000);
}

// Each predicate against its definition written out another way, on every white-to-move 5x5
// position: distances from the squares' coordinates, the box by counting the squares on the
// black king's side of both of the rook's lines.
TEST_CASE("the pool's predicates hold where their definitions say, on every 5x5 position",
          "[relations]") {
    const int n = 5;
    long positions = 0;
    for (int k = 0; k < n * n * n * n * n * n; ++k) {
        sized::Position p;
        p.size = n;
        p.white_king = sized::make_square(k % n, k / n % n);
        p.white_rook = sized::make_square(k / (n * n) % n, k / (n * n * n) % n);
        p.black_king = sized::make_square(k / (n * n * n * n) % n, k / (n * n * n * n * n) % n);
        if (p.white_king == p.white_rook || p.white_king == p.black_king ||
            p.white_rook == p.black_king || sized::distance(p.white_king, p.black_king) < 2 ||
            sized::black_in_check(p))
            continue;  // not a legal position with white to move
        ++positions;
        const int wkx = file_of(p.white_king), wky = rank_of(p.white_king);
        const int wrx = file_of(p.white_rook), wry = rank_of(p.white_rook);
        const int bkx = file_of(p.black_king), bky = rank_of(p.black_king);
        // The box: squares off the rook's lines on the black king's side of both.
        int box = 0;
        for (int x = 0; x < n; ++x)
            for (int y = 0; y < n; ++y)
                box += (x - wrx) * (bkx - wrx) > 0 && (y - wry) * (bky - wry) > 0;
        if (bkx == wrx || bky == wry) box = n * n;
        for (std::size_t i = 0; i < predicate_pool().size(); ++i) {
            const auto& c = predicate_pool()[i];
            const bool got = holds(c, p);
            // Each kind written out from the coordinates.
            const auto xy = [&](Piece x) {
                return x == Piece::WhiteKing   ? std::pair{wkx, wky}
                       : x == Piece::WhiteRook ? std::pair{wrx, wry}
                                               : std::pair{bkx, bky};
            };
            const auto [ax, ay] = xy(c.a);
            const auto [bx, by] = xy(c.b);
            const int dx = std::abs(ax - bx), dy = std::abs(ay - by);
            const int width = bkx < wrx ? wrx : n - 1 - wrx, height = bky < wry ? wry : n - 1 - wry;
            bool expected = false;
            switch (c.kind) {
                case PoolKind::Distance:
                    expected = dx <= c.t && dy <= c.t;
                    break;
                case PoolKind::Manhattan:
                    expected = dx + dy <= c.t;
                    break;
                case PoolKind::SameLine:
                    expected = ax == bx || ay == by;
                    break;
                case PoolKind::SameDiagonal:
                    expected = dx == dy;
                    break;
                case PoolKind::EdgeWithin:
                    expected = ax <= c.t || ay <= c.t || n - 1 - ax <= c.t || n - 1 - ay <= c.t;
                    break;
                case PoolKind::CornerWithin:
                    expected = (ax <= c.t || n - 1 - ax <= c.t) && (ay <= c.t || n - 1 - ay <= c.t);
                    break;
                case PoolKind::BoxArea:
                    expected = box <= c.t;
                    break;
                case PoolKind::BoxSide:
                    expected = box < n * n && (width <= c.t || height <= c.t);
                    break;
                case PoolKind::Opposition:
                    expected = (wkx == bkx && std::abs(wky - bky) == 2) ||
                               (wky == bky && std::abs(wkx - bkx) == 2);
                    break;
                case PoolKind::DiagonalOpposition:
                    expected = std::abs(wkx - bkx) == 2 && std::abs(wky - bky) == 2;
                    break;
                case PoolKind::WkInBox:
                    expected = box < n * n && (wkx - wrx) * (bkx - wrx) > 0 &&
                               (wky - wry) * (bky - wry) > 0;
                    break;
                case PoolKind::WkNearerRook:
                    expected = std::max(std::abs(wkx - wrx), std::abs(wky - wry)) <
                               std::max(std::abs(bkx - wrx), std::abs(bky - wry));
                    break;
            }
            if (got != expected) FAIL(c.name() << " differs in " << to_fen(p));
            // The box counted square by square agrees with width x height.
            if (c.kind == PoolKind::BoxArea && box < n * n) REQUIRE(box == width * height);
        }
    }
    REQUIRE(positions == 7'040);
}

TEST_CASE("each of the pool's predicates both holds and fails on 8x8", "[relations]") {
    std::vector<long> held(predicate_pool().size(), 0);
    long positions = 0;
    for (const Position& p : testing::Board<Position>::random(43, 20'000)) {
        if (p.side_to_move != Color::White) continue;
        ++positions;
        for (std::size_t i = 0; i < held.size(); ++i) held[i] += holds(predicate_pool()[i], p);
    }
    REQUIRE(positions > 5'000);
    for (std::size_t i = 0; i < held.size(); ++i) {  // else it would tell a learner nothing
        INFO(predicate_pool()[i].name());
        CHECK(held[i] > 0);
        CHECK(held[i] < positions);
    }
}
