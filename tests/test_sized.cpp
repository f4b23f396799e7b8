// The n x n board (board/sized.hpp): equal to the 8x8 bitboard code at n = 8, equal to a
// definition-based move generator on every size, and what only its FEN and move notation do
// (sizes, multi-digit ranks and runs). What both boards share is tested over both in
// test_fen.cpp and test_notation.cpp.

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/perft.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "tests/random_positions.hpp"

using namespace rookie;

namespace {

using sized::Square;

// Random legal positions of an n x n board, both sides to move, some without the rook.
std::vector<sized::Position> random_sized(int n, std::uint64_t seed, int count) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> coord(0, n - 1);
    std::vector<sized::Position> out;
    while (static_cast<int>(out.size()) < count) {
        sized::Position p;
        p.size = static_cast<std::uint8_t>(n);
        p.white_king = sized::make_square(coord(rng), coord(rng));
        p.black_king = sized::make_square(coord(rng), coord(rng));
        p.white_rook = rng() % 16 ? sized::make_square(coord(rng), coord(rng)) : Square::None;
        p.side_to_move = out.size() % 2 ? Color::Black : Color::White;
        if (sized::is_legal(p)) out.push_back(p);
    }
    return out;
}

// Legal moves by the rules' definitions alone: every destination square of the board is tried,
// paths are walked square by square, and a move is kept when the position after it is legal
// (kings apart, the side that moved not in check), with the rook's capture allowed.
std::vector<sized::Move> definition_moves(const sized::Position& p) {
    std::vector<sized::Move> out;
    const int n = p.size;
    auto occupied = [&](Square s) {
        return s == p.white_king || s == p.black_king || s == p.white_rook;
    };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const Square to = sized::make_square(x, y);
            auto keep = [&](Square from, sized::Position after) {
                after.side_to_move = ~p.side_to_move;
                if (sized::is_legal(after)) out.push_back(sized::Move(from, to));
            };
            if (p.side_to_move == Color::White) {
                if (sized::distance(p.white_king, to) == 1 && !occupied(to)) {
                    sized::Position q = p;
                    q.white_king = to;
                    keep(p.white_king, q);
                }
                if (p.has_rook() && to != p.white_rook && !occupied(to) &&
                    (sized::file_of(to) == sized::file_of(p.white_rook) ||
                     sized::rank_of(to) == sized::rank_of(p.white_rook))) {
                    const int dx =
                        (x > sized::file_of(p.white_rook)) - (x < sized::file_of(p.white_rook));
                    const int dy =
                        (y > sized::rank_of(p.white_rook)) - (y < sized::rank_of(p.white_rook));
                    bool clear = true;
                    for (int cx = sized::file_of(p.white_rook) + dx,
                             cy = sized::rank_of(p.white_rook) + dy;
                         sized::make_square(cx, cy) != to; cx += dx, cy += dy)
                        clear &= !occupied(sized::make_square(cx, cy));
                    sized::Position q = p;
                    q.white_rook = to;
                    if (clear) keep(p.white_rook, q);
                }
            } else if (sized::distance(p.black_king, to) == 1 && to != p.white_king) {
                sized::Position q = p;
                q.black_king = to;
                if (to == p.white_rook) q.white_rook = Square::None;
                // Black may not stand in check after its move: with white to move, legality
                // asks exactly that (and the kings apart).
                keep(p.black_king, q);
            }
        }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<sized::Move> sorted(const sized::MoveList& moves) {
    std::vector<sized::Move> out(moves.begin(), moves.end());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("sized: at n = 8 the moves, checks and legality are the 8x8 code's", "[board][sized]") {
    for (const Position& p : testing::random_positions(17, 20'000)) {
        const sized::Position q = sized::from_8x8(p);
        INFO(to_fen(p));
        REQUIRE(sized::is_legal(q));
        REQUIRE(sized::to_8x8(q) == p);
        REQUIRE(sized::in_check(q) == in_check(p));
        REQUIRE(sized::count_moves(q) == count_moves(p));
        const sized::MoveList ours = sized::legal_moves(q);
        const MoveList theirs = legal_moves(p);
        REQUIRE(ours.size() == theirs.size());
        for (std::size_t i = 0; i < ours.size(); ++i) {  // the same moves in the same order
            REQUIRE(sized::to_8x8(ours[i].from()) == theirs[i].from());
            REQUIRE(sized::to_8x8(ours[i].to()) == theirs[i].to());
        }
        REQUIRE(sized::to_fen(q) == to_fen(p));
    }
}

TEST_CASE("sized: perft at n = 8 equals the 8x8 perft", "[board][sized]") {
    for (const Position& p : testing::random_positions(5, 40)) {
        INFO(to_fen(p));
        REQUIRE(sized::perft(sized::from_8x8(p), 4) == perft(p, 4));
    }
}

TEST_CASE("sized: legal moves equal the rules' definitions on every size", "[board][sized]") {
    for (int n = sized::MinSize; n <= sized::MaxSize; ++n)
        for (const sized::Position& p : random_sized(n, 100u + unsigned(n), 1500)) {
            INFO(sized::to_fen(p));
            REQUIRE(sorted(sized::legal_moves(p)) == definition_moves(p));
            REQUIRE(sized::count_moves(p) == static_cast<int>(sized::legal_moves(p).size()));
            for (sized::Move m : sized::legal_moves(p))
                REQUIRE(sized::is_legal(sized::make_move(p, m)));
        }
}

TEST_CASE("sized: the 8 symmetries map legal moves to legal moves", "[board][sized]") {
    for (int n : {4, 7, 12, 16})
        for (const sized::Position& p : random_sized(n, 7u * unsigned(n), 300))
            for (Symmetry sym : AllSymmetries) {
                const sized::Position q = sized::transform(sym, p);
                REQUIRE(sized::is_legal(q));
                REQUIRE(sized::count_moves(q) == sized::count_moves(p));
                REQUIRE(sized::perft(q, 3) == sized::perft(p, 3));
            }
}

// FEN's round trip on every size is in test_fen.cpp, over both boards.
TEST_CASE("sized: FEN of a 16 x 16 board, with multi-digit runs", "[board][sized][fen]") {
    const auto p =
        sized::parse_fen("16/16/16/16/16/16/16/16/8k7/16/16/16/16/16/1K14/R15 w - - 3 9");
    REQUIRE(p.ok());
    CHECK(p->size == 16);
    CHECK(p->white_rook == sized::make_square(0, 0));
    CHECK(p->white_king == sized::make_square(1, 1));
    CHECK(p->black_king == sized::make_square(8, 7));
    CHECK(p->halfmove_clock == 3);
    CHECK(p->fullmove_number == 9);
    CHECK(sized::to_string(p->black_king) == "i8");
    CHECK(sized::to_fen(*p) == "16/16/16/16/16/16/16/16/8k7/16/16/16/16/16/1K14/R15 w - - 3 9");
}

TEST_CASE("sized: bad FENs are refused with the reason", "[board][sized][fen]") {
    auto error = [](std::string_view fen, int size = 0) {
        const auto r = sized::parse_fen(fen, size);
        REQUIRE_FALSE(r.ok());
        return r.error();
    };
    CHECK(error("8/8/8/4k3/8/8/8/R3K3 w - - 0 1", 12) ==
          "placement: 8 ranks; expected 12 (--size 12)");
    CHECK(error("2/2 w - -") == "placement: 2 ranks; boards from 3x3 to 16x16 are supported");
    CHECK(error("5/5/2k2/5/R3K w - -", 6) == "placement: 5 ranks; expected 6 (--size 6)");
    CHECK(error("5/5/2k2/5/R2K w - - 0 1", 5) == "placement: rank 1 has 4 files; expected 5");
    CHECK(error("5/5/2k2/05/R3K w - - 0 1", 5) == "placement: a run of 0 empty squares in rank 2");
    CHECK(error("5/5/2k2/5/r3K w - - 0 1", 5).find("black owns the rook") == 0);
    CHECK(error("5/5/2k2/5/R3Q w - - 0 1", 5) == "not a KRK position: 'Q' on e1");
    CHECK(error("5/5/2k2/5/R3K x - - 0 1", 5) == "side to move 'x' must be 'w' or 'b'");
    CHECK(error("5/5/5/1k3/R1K2 w - - 0 1", 5) == "kings are adjacent");
    CHECK(error("5/5/k4/5/R1K2 w - - 0 1", 5) == "side not to move is in check");
    CHECK(error("5/5/5/5/R3K w - - 0 1", 5) == "black king missing");
    CHECK(error("") == "empty FEN");
}

TEST_CASE("sized: coordinate and SAN moves on large boards", "[board][sized][notation]") {
    const auto p = sized::parse_fen("12/12/12/12/12/12/12/4k7/12/12/1K10/R11 w - - 0 1", 12);
    REQUIRE(p.ok());
    const auto up = sized::parse_move(*p, "a1a10");
    REQUIRE(up.ok());
    CHECK(sized::to_uci(*up) == "a1a10");
    CHECK(sized::to_san(*p, *up) == "Ra10");
    const auto san = sized::parse_move(*p, "Ra5+");
    REQUIRE(san.ok());
    CHECK(sized::to_uci(*san) == "a1a5");
    CHECK(sized::parse_move(*p, "Kc3").ok());
    CHECK(sized::parse_move(*p, "a1a13").error() == "move 'a1a13': no square 'a13' on this board");
    CHECK(sized::parse_move(*p, "a1b2").error() ==
          "illegal move 'a1b2': a rook moves along a file or rank");
    CHECK(sized::parse_move(*p, "Qd4").error() == "illegal move 'Qd4': no Q in KRK, only K and R");
    CHECK(sized::parse_move(*p, "d4").error().find("neither coordinates") != std::string::npos);
    // A mate on 16 x 16 is written with '#'.
    const auto m =
        sized::parse_fen("k15/16/1K14/16/16/16/16/16/16/16/16/16/16/16/16/15R w - - 0 1");
    REQUIRE(m.ok());
    const auto mate = sized::parse_move(*m, "p1p16");
    REQUIRE(mate.ok());
    CHECK(sized::to_san(*m, *mate) == "Rp16#");
    CHECK(sized::is_checkmate(sized::make_move(*m, *mate)));
}
