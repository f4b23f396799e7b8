// Move notation on both boards (template tests over the 8x8 Position and sized::Position where
// they share it), the 8x8 board's UCI, the n x n board's large squares, and PGN.

#include <catch2/catch.hpp>

#include <utility>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/pgn.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "tests/boards.hpp"
#include "tests/random_positions.hpp"

using namespace rookie;
using testing::Board;

TEMPLATE_TEST_CASE("UCI and SAN round trip on every legal move", "[board][notation]", Position,
                   sized::Position) {
    for (const TestType& p : Board<TestType>::random(3, 1'400)) {
        for (auto m : legal_moves(p)) {
            INFO(to_fen(p) << " " << to_uci(m));
            REQUIRE(parse_move(p, to_uci(m)).value() == m);
            REQUIRE(parse_move(p, to_san(p, m)).value() == m);
        }
    }
}

TEST_CASE("8x8 UCI and SAN parsers alone round trip", "[board][notation]") {
    for (const Position& p : testing::random_positions(3, 500)) {
        for (Move m : legal_moves(p)) {
            INFO(to_fen(p) << " " << to_uci(m));
            REQUIRE(parse_uci_move(p, to_uci(m)).value() == m);
            REQUIRE(parse_san_move(p, to_san(p, m)).value() == m);
        }
    }
}

TEMPLATE_TEST_CASE("SAN marks checks, mates and the capture of the rook", "[board][notation]",
                   Position, sized::Position) {
    using M = decltype(legal_moves(std::declval<TestType>())[0]);
    const TestType mate = Board<TestType>::parse("k7/7R/1K6/8/8/8/8/8 w - - 0 1").value();
    auto sq = [&](int file, int rank) { return square_on(mate, file, rank); };
    REQUIRE(to_san(mate, M(sq(7, 6), sq(7, 7))) == "Rh8#");
    REQUIRE(to_san(mate, M(sq(7, 6), sq(0, 6))) == "Ra7+");
    REQUIRE(to_san(mate, M(sq(1, 5), sq(2, 5))) == "Kc6");
    const TestType take = Board<TestType>::parse("8/8/8/8/8/4K3/1k6/R7 b - - 0 1").value();
    REQUIRE(to_san(take, M(sq(1, 1), sq(0, 0))) == "Kxa1");
    REQUIRE(parse_move(take, "Kxa1").value() == M(sq(1, 1), sq(0, 0)));
    REQUIRE(parse_move(take, "Ka1").value() == M(sq(1, 1), sq(0, 0)));
    REQUIRE(parse_move(mate, "Rh8").value() == M(sq(7, 6), sq(7, 7)));
    REQUIRE(parse_move(mate, "Rh8#!").value() == M(sq(7, 6), sq(7, 7)));
    REQUIRE(to_uci(M::null()) == "0000");
}

// The same moves get the same reasons on both boards. Before SAN was read by one template, the n
// x n board called "Qd1" and "O-O" neither coordinates nor SAN.
TEMPLATE_TEST_CASE("illegal moves are refused with a reason", "[board][notation]", Position,
                   sized::Position) {
    const TestType white = Board<TestType>::parse("8/8/8/4k3/8/8/8/R3K3 w - - 0 1").value();
    const TestType black = Board<TestType>::parse("8/8/8/8/8/2K5/1R6/k7 b - - 0 1").value();
    const std::vector<std::tuple<const TestType*, const char*, const char*>> cases = {
        {&white, "", "empty move"},
        {&white, "e1e3", "illegal move 'e1e3': a king moves one square"},
        {&white, "e1e1", "illegal move 'e1e1': a piece cannot stay on its square"},
        {&white, "a1b2", "illegal move 'a1b2': a rook moves along a file or rank"},
        {&white, "d4d5", "illegal move 'd4d5': no piece on d4"},
        {&white, "e5e4", "illegal move 'e5e4': it is white's move"},
        {&white, "a1e1", "illegal move 'a1e1': the square is occupied"},
        {&black, "c3c4", "illegal move 'c3c4': it is black's move"},
        {&black, "a1b2", "illegal move 'a1b2': the rook is defended by the white king"},
        {&black, "a1a2", "illegal move 'a1a2': the king would be in check"},
        {&black, "Kb1", "illegal move 'Kb1': the king would be in check"},
        {&black, "Rb5", "illegal move 'Rb5': black has no rook"},
        {&white, "Qd1", "illegal move 'Qd1': no Q in KRK, only K and R"},
        {&white, "O-O", "illegal move 'O-O': no castling in KRK"},
        {&white, "Kxd2", "illegal move 'Kxd2': nothing to capture on d2"},
        {&white, "Kd7", "illegal move 'Kd7': a king moves one square"},
        {&white, "a1h1", "illegal move 'a1h1': the rook's path is blocked"},
    };
    for (const auto& [p, text, message] : cases) {
        INFO(text);
        const auto r = parse_move(*p, text);
        REQUIRE_FALSE(r.ok());
        REQUIRE(r.error() == message);
    }
    // The white king may not step next to the black king.
    const TestType close = Board<TestType>::parse("8/8/8/4k3/8/4K3/8/R7 w - - 0 1").value();
    REQUIRE(parse_move(close, "Ke4").error() ==
            "illegal move 'Ke4': the king would stand next to the other king");
}

TEST_CASE("malformed 8x8 moves are refused with a reason", "[board][notation]") {
    const Position white = parse_fen("8/8/8/4k3/8/8/8/R3K3 w - - 0 1").value();
    const std::vector<std::pair<const char*, const char*>> cases = {
        {"e1", "move 'e1' is neither UCI (like e1e2) nor SAN (like Kd2 or Ra8+)"},
        {"e1e9", "move 'e1e9': bad square 'e9'"},
        {"i1e2", "move 'i1e2' is neither UCI (like e1e2) nor SAN (like Kd2 or Ra8+)"},
        {"e1e2q", "move 'e1e2q': no promotions in KRK"},
        {"0000", "the null move '0000' is not a legal move"},
        {"Ra9", "move 'Ra9' is neither UCI (like e1e2) nor SAN (like Kd2 or Ra8+)"},
        {"Kf2xx", "move 'Kf2xx' is neither UCI (like e1e2) nor SAN (like Kd2 or Ra8+)"},
    };
    for (const auto& [text, message] : cases) {
        INFO(text);
        const auto r = parse_move(white, text);
        REQUIRE_FALSE(r.ok());
        REQUIRE(r.error() == message);
    }
}

TEST_CASE("coordinate and SAN moves on large n x n boards", "[board][notation][sized]") {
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

// On n x n the starts are 4x4, 5x5 and 6x6 (Board::random's black-to-move positions).
TEMPLATE_TEST_CASE("PGN: the Seven Tag Roster, SetUp/FEN, short lines, read back to the same game",
                   "[board][pgn]", Position, sized::Position) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        std::mt19937_64 rng(seed);
        typename Board<TestType>::Pgn g;
        g.white = "rookie \"manual\"";
        g.result = "1/2-1/2";
        std::vector<TestType> black;  // black to move: "N..." first
        for (const TestType& p : Board<TestType>::random(seed, 28))
            if (p.side_to_move == Color::Black) black.push_back(p);
        g.start = black.at(seed);
        g.start.fullmove_number = 7;
        TestType p = g.start;
        for (int ply = 0; ply < 60; ++ply) {
            const auto moves = legal_moves(p);
            if (moves.empty() || !p.has_rook()) break;
            const auto m =
                moves[std::uniform_int_distribution<std::size_t>(0, moves.size() - 1)(rng)];
            g.moves.push_back(m);
            p = make_move(p, m);
        }
        const std::string text = to_pgn(g);
        INFO(text);
        const char* roster[] = {"[Event ", "[Site ",  "[Date ",  "[Round ",
                                "[White ", "[Black ", "[Result "};
        std::size_t at = 0;
        for (const char* t : roster) {
            const auto next = text.find(t);
            REQUIRE(next != std::string::npos);
            REQUIRE(next >= at);
            at = next;
        }
        REQUIRE_THAT(text, Catch::Contains("[SetUp \"1\"]\n[FEN \"" + to_fen(g.start) + "\"]"));
        REQUIRE_THAT(text, Catch::Contains("\n7... "));
        REQUIRE_THAT(text, Catch::Contains("[White \"rookie \\\"manual\\\"\"]"));
        std::size_t line_start = 0;
        for (std::size_t i = 0; i <= text.size(); ++i)
            if (i == text.size() || text[i] == '\n') {
                REQUIRE(i - line_start < 80);
                line_start = i + 1;
            }
        const auto back = Board<TestType>::parse_game(text);
        REQUIRE(back.ok());
        REQUIRE(back->moves == g.moves);
        REQUIRE(back->start == g.start);
        TestType q = back->start;
        for (auto m : back->moves) q = make_move(q, m);
        REQUIRE(q == p);
        REQUIRE(back->result == "1/2-1/2");
    }
    REQUIRE_FALSE(Board<TestType>::parse_game("[Event \"x\"]\n\n1. e4 *\n").ok());
}

TEST_CASE("PGN on n x n: a Variant tag before the FEN, read back to the same game",
          "[board][pgn][sized]") {
    for (int n : {3, 5, 10, 16}) {
        INFO(n);
        std::mt19937_64 rng{static_cast<std::uint64_t>(n)};
        SizedPgnGame g;
        g.result = "*";
        g.start = sized::random_position(rng, n, Color::White);
        sized::Position p = g.start;
        for (int ply = 0; ply < 40; ++ply) {
            const sized::MoveList moves = sized::legal_moves(p);
            if (moves.empty() || !p.has_rook()) break;
            const sized::Move m =
                moves[std::uniform_int_distribution<std::size_t>(0, moves.size() - 1)(rng)];
            g.moves.push_back(m);
            p = sized::make_move(p, m);
        }
        const std::string text = to_pgn(g);
        INFO(text);
        const std::string variant = std::to_string(n) + "x" + std::to_string(n) + "+0_fairy";
        REQUIRE_THAT(
            text, Catch::Contains("[Result \"*\"]\n[Variant \"" + variant +
                                  "\"]\n[SetUp \"1\"]\n[FEN \"" + sized::to_fen(g.start) + "\"]"));
        const auto back = parse_sized_pgn(text);
        REQUIRE(back.ok());
        REQUIRE(back->start == g.start);
        REQUIRE(back->moves == g.moves);
        // A Variant tag that names another board is refused.
        std::string other = text;
        other.replace(other.find(variant), variant.size(), "9x9+0_fairy");
        REQUIRE_FALSE(parse_sized_pgn(other).ok());
    }
    // On 8x8 the n x n board writes the 8x8 PGN, which the 8x8 reader reads.
    SizedPgnGame g;
    g.start = sized::from_8x8(*parse_fen("8/8/8/4k3/8/8/8/R3K3 w - - 0 1"));
    g.moves = {*sized::parse_move(g.start, "Ra5+")};
    const std::string text = to_pgn(g);
    REQUIRE(text.find("[Variant") == std::string::npos);
    REQUIRE(parse_pgn(text).ok());
}
