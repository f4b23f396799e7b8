// The tablebase: the 8x8 counts and histograms of docs/reference.md, Gaviota and the UCI krkopt
// data, what holds on both boards (template tests over the 8x8 and n x n tablebases), and the
// n x n tablebase against the published sequences, REFERENCE.md's independent counts, the 8x8
// tablebase and a naive solver.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/sized_notation.hpp"
#include "tablebase/gaviota.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_reference.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tablebase/verify.hpp"
#include "tests/boards.hpp"
#include "tests/skip.hpp"
#include "tests/tablebases.hpp"

using namespace rookie;
using sized::SizedTablebase;

namespace {

const Tablebase& solved() {
    return testing::Tables<Tablebase>::solved(8);
}

}  // namespace

TEST_CASE("tablebase counts and histograms equal docs/reference.md", "[tablebase]") {
    const TablebaseStats s = compute_stats(solved());
    CHECK(s.legal[0] == 175'168);
    CHECK(s.legal[1] == 223'944);
    CHECK(s.unique[0] == 21'959);
    CHECK(s.unique[1] == 28'056);
    CHECK(s.mated == 216);
    CHECK(s.stalemated == 68);
    CHECK(s.draws == 22'244);
    CHECK(s.draw_classes == 2'796);
    CHECK(s.white_losses_or_draws == 0);
    CHECK(s.longest[0] == 16);
    CHECK(s.longest[1] == 16);
    CHECK(s.mean_white_dtm == Approx(9.8648).margin(5e-5));
    const std::array<long, 17> white = {0,     1512,  4676,  3852,  1900,  4848,
                                        8708,  11320, 17172, 20088, 19016, 20476,
                                        21480, 17824, 16136, 5244,  916};
    const std::array<long, 17> black = {216,   624,   1948,  648,   1584,  3768,
                                        4728,  5444,  11448, 13672, 15872, 22788,
                                        28732, 33516, 36372, 17284, 3056};
    // The UCI krkopt class distribution (black to move, one row per symmetry class).
    const std::array<long, 17> krkopt = {27,   78,   246,  81,   198,  471,  592,  683, 1433,
                                         1712, 1985, 2854, 3597, 4194, 4553, 2166, 390};
    CHECK(s.histogram[0] == white);
    CHECK(s.histogram[1] == black);
    CHECK(s.black_class_histogram == krkopt);
}

TEST_CASE("the tablebase satisfies the Bellman conditions and its symmetries", "[tablebase]") {
    const VerifyReport r = check_consistency(solved());
    CHECK(r.checked == 399'112);
    CHECK(r.errors == 0);
    for (const auto& e : r.first) FAIL(e);
}

TEMPLATE_TEST_CASE("the consistency check holds, and finds a value changed by one", "[tablebase]",
                   Tablebase, sized::SizedTablebase) {
    using T = testing::Tables<TestType>;
    for (int n : T::CheckedSizes) {
        const VerifyReport r = check_consistency(T::solved(n));
        INFO("n = " << n << ": " << (r.first.empty() ? "" : r.first.front()));
        REQUIRE(r.errors == 0);
        REQUIRE(r.checked > 0);
    }
    const int n = T::CheckedSizes.back();
    const TestType& tb = T::solved(n);
    const auto p = T::random(n, 1, 1).front();  // white to move: a mate in v >= 1
    const std::uint8_t v = tb.value(p);
    REQUIRE(p.side_to_move == Color::White);
    for (int changed : {v - 1, v + 1}) {
        INFO(to_fen(p) << ": " << int(v) << " changed to " << changed);
        // The position itself (and its symmetric images, which now differ) disagree.
        const auto broken = T::with_value(tb, p, static_cast<std::uint8_t>(changed));
        REQUIRE(check_consistency(broken).errors >= 1);
    }
}

TEST_CASE("every legal position agrees with the Gaviota tables", "[tablebase][oracle]") {
    const std::string dir = "/usr/share/gaviotatb/gtb4";
    if (!std::filesystem::exists(dir + "/krk.gtb.cp4"))
        testing::skip_test("Gaviota tables not installed in " + dir + " (make deps installs them)");
    const GaviotaComparison g = compare_with_gaviota(solved(), dir);
    CHECK(g.compared == 399'112);
    CHECK(g.disagreements == 0);
    for (const auto& d : g.first)
        FAIL(to_fen(position_from_index(d.index)) << ": " << d.ours << " vs " << d.gaviota);
}

TEST_CASE("every row of the UCI krkopt data set agrees", "[tablebase][oracle]") {
    // Part of the repository (tests/data/README.md): missing is a failure, not a skip.
    const std::filesystem::path file =
        std::filesystem::path(ROOKIE_SOURCE_DIR) / "tests" / "data" / "krkopt.data";
    INFO(file);
    std::ifstream in(file);
    REQUIRE(in.good());
    const VerifyReport r = check_krkopt(solved(), in);
    CHECK(r.checked == 28'056);
    CHECK(r.errors == 0);
    std::istringstream wrong("a,1,b,3,c,2,five\na,1,b,3,c,9,one\n");
    CHECK(check_krkopt(solved(), wrong).errors == 2);
}

TEMPLATE_TEST_CASE("probes and best moves", "[tablebase]", Tablebase, sized::SizedTablebase) {
    using P = typename testing::Tables<TestType>::Position;
    using M = typename testing::Board<P>::Move;
    const TestType& tb = testing::Tables<TestType>::solved(8);
    auto parse = [](const char* fen) { return testing::Board<P>::parse(fen).value(); };
    const P deepest = parse("8/8/8/8/8/2k5/1R6/K7 w - - 0 1");
    REQUIRE(tb.probe(deepest).outcome == Outcome::Win);
    REQUIRE(tb.probe(deepest).dtm == 16);
    REQUIRE(describe(tb.probe(deepest)) == "mate in 16");
    const P mated = parse("k6R/8/1K6/8/8/8/8/8 b - - 0 1");
    REQUIRE(tb.probe(mated).outcome == Outcome::Mated);
    REQUIRE(describe(tb.probe(mated)) == "checkmated");
    const P take = parse("8/8/8/8/8/4K3/1k6/R7 b - - 0 1");
    REQUIRE(tb.probe(take).outcome == Outcome::Draw);
    REQUIRE(tb.best_moves(take).size() == 1);
    REQUIRE(tb.best_moves(take)[0] == M(square_on(take, 1, 1), square_on(take, 0, 0)));
    REQUIRE(tb.probe(parse("8/8/8/4k3/8/8/8/4K3 w - - 0 1")).outcome == Outcome::Draw);
}

TEMPLATE_TEST_CASE("best moves keep the depth to mate and mate in exactly the probed moves",
                   "[tablebase]", Tablebase, sized::SizedTablebase) {
    using T = testing::Tables<TestType>;
    for (int n : T::PlayedSizes) {
        const TestType& tb = T::solved(n);
        long lines = 0;
        for (const auto& p : T::random(n, static_cast<std::uint64_t>(n), 2000)) {
            INFO(to_fen(p));
            const Probe probe = tb.probe(p);
            if (p.side_to_move == Color::White) REQUIRE(probe.outcome == Outcome::Win);
            if (probe.outcome == Outcome::Draw) continue;
            // White's best moves lose exactly one move of DTM, black's keep it.
            const std::uint8_t v = tb.value(p);
            for (auto m : tb.best_moves(p)) {
                const std::uint8_t after = tb.value(make_move(p, m));
                REQUIRE(int(after) == (p.side_to_move == Color::White ? v - 1 : v));
            }
            // Following best moves for both sides mates in exactly the probed number of moves.
            auto q = p;
            int white_moves = 0;
            while (!is_checkmate(q)) {
                const auto best = tb.best_moves(q);
                REQUIRE_FALSE(best.empty());
                white_moves += q.side_to_move == Color::White;
                q = make_move(q, best[0]);
                REQUIRE(q.has_rook());
            }
            REQUIRE(white_moves == *probe.dtm);
            ++lines;
        }
        REQUIRE(lines > 1000);
    }
}

TEST_CASE("the build reports its phases", "[tablebase]") {
    RetrogradeTimings t;
    const Tablebase tb = build_tablebase(&t);
    REQUIRE(tb == solved());
    REQUIRE(t.iterations == 17);  // 16 rounds that add mates, one that finds nothing new
}

namespace {

// Every n x n size's table, built once per process.
const SizedTablebase& table(int n) {
    return testing::Tables<SizedTablebase>::solved(n);
}

// A solver written the plain way: values over explicit positions, one move at a time, level by
// level forwards (white wins in d when a move reaches a black loss in d - 1; black loses in d
// when every reply reaches a white win within d), no sets and no retrograde moves.
std::pair<std::vector<std::uint8_t>, std::vector<std::uint8_t>> naive_solve(int n) {
    const auto cells = static_cast<std::size_t>(n * n);
    const std::size_t total = cells * cells * cells;
    std::vector<std::uint8_t> white(total, IllegalValue), black(total, IllegalValue);
    const SizedTablebase shape(n, white, black);  // for its index only
    auto value = [&](const sized::Position& p) -> std::uint8_t& {
        return (p.side_to_move == Color::White ? white : black)[shape.placement_index(p)];
    };
    constexpr std::uint8_t Unknown = 0xFD;
    std::vector<sized::Position> open_white, open_black;
    for (Color side : {Color::White, Color::Black})
        for (std::size_t i = 0; i < total; ++i) {
            const sized::Position p = sized::placement_at(n, i, side);
            if (!sized::is_legal(p)) continue;
            const sized::MoveList moves = sized::legal_moves(p);
            std::uint8_t& v = value(p);
            v = Unknown;
            if (side == Color::White) {
                open_white.push_back(p);
                continue;
            }
            bool takes = false;
            for (sized::Move m : moves) takes |= m.to() == p.white_rook;
            if (moves.empty())
                v = sized::in_check(p) ? 0 : DrawValue;
            else if (takes)
                v = DrawValue;
            else
                open_black.push_back(p);
        }
    for (int d = 1;; ++d) {
        bool changed = false;
        for (const auto& p : open_white) {
            if (value(p) != Unknown) continue;
            for (sized::Move m : sized::legal_moves(p))
                if (value(sized::make_move(p, m)) == d - 1) {
                    value(p) = static_cast<std::uint8_t>(d);
                    changed = true;
                    break;
                }
        }
        for (const auto& p : open_black) {
            if (value(p) != Unknown) continue;
            bool all = true;
            for (sized::Move m : sized::legal_moves(p)) {
                const std::uint8_t after = value(sized::make_move(p, m));
                all &= after != Unknown && after <= d;
            }
            if (all) {
                value(p) = static_cast<std::uint8_t>(d);
                changed = true;
            }
        }
        if (!changed) break;
    }
    for (auto* side : {&white, &black})
        for (auto& v : *side)
            if (v == Unknown) v = DrawValue;
    return {white, black};
}

}  // namespace

TEST_CASE("the longest mate of every n x n size is OEIS A225552's", "[tablebase][sized]") {
    // n = 16 is built (once) by the counts test below, which holds its longest mate too.
    for (int n = sized::MinSize; n < sized::MaxSize; ++n) {
        INFO("n = " << n);
        const sized::SizedStats s = sized::compute_stats(table(n), false);
        REQUIRE(s.longest == sized::reference::longest_mate(n).value());
        REQUIRE(s.white_not_won == 0);
    }
}

TEST_CASE("n x n counts equal REFERENCE.md's independent solver", "[tablebase][sized]") {
    for (const auto& ref : sized::reference::IndependentCounts) {
        INFO("n = " << ref.size);
        const sized::SizedStats s = sized::compute_stats(table(ref.size), false);
        REQUIRE(s.legal[0] == ref.legal_white);
        REQUIRE(s.legal[1] == ref.legal_black);
        REQUIRE(s.mated == ref.mated);
        REQUIRE(s.stalemated == ref.stalemated);
        REQUIRE(s.draws == ref.draws);
        REQUIRE(s.longest == ref.longest);
        REQUIRE(s.longest == sized::reference::longest_mate(ref.size).value());
        REQUIRE(s.white_not_won == 0);
        REQUIRE(s.mean_white_dtm == Approx(ref.mean_white_dtm).margin(5e-5));
    }
}

TEST_CASE("n x n positions up to symmetry by plies follow OEIS A358339", "[tablebase][sized]") {
    for (int n = 3; n <= 11; ++n) {
        INFO("n = " << n);
        const auto row = sized::reference::ply_classes(n);
        const auto ours = sized::compute_stats(table(n), true).ply_classes;
        REQUIRE(ours.size() >= row.size());
        for (std::size_t k = 0; k < row.size(); ++k) REQUIRE(ours[k] == row[k]);
        if (n == 3) REQUIRE(ours.size() == row.size());  // the whole row
    }
}

TEST_CASE("at n = 8 every n x n value is the 8x8 tablebase's", "[tablebase][sized]") {
    const Tablebase tb8 = build_tablebase();
    const SizedTablebase& tb = table(8);
    long compared = 0;
    for (std::uint32_t i = 0; i < IndexSize; ++i) {
        const Position p = position_from_index(i);
        if (!is_legal(p)) continue;
        INFO(i);
        REQUIRE(tb.value(sized::from_8x8(p)) == tb8.value(i));
        ++compared;
    }
    REQUIRE(compared == 175'168 + 223'944);
}

TEST_CASE("a naive solver gives every n x n value on 4x4 to 6x6", "[tablebase][sized]") {
    for (int n = 4; n <= 6; ++n) {
        INFO("n = " << n);
        const auto [white, black] = naive_solve(n);
        REQUIRE(table(n).values(Color::White) == white);
        REQUIRE(table(n).values(Color::Black) == black);
    }
}
