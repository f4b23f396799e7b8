#include <catch2/catch.hpp>

#include <bit>
#include <set>
#include <vector>

#include "board/bitboard.hpp"
#include "board/square.hpp"

using namespace rookie;

TEST_CASE("square coordinates and names round trip", "[board]") {
    STATIC_REQUIRE(index(Square::E4) == 28);
    STATIC_REQUIRE(file_of(Square::E4) == 4);
    STATIC_REQUIRE(rank_of(Square::E4) == 3);
    STATIC_REQUIRE(make_square(7, 7) == Square::H8);
    for (Square s : AllSquares) {
        REQUIRE(parse_square(to_string(s)) == s);
        REQUIRE(make_square(file_of(s), rank_of(s)) == s);
    }
    REQUIRE(to_string(Square::A1) == "a1");
    REQUIRE(to_string(Square::None) == "-");
    for (const char* bad : {"", "a", "a9", "i1", "A1", "a10", "11"})
        REQUIRE_FALSE(parse_square(bad));
}

TEST_CASE("distances", "[board]") {
    STATIC_REQUIRE(distance(Square::A1, Square::H8) == 7);
    STATIC_REQUIRE(manhattan(Square::A1, Square::H8) == 14);
    STATIC_REQUIRE(distance(Square::E4, Square::F6) == 2);
    STATIC_REQUIRE(manhattan(Square::E4, Square::F6) == 3);
}

TEST_CASE("the 8 symmetries are distinct bijections forming a group", "[board]") {
    STATIC_REQUIRE(transform(Symmetry::MirrorFiles, Square::A1) == Square::H1);
    STATIC_REQUIRE(transform(Symmetry::MirrorRanks, Square::A1) == Square::A8);
    STATIC_REQUIRE(transform(Symmetry::Rotate180, Square::B1) == Square::G8);
    STATIC_REQUIRE(transform(Symmetry::Transpose, Square::B1) == Square::A2);
    STATIC_REQUIRE(transform(Symmetry::AntiTranspose, Square::A1) == Square::H8);
    STATIC_REQUIRE(transform(Symmetry::RotateClockwise, Square::A1) == Square::A8);
    STATIC_REQUIRE(transform(Symmetry::RotateAnticlockwise, Square::A1) == Square::H1);

    std::set<std::vector<int>> images;
    for (Symmetry sym : AllSymmetries) {
        std::vector<int> image;
        std::set<int> seen;
        for (Square s : AllSquares) {
            const Square t = transform(sym, s);
            image.push_back(index(t));
            seen.insert(index(t));
            REQUIRE(transform(inverse(sym), t) == s);
            // Symmetries preserve king distance, so they preserve the game.
            for (Square u : {Square::A1, Square::D5, Square::H3})
                REQUIRE(distance(t, transform(sym, u)) == distance(s, u));
        }
        REQUIRE(seen.size() == 64);
        images.insert(image);
    }
    REQUIRE(images.size() == 8);
    REQUIRE(transform(Symmetry::Identity, Square::None) == Square::None);
}

TEST_CASE("file and rank masks hold the eight squares of their line", "[board]") {
    STATIC_REQUIRE(file_bb(0) == 0x0101010101010101ULL);
    STATIC_REQUIRE(FileH == 0x8080808080808080ULL);
    STATIC_REQUIRE(Rank1 == 0xFFULL);
    STATIC_REQUIRE(Rank8 == 0xFF00000000000000ULL);
    for (int i = 0; i < 8; ++i) {
        REQUIRE(std::popcount(file_bb(i)) == 8);
        REQUIRE(std::popcount(rank_bb(i)) == 8);
        REQUIRE(std::popcount(file_bb(i) & rank_bb(7 - i)) == 1);
        for (int j = 0; j < 8; ++j)
            if (i != j) REQUIRE((file_bb(i) & file_bb(j)) == 0);
    }
}
