// The evaluation and explain services (experiments/evaluation.hpp, explain.hpp), called as
// `rookie eval` and `rookie explain` call them, and as a server would: options in, a result
// or a refusal out. Small boards keep the tablebases cheap; the CLI tests hold the 8x8 output.

#include <catch2/catch.hpp>

#include <variant>

#include "experiments/evaluation.hpp"
#include "experiments/evaluation_json.hpp"
#include "experiments/evaluation_text.hpp"
#include "experiments/explain.hpp"
#include "experiments/training.hpp"
#include "store/rookie_db.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;

namespace {

// The refusal an evaluation gave; fails the test when it gave a result.
Refusal refusal_of(const Evaluation& e) {
    REQUIRE(std::holds_alternative<Refusal>(e));
    return std::get<Refusal>(e);
}

EvaluationOptions krk_on(const std::string& size, const std::string& strategy) {
    EvaluationOptions o;
    o.environment.size = size;
    o.given = {"--size"};
    o.strategy = strategy;
    return o;
}

// A grid policy of a few episodes, stored under `name` in the database at `path`.
void train_grid(const std::filesystem::path& path, const std::string& name) {
    TrainingOptions o;
    o.domain = "grid";
    o.episodes = 30;
    o.name = name;
    store::Database db = store::open_for_writing(path);
    std::unique_ptr<Training> training;
    REQUIRE_FALSE(prepare_training(o, db, training));
    TaskContext context(path, true);
    training->make_task(context);
    training->run([] { return false; });
}

}  // namespace

TEST_CASE("evaluate refuses bad requests before it computes anything", "[services]") {
    rookie::testing::TempDir dir;
    const auto db = dir / "empty.db";
    auto refused = [&](const EvaluationOptions& o) { return refusal_of(evaluate(o, db, true)); };
    EvaluationOptions o;
    o.defender = "lazy";
    REQUIRE(refused(o).message == "unknown defender 'lazy' (random, optimal or policy:NAME)");
    REQUIRE(refused(o).kind == Refusal::Kind::Usage);
    o = {};
    o.domain = "chess";
    REQUIRE(refused(o).message == "unknown domain 'chess'");
    REQUIRE_THAT(refused(krk_on("20", "manual")).message, Catch::Contains("is not N or NxN"));
    o = krk_on("6", "learned");
    o.shield = "budget";  // plays on n x n too, exact or played: only the missing policy is refused
    REQUIRE(refused(o).kind == Refusal::Kind::Data);
    REQUIRE_THAT(refused(o).message, Catch::Contains("no database"));
    o.positions = 10;
    REQUIRE_THAT(refused(o).message, Catch::Contains("no database"));
    o = krk_on("6", "manual");
    o.positions = 10;
    o.shield = "none";
    REQUIRE(refused(o).message == "--shield applies to --strategy learned");
    o = krk_on("6", "learned");
    o.shield = "fortress";
    REQUIRE(refused(o).message == "unknown shield 'fortress'");
    // No KRK policy stored: the data is refused, not the flags.
    o = krk_on("5", "learned");
    REQUIRE(refused(o).kind == Refusal::Kind::Data);
    o = {};
    o.domain = "grid";
    o.positions = 3;
    REQUIRE(refused(o).message == "--positions is the KRK protocol; grid is evaluated exactly");
    o.positions = 0;
    REQUIRE(refused(o).kind == Refusal::Kind::Data);  // no grid policy stored
}

TEST_CASE("evaluate gives a small board's exact figures, as JSON and text", "[services]") {
    rookie::testing::TempDir dir;
    EvaluationOptions o = krk_on("4", "manual");
    o.defender = "optimal";
    const Evaluation e = evaluate(o, dir / "empty.db", true);
    REQUIRE(std::holds_alternative<KrkExactResult>(e));
    const auto& r = std::get<KrkExactResult>(e);
    REQUIRE(r.size == 4);
    REQUIRE(r.defender == Defender::Optimal);
    REQUIRE(r.e.converged);
    REQUIRE(r.e.starts > 0);
    REQUIRE(r.policy.empty());
    REQUIRE_FALSE(r.shield);
    const auto j = evaluation_json(r);
    REQUIRE(j["size"] == 4);
    REQUIRE(j["mode"] == "exact");
    REQUIRE(j["starts"] == r.e.starts);
    REQUIRE_FALSE(j.contains("policy"));
    const std::string text = evaluation_text(r);
    REQUIRE(text.rfind("on the 4x4 board: strategy manual against the optimal defender", 0) == 0);
    REQUIRE_THAT(text, Catch::Contains("converged"));
}

TEST_CASE("evaluate plays the paper's protocol on a small board, as JSON and text", "[services]") {
    rookie::testing::TempDir dir;
    EvaluationOptions o = krk_on("4", "tablebase");
    o.defender = "optimal";
    o.positions = 20;
    o.repeat = 2;
    o.seed = 9;
    const Evaluation e = evaluate(o, dir / "empty.db", true);
    REQUIRE(std::holds_alternative<KrkProtocolResult>(e));
    const auto& r = std::get<KrkProtocolResult>(e);
    REQUIRE(r.size == 4);
    REQUIRE(r.games.games == 40);
    REQUIRE(r.games.mates == 40);
    REQUIRE(r.games.max_white_moves <= 7);  // 4x4's longest mate (A225552)
    const auto j = evaluation_json(r);
    REQUIRE(j["size"] == 4);
    REQUIRE(j["mode"] == "protocol");
    REQUIRE(j["games"] == 40);
    const std::string text = evaluation_text(r);
    REQUIRE(text.rfind("on the 4x4 board: strategy tablebase against the optimal defender, 20 "
                       "starts x 2 (seed 9)\n",
                       0) == 0);
    // The same request plays the same games.
    REQUIRE(std::get<KrkProtocolResult>(evaluate(o, dir / "empty.db", true)).games.lengths ==
            r.games.lengths);
}

TEST_CASE("evaluate plays a stored grid policy where it learned and on another grid",
          "[services]") {
    rookie::testing::TempDir dir;
    const auto db = dir / "grid.db";
    train_grid(db, "g");
    EvaluationOptions o;
    o.domain = "grid";
    o.policy = "g";
    o.paths = 2;
    Evaluation e = evaluate(o, db, true);
    REQUIRE(std::holds_alternative<GreedyResult>(e));
    const auto& r = std::get<GreedyResult>(e);
    REQUIRE(r.policy.name == "g");
    REQUIRE(r.played_on == r.learned_on);
    REQUIRE(r.paths.size() == 2);
    const auto j = evaluation_json(r);
    REQUIRE(j["policy"] == "g");
    REQUIRE(j["paths"].size() == 2);
    REQUIRE(evaluation_text(r).rfind("policy g (grid ", 0) == 0);
    // The relational policy transfers to another size.
    o.environment.size = "7x7";
    o.given = {"--size"};
    e = evaluate(o, db, true);
    REQUIRE(std::holds_alternative<GreedyResult>(e));
    REQUIRE(std::get<GreedyResult>(e).played_on.label() != r.learned_on.label());
}

TEST_CASE("explain_position refuses what is not a KRK position with the rook's side to move",
          "[services]") {
    rookie::testing::TempDir dir;
    const auto db = dir / "empty.db";
    auto refused = [&](const std::string& fen, int size) {
        const Explained x = explain_position(fen, size, db, true);
        REQUIRE(std::holds_alternative<Refusal>(x));
        REQUIRE(std::get<Refusal>(x).kind == Refusal::Kind::Data);
        return std::get<Refusal>(x).message;
    };
    REQUIRE(refused("garbage", 8) ==
            "bad FEN: FEN has 1 fields; expected 6 (or 4 without the clocks)");
    REQUIRE(refused("8/8/8/8/8/8/8/8 w - - 0 1", 12).rfind("bad FEN: ", 0) == 0);
    const std::string not_krk =
        "relations are defined for K+R vs K with the rook's side to move and a legal move";
    REQUIRE(refused("8/8/8/4k3/8/8/8/R3K3 b - - 0 1", 8) == not_krk);
    REQUIRE(refused("5/5/2k2/5/R1K2 b - - 0 1", 5) == not_krk);
}

TEST_CASE("explain_position gives an n x n position's relations, r-actions and manual choice",
          "[services]") {
    rookie::testing::TempDir dir;
    const std::string fen = "5/5/2k2/5/R1K2 w - - 0 1";
    const Explained x = explain_position(fen, 5, dir / "empty.db", true);
    REQUIRE(std::holds_alternative<Explanation>(x));
    const auto& e = std::get<Explanation>(x);
    REQUIRE(e.given_fen == fen);
    REQUIRE(e.relations.size() == krk::relation_table().size());
    REQUIRE(e.ractions.size() == krk::raction_table().size());
    // The r-state is the relations that hold, bit by bit.
    krk::RState bits = 0;
    for (std::size_t i = 0; i < e.relations.size(); ++i)
        if (e.relations[i].holds) bits |= krk::bit(krk::relation_table()[i].relation);
    REQUIRE(bits == e.rstate);
    // The hand-made choice is applicable, and every inapplicable r-action stands for no move.
    const auto& manual = e.ractions[static_cast<std::size_t>(e.manual)];
    REQUIRE(manual.applicable);
    for (const auto& r : e.ractions)
        if (!r.applicable) REQUIRE(r.moves.empty());
    const auto j = explanation_json(e);
    REQUIRE(j["fen"] == fen);
    REQUIRE(j["rstate"] == e.rstate);
    REQUIRE(j["manual"] == manual.name);
    REQUIRE(j["ractions"].size() == e.ractions.size());
}
