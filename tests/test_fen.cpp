// FEN on both boards: what they share as template tests over the 8x8 Position and
// sized::Position, then what only the 8x8 board does (its fixed 8 ranks, single-digit runs and
// the colour flip), then what only the n x n board does (its sizes, multi-digit ranks and runs).

#include <catch2/catch.hpp>

#include "board/fen.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "tests/boards.hpp"
#include "tests/random_positions.hpp"

using namespace rookie;
using testing::Board;

TEMPLATE_TEST_CASE("FEN parses pieces, side to move and clocks", "[board][fen]", Position,
                   sized::Position) {
    const TestType p = Board<TestType>::parse("8/8/8/4k3/8/8/8/R3K3 w - - 12 34").value();
    REQUIRE(board_size(p) == 8);
    REQUIRE(p.white_king == square_on(p, 4, 0));
    REQUIRE(p.white_rook == square_on(p, 0, 0));
    REQUIRE(p.black_king == square_on(p, 4, 4));
    REQUIRE(p.side_to_move == Color::White);
    REQUIRE(p.halfmove_clock == 12);
    REQUIRE(p.fullmove_number == 34);
    REQUIRE(to_fen(p) == "8/8/8/4k3/8/8/8/R3K3 w - - 12 34");
}

TEMPLATE_TEST_CASE("four-field FENs and extra whitespace are accepted", "[board][fen]", Position,
                   sized::Position) {
    const TestType p = Board<TestType>::parse("  8/8/8/4k3/8/8/8/R3K3   b  -  - ").value();
    REQUIRE(p.side_to_move == Color::Black);
    REQUIRE(p.halfmove_clock == 0);
    REQUIRE(p.fullmove_number == 1);
}

TEMPLATE_TEST_CASE("K vs K parses without a rook", "[board][fen]", Position, sized::Position) {
    const TestType p = Board<TestType>::parse("8/8/8/4k3/8/8/8/4K3 w - - 0 1").value();
    REQUIRE_FALSE(p.has_rook());
    REQUIRE(to_fen(p) == "8/8/8/4k3/8/8/8/4K3 w - - 0 1");
}

TEMPLATE_TEST_CASE("FEN format then parse is the identity", "[board][fen]", Position,
                   sized::Position) {
    for (const TestType& p : Board<TestType>::random(900, 4'000)) {
        const std::string fen = to_fen(p);
        INFO(fen);
        const auto back = Board<TestType>::parse(fen);
        REQUIRE(back.ok());
        REQUIRE(*back == p);
    }
}

// The same malformed 8x8 FENs get the same reasons from both boards' parsers. Before the two
// parsers became one, the n x n one said "kings adjacent", "a second rook on b1", "castling field
// 'Q' must be '-' in KRK", "en passant field 'e3' must be '-' in KRK" and counted the files past
// the last before looking at the character, and the 8x8 one left out "; expected 8".
TEMPLATE_TEST_CASE("malformed FENs are refused with a reason naming the field", "[board][fen]",
                   Position, sized::Position) {
    const std::vector<std::pair<const char*, const char*>> cases = {
        {"", "empty FEN"},
        {"   ", "empty FEN"},
        {"8/8/8/4k3/8/8/8/R3K3 w -", "FEN has 3 fields; expected 6 (or 4 without the clocks)"},
        {"8/8/8/4k3/8/8/8/R3K3 w - - 0", "FEN has 5 fields; expected 6 (or 4 without the clocks)"},
        {"8/8/8/4k3/8/8/8/R3K4 w - - 0 1", "placement: rank 1 has 9 files; expected 8"},
        {"8/8/8/4k3/8/8/8/R3K2 w - - 0 1", "placement: rank 1 has 7 files; expected 8"},
        {"8/8/8/4k3/8/8//R3K3 w - - 0 1", "placement: rank 2 has 0 files; expected 8"},
        {"8/8/8/4k3/8/8/8/R3K3x w - - 0 1", "placement: bad character 'x' in rank 1"},
        {"8/8/8/4k3/8/8/4p3/R3K3 w - - 0 1", "not a KRK position: 'p' on e2"},
        {"8/8/8/4k3/8/8/8/R2QK3 w - - 0 1", "not a KRK position: 'Q' on d1"},
        {"8/8/8/4k3/8/8/8/RR2K3 w - - 0 1", "not a KRK position: a second rook ('R' on b1)"},
        {"8/8/8/4k3/8/8/8/R3KK2 w - - 0 1", "placement: two white kings"},
        {"8/8/8/4kk2/8/8/8/R3K3 w - - 0 1", "placement: two black kings"},
        {"8/8/8/8/8/8/8/R3K3 w - - 0 1", "black king missing"},
        {"8/8/8/4k3/8/8/8/R7 w - - 0 1", "white king missing"},
        {"8/8/8/4k3/8/8/8/R3K3 x - - 0 1", "side to move 'x' must be 'w' or 'b'"},
        {"8/8/8/4k3/8/8/8/R3K3 w Q - 0 1", "castling rights 'Q' are not supported in KRK"},
        {"8/8/8/4k3/8/8/8/R3K3 w KQkq - 0 1", "castling rights 'KQkq' are not supported in KRK"},
        {"8/8/8/4k3/8/8/8/R3K3 w Z - 0 1", "castling field 'Z' is not valid"},
        {"8/8/8/4k3/8/8/8/R3K3 w - e3 0 1", "en passant square 'e3' is impossible in KRK"},
        {"8/8/8/4k3/8/8/8/R3K3 w - e9 0 1", "en passant field 'e9' is not valid"},
        {"8/8/8/4k3/8/8/8/R3K3 w - - x 1", "halfmove clock 'x' is not a number >= 0"},
        {"8/8/8/4k3/8/8/8/R3K3 w - - -1 1", "halfmove clock '-1' is not a number >= 0"},
        {"8/8/8/4k3/8/8/8/R3K3 w - - 0 0", "fullmove number '0' is not a number >= 1"},
        {"8/8/8/4k3/8/8/8/R3K3 w - - 0 1x", "fullmove number '1x' is not a number >= 1"},
        {"8/8/8/4k3/8/8/8/R3K3 w - - 0 99999999999999999999",
         "fullmove number '99999999999999999999' is out of range"},
        {"8/8/8/4k3/8/8/8/R3K3 w - - 70000 1", "halfmove clock '70000' is out of range"},
        {"8/8/8/8/8/8/3k4/R3K3 w - - 0 1", "kings are adjacent"},
        {"k7/8/8/8/8/8/8/R3K3 w - - 0 1", "side not to move is in check"},
    };
    for (const auto& [fen, message] : cases) {
        INFO(fen);
        const auto r = Board<TestType>::parse(fen);
        REQUIRE_FALSE(r.ok());
        REQUIRE(r.error() == message);
    }
}

TEMPLATE_TEST_CASE("the black king in check with black to move is legal", "[board][fen]", Position,
                   sized::Position) {
    REQUIRE(Board<TestType>::parse("k7/8/8/8/8/8/8/R3K3 b - - 0 1").ok());
}

TEST_CASE("a position where black owns the rook is colour-flipped", "[board][fen]") {
    const char* fen = "r3k3/8/8/8/4K3/8/8/8 b - - 3 9";
    const auto o = parse_fen_oriented(fen).value();
    REQUIRE(o.flipped);
    // Ranks mirrored, colours swapped: black's rook a8 becomes white's rook a1, and so on.
    REQUIRE(o.position.white_king == Square::E1);
    REQUIRE(o.position.white_rook == Square::A1);
    REQUIRE(o.position.black_king == Square::E5);
    REQUIRE(o.position.side_to_move == Color::White);
    REQUIRE(o.original_fen() == fen);
    // White's Ra1-a7 in the flipped position is black's Ra8-a2 in the original.
    REQUIRE(o.to_original(Move(Square::A1, Square::A7)) == Move(Square::A8, Square::A2));
    REQUIRE(o.from_original(Move(Square::A8, Square::A2)) == Move(Square::A1, Square::A7));
    REQUIRE_FALSE(parse_fen(fen).ok());
    REQUIRE_FALSE(parse_fen_oriented("8/8/8/4k3/8/8/8/R3K3 w - - 0 1")->flipped);
}

TEST_CASE("a colour-flipped FEN reads back as the position it was written from", "[board][fen]") {
    for (const Position& p : testing::random_positions(7, 200)) {
        INFO(to_fen(p));
        // The same position with black owning the rook, parsed back.
        const auto flipped = parse_fen_oriented(to_fen(p, true));
        REQUIRE(flipped.ok());
        REQUIRE(flipped->flipped);
        REQUIRE(flipped->position == p);
    }
}

TEST_CASE("8x8 FENs have 8 ranks and single-digit runs", "[board][fen]") {
    const std::vector<std::pair<const char*, const char*>> cases = {
        {"8/8/8/4k3/8/8/R3K3 w - - 0 1", "placement: 7 ranks; expected 8"},
        {"8/8/8/4k3/8/8/8/8/R3K3 w - - 0 1", "placement: 9 ranks; expected 8"},
        {"8/8/8/4k3/8/72/8/R3K3 w - - 0 1", "placement: rank 3 has 9 files; expected 8"},
        {"8/8/8/4k3/8/8/8/R3K9 w - - 0 1", "placement: bad character '9' in rank 1"},
        {"r3k3/8/8/8/8/8/8/K7 b - - 0 1", "side not to move is in check"},
    };
    for (const auto& [fen, message] : cases) {
        INFO(fen);
        const auto r = parse_fen_oriented(fen);
        REQUIRE_FALSE(r.ok());
        REQUIRE(r.error() == message);
    }
}

TEST_CASE("n x n FEN of a 16 x 16 board, with multi-digit runs", "[board][fen][sized]") {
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

TEST_CASE("n x n FENs of the wrong size or shape are refused with the reason",
          "[board][fen][sized]") {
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
