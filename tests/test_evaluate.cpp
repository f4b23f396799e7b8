#include <catch2/catch.hpp>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/play.hpp"
#include "tablebase/retrograde.hpp"

using namespace rookie;

namespace {

struct Fixture {
    Tablebase tb = build_tablebase();
    PositionGraph graph{tb};
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

}  // namespace

TEST_CASE("DTM-optimal play: 6.8948 against the random king, 9.8648 against the best defence",
          "[evaluate]") {
    auto& f = fixture();
    const auto random = evaluate_exact(f.graph, tablebase_policy(f.tb), Defender::Random);
    REQUIRE(random.converged);
    CHECK(random.starts == 175'168);
    CHECK(random.mates == 175'168);
    CHECK(random.forced_draw_starts == 0);
    CHECK(random.draw_probability_mean == Approx(0).margin(1e-9));
    CHECK(random.mean_white_moves == Approx(6.8948).margin(5e-5));

    const auto optimal = evaluate_exact(f.graph, tablebase_policy(f.tb), Defender::Optimal);
    REQUIRE(optimal.converged);
    CHECK(optimal.mean_white_moves == Approx(9.8648).margin(5e-5));
    CHECK(optimal.max_white_moves == Approx(16));
    // Against the best defence every start takes exactly its DTM.
    for (std::uint32_t w = 0; w < f.graph.white_count(); w += 101)
        REQUIRE(optimal.expected_moves[w] ==
                Approx(*f.tb.probe(f.graph.white_position(w)).dtm).margin(1e-9));
}

TEST_CASE("expectimax reaches the optimum 5.7080 against the random king", "[evaluate]") {
    auto& f = fixture();
    const Expectimax best(f.graph);
    const auto e = evaluate_exact(f.graph, best.policy(), Defender::Random);
    REQUIRE(e.converged);
    CHECK(e.mates == 175'168);
    CHECK(e.mean_white_moves == Approx(5.7080).margin(5e-5));
    // The evaluation of its policy reproduces the values it optimised.
    for (std::uint32_t w = 0; w < f.graph.white_count(); w += 101)
        REQUIRE(e.expected_moves[w] == Approx(best.values()[w]).margin(1e-8));
    // No policy does better anywhere: it is at most the DTM-optimal policy's value.
    const auto dtm = evaluate_exact(f.graph, tablebase_policy(f.tb), Defender::Random);
    for (std::uint32_t w = 0; w < f.graph.white_count(); ++w)
        REQUIRE(e.expected_moves[w] <= dtm.expected_moves[w] + 1e-9);
}

TEST_CASE("a hand-checked mixture: half mate now, half a move that allows mate next",
          "[evaluate]") {
    auto& f = fixture();
    // Ka6 Rh1 vs ka8, white to move: Rh8 mates. Find a move after which every black reply
    // leaves a mate in one: then E = 1 + w * 1, where w is that move's probability.
    const Position p = parse_fen("k7/8/K7/8/8/8/8/7R w - - 0 1").value();
    const Move mate(Square::H1, Square::H8);
    REQUIRE(is_checkmate(make_move(p, mate)));
    Move quiet;
    for (Move m : legal_moves(p)) {
        const Position q = make_move(p, m);
        const MoveList replies = legal_moves(q);
        if (replies.empty()) continue;
        bool all_mate_in_one = true;
        for (Move r : replies)
            all_mate_in_one &=
                q.has_rook() && r.to() != q.white_rook && f.tb.probe(make_move(q, r)).dtm == 1;
        if (all_mate_in_one) quiet = m;
    }
    REQUIRE_FALSE(quiet.is_null());
    const Tablebase& tb = f.tb;
    for (double w : {0.5, 2.0 / 3.0}) {
        const MovePolicy mixture = [&, w](const Position& pos, MoveDistribution& out) {
            if (pos == p) {
                out.add(mate, 1 - w);
                out.add(quiet, w);
                return;
            }
            for (Move m : tb.best_moves(pos)) out.add(m);
        };
        for (Defender d : {Defender::Random, Defender::Optimal}) {
            const auto e = evaluate_exact(f.graph, mixture, d);
            REQUIRE(e.expected_moves[f.graph.id(p)] == Approx(1 + w).margin(1e-12));
        }
    }
}

TEST_CASE("hanging the rook is a forced draw against the optimal defender", "[evaluate]") {
    auto& f = fixture();
    // The random policy lets black take the rook from every start, sooner or later.
    const auto e = evaluate_exact(f.graph, random_policy(), Defender::Optimal);
    REQUIRE(e.converged);
    CHECK(e.forced_draw_starts == 175'168);
    CHECK(e.mates == 0);
    CHECK(e.draw_probability_mean > 0.99);
    CHECK(e.draw_probability_mean < 1.0);  // some random moves mate at once
}

TEST_CASE("a policy that never mates loops forever", "[evaluate]") {
    auto& f = fixture();
    // Only king moves that keep the rook defended, never a rook move: black is never mated.
    const MovePolicy shuffle = [](const Position& p, MoveDistribution& out) {
        for (Move m : legal_moves(p))
            if (m.from() == p.white_king && distance(m.to(), p.white_rook) == 1) out.add(m);
        if (out.empty())
            for (Move m : legal_moves(p)) out.add(m);
    };
    const auto e = evaluate_exact(f.graph, shuffle, Defender::Optimal);
    CHECK(e.forced_draw_starts > 100'000);
    CHECK(e.mates + e.forced_draw_starts == e.starts);
}

TEST_CASE("a policy choosing an illegal move is refused", "[evaluate]") {
    auto& f = fixture();
    const MovePolicy bad = [](const Position&, MoveDistribution& out) {
        out.add(Move(Square::A1, Square::H8));
    };
    REQUIRE_THROWS_AS(evaluate_exact(f.graph, bad, Defender::Random), std::invalid_argument);
    const MovePolicy none = [](const Position&, MoveDistribution&) {};
    REQUIRE_THROWS_AS(evaluate_exact(f.graph, none, Defender::Random), std::invalid_argument);
}

TEST_CASE("the paper's protocol is reproducible and mates with optimal play", "[evaluate]") {
    auto& f = fixture();
    const auto a = play_protocol(tablebase_policy(f.tb), Defender::Random, f.tb, 100, 3, 42);
    const auto b = play_protocol(tablebase_policy(f.tb), Defender::Random, f.tb, 100, 3, 42);
    REQUIRE(a.games == 300);
    REQUIRE(a.lengths == b.lengths);
    REQUIRE(a.mates == 300);
    const auto optimal = play_protocol(tablebase_policy(f.tb), Defender::Optimal, f.tb, 50, 1, 7);
    REQUIRE(optimal.mates == 50);
    REQUIRE(optimal.max_white_moves <= 16);
    // A random white loses the rook or runs into the fifty-move rule in most games.
    const auto random = play_protocol(random_policy(), Defender::Random, f.tb, 50, 2, 3);
    REQUIRE(random.draw_fraction > 0.5);
    REQUIRE(random.max_white_moves <= FiftyMoveLimit);
}
