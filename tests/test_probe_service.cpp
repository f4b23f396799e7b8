// The tablebase and r-space services (experiments/probe.hpp, experiments/rspace.hpp), called
// as a server or the Python module would call them: one probe answer with every legal move
// valued, its JSON and text forms, builds stored and read back, verifications and their
// refusals, the r-space survey and a short optimisation.

#include <catch2/catch.hpp>

#include <filesystem>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/policies.hpp"
#include "experiments/probe.hpp"
#include "experiments/probe_json.hpp"
#include "experiments/probe_text.hpp"
#include "experiments/registry.hpp"
#include "experiments/rspace.hpp"
#include "experiments/tablebase_source.hpp"
#include "tablebase/reference.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;

namespace {

const Tablebase& table() {
    static const Tablebase tb = build_tablebase();
    return tb;
}

const sized::SizedTablebase& table5() {
    static const sized::SizedTablebase tb = sized::build_sized_tablebase(5);
    return tb;
}

}  // namespace

TEST_CASE("a probe answer values the position and every legal move", "[probe]") {
    const std::string fen = "8/8/8/8/8/2k5/8/K6R w - - 0 1";
    const ProbeAnswer a = probe_fen(table(), fen);
    REQUIRE_FALSE(a.error);
    CHECK(a.stm == 'w');
    CHECK(a.size == 8);
    CHECK(a.probe.outcome == Outcome::Win);
    CHECK(a.probe.dtm == 14);
    CHECK(a.moves.size() == legal_moves(*parse_fen(fen)).size());
    CHECK(a.best_uci() == std::vector<std::string>{"h1d1", "h1h4"});
    CHECK(a.best_san() == std::vector<std::string>{"Rd1", "Rh4"});
    // The best moves leave black 13 more white moves to mate; every other move leaves more,
    // or lets black take the rook.
    for (const ProbeMove& m : a.moves) {
        if (m.best) {
            CHECK(m.after.dtm == 13);
        } else {
            const bool longer = m.after.outcome == Outcome::Draw || *m.after.dtm > 13;
            CHECK(longer);
        }
    }
    CHECK(probe_json(a).dump() ==
          R"({"fen":"8/8/8/8/8/2k5/8/K6R w - - 0 1","stm":"w","result":"win","dtm":14,)"
          R"("best":["h1d1","h1h4"]})");
    CHECK(probe_line(a) == "mate in 14 (Rd1 Rh4)");
}

TEST_CASE("a probe answer gives the moves of the FEN as given when black owns the rook",
          "[probe]") {
    const ProbeAnswer a = probe_fen(table(), "8/8/8/8/8/2K5/8/k6r b - - 0 1");
    REQUIRE_FALSE(a.error);
    CHECK(a.stm == 'b');
    CHECK(a.probe.dtm == 14);
    CHECK(a.best_uci() == std::vector<std::string>{"h1h4", "h1d1"});
}

TEST_CASE("a probe answer of a mate, a draw and a bad FEN", "[probe]") {
    const ProbeAnswer mated = probe_fen(table(), "R1k5/8/2K5/8/8/8/8/8 b - - 0 1");
    CHECK(mated.probe.outcome == Outcome::Mated);
    CHECK(mated.moves.empty());
    CHECK(probe_line(mated) == "checkmated");

    // Black takes the rook: the best move, and a draw after it.
    const ProbeAnswer draw = probe_fen(table(), "kR6/8/1K6/8/8/8/8/8 b - - 0 1");
    CHECK(draw.probe.outcome == Outcome::Draw);
    CHECK(draw.best_uci() == std::vector<std::string>{"a8b8"});
    CHECK(probe_line(draw) == "draw");
    CHECK(probe_json(draw)["dtm"].is_null());

    const ProbeAnswer bad = probe_fen(table(), "bad fen");
    REQUIRE(bad.error);
    CHECK(bad.moves.empty());
    CHECK(
        probe_json(bad).dump() ==
        R"j({"fen":"bad fen","error":"FEN has 2 fields; expected 6 (or 4 without the clocks)"})j");
}

TEST_CASE("a probe answer on an n x n board names its size", "[probe][sized]") {
    const ProbeAnswer a = probe_fen(table5(), "k4/5/1K3/5/R4 b - - 0 1");
    REQUIRE_FALSE(a.error);
    CHECK(a.size == 5);
    CHECK(a.probe.dtm == 2);
    CHECK(a.best_uci() == std::vector<std::string>{"a5b5"});
    CHECK(probe_json(a).dump() ==
          R"({"fen":"k4/5/1K3/5/R4 b - - 0 1","size":5,"stm":"b","result":"win","dtm":2,)"
          R"("best":["a5b5"]})");
    // A FEN of another board is refused by the parser.
    CHECK(probe_fen(table5(), "8/8/8/8/8/2k5/8/K6R w - - 0 1").error);
}

TEST_CASE("a build is stored and read back, its figures those of the table", "[probe]") {
    testing::TempDir dir;
    const auto path = dir / "tb.db";
    const TablebaseBuild b = build_and_store(path);
    CHECK(b.database == path.string());
    CHECK(b.timings.iterations > 0);
    CHECK(b.stats.legal[0] == reference::LegalWhite);
    CHECK(load_tablebase(path, true) == table());
    const auto j = build_json(b);
    CHECK(j["stats"] == stats_json(compute_stats(table())));
    CHECK(j["phases_ms"].size() == 4);

    const SizedTablebaseBuild s = build_and_store(path, 4);
    CHECK(s.size == 4);
    CHECK(load_sized_tablebase(path, 4, true) == sized::build_sized_tablebase(4));
    CHECK(build_json(s)["stats"] == stats_json(s.stats));
    CHECK(stats_json(sized_stats(table5()))["size"] == 5);
}

TEST_CASE("a verification checks the conditions and the references asked for", "[probe]") {
    const TablebaseVerification ok = verify(table(), {});
    CHECK(ok.passed());
    CHECK_FALSE(ok.refusal);
    CHECK(ok.consistency.checked > 0);
    CHECK_FALSE(ok.krkopt);

    // An unreadable reference refuses the rest; the consistency check stands.
    const TablebaseVerification missing = verify(table(), {.krkopt = "/nonexistent/krkopt"});
    REQUIRE(missing.refusal);
    CHECK(missing.refusal->kind == Refusal::Kind::Data);
    CHECK(missing.refusal->message == "cannot read '/nonexistent/krkopt'");
    CHECK(missing.consistency.errors == 0);
    CHECK_FALSE(missing.krkopt);

    CHECK(verify(table5()).passed());
    CHECK_FALSE(check_sized_verify({}));
    const auto refused = check_sized_verify({.gaviota = "/x"});
    REQUIRE(refused);
    CHECK(refused->kind == Refusal::Kind::Usage);
    CHECK(refused->message == "--gaviota checks the 8x8 table only (--size 8)");
}

TEST_CASE("the r-space survey counts r-states and groups violations", "[rspace]") {
    const RSpaceReport r = survey_rspace_report();
    CHECK(r.survey.positions == 175168);
    CHECK(r.survey.rstates.size() > 0);
    long violating = 0;
    for (const auto& g : r.by_raction) violating += g.positions;
    CHECK(violating == r.violating_positions);
    const auto j = rspace_json(r);
    CHECK(j["rstates"] == r.survey.rstates.size());
    CHECK(j["violations"].size() == r.survey.violations.size());
}

TEST_CASE("an r-space optimisation refuses an unknown defender before opening the database",
          "[rspace]") {
    testing::TempDir dir;
    RSpaceOptimization out;
    const auto refusal =
        optimize_rspace_policy({.database = dir / "x.db", .defender = "nobody"}, {}, out);
    REQUIRE(refusal);
    CHECK(refusal->kind == Refusal::Kind::Usage);
    CHECK(refusal->message == "unknown defender 'nobody'");
    CHECK_FALSE(std::filesystem::exists(dir / "x.db"));
}

TEST_CASE("an r-space optimisation stores the best policy it found", "[rspace]") {
    testing::TempDir dir;
    const auto path = dir / "x.db";
    int starts = 0, steps = 0;
    const RSpaceProgress progress{[&](const std::string&) { ++starts; },
                                  [&](const krk::OptimizeStep&) { ++steps; }};
    RSpaceOptimization out;
    REQUIRE_FALSE(optimize_rspace_policy({.database = path, .max_iterations = 1, .quiet = true},
                                         progress, out));
    CHECK(starts == 1);
    CHECK(steps == 1);
    CHECK(out.name == "best-random");
    CHECK(out.starts.size() == 1);
    CHECK(out.starts_reaching_best() == 1);
    CHECK(out.best.mean_white_moves > 0);
    const store::StoredPolicy stored = load_policy(path, "best-random", spec_of(DomainId::Krk));
    CHECK(rspace_policy_of(stored) == out.result.best);
    const auto j = optimization_json(out);
    CHECK(j["starts_reaching_best"] == 1);
    CHECK(j["ending"] == std::string(ending_name(out.result.ending)));
}

TEST_CASE("an r-space optimisation on 5x5 stores a policy whose evaluation holds", "[rspace]") {
    testing::TempDir dir;
    const auto path = dir / "x.db";
    RSpaceOptimization out;
    const RSpaceOptimizeOptions request{
        .database = path, .size = 5, .defender = "optimal", .random_starts = 1, .quiet = true};
    REQUIRE_FALSE(optimize_rspace_policy(request, {}, out));
    CHECK(out.name == "best-optimal");
    CHECK(out.size == 5);
    CHECK(out.starts.size() == 2);
    CHECK(out.best.starts == 7040);
    CHECK(out.best.forced_draw_starts == 0);
    CHECK(out.best.mean_white_moves == Approx(out.result.best_mean).margin(1e-9));
    // Stored with its board: the learned strategy plays it on 5x5, computing its relations
    // as it goes (no r-space tables), to the same exact figures.
    const store::StoredPolicy stored = load_policy(path, "best-optimal", spec_of(DomainId::Krk));
    const auto env = environment_of(stored.info);
    REQUIRE(env);
    CHECK(env.value().board_size == 5);
    CHECK(env.value().defender == Defender::Optimal);
    CHECK(rspace_policy_of(stored) == out.result.best);
    const learn::QTable q = from_policy(stored);
    const sized::SizedGraph graph(table5());
    const ExactEvaluation e =
        evaluate_exact(graph, krk::sized_learned_policy(q), Defender::Optimal);
    CHECK(e.forced_draw_starts == out.best.forced_draw_starts);
    CHECK(e.mean_white_moves == Approx(out.best.mean_white_moves).margin(1e-9));
    // Below the hand-made strategy's on the same board.
    CHECK(e.mean_white_moves <
          evaluate_exact(graph, krk::sized_manual_policy(), Defender::Optimal).mean_white_moves);
    CHECK(optimization_json(out)["size"] == 5);

    // A second run under the same name is refused, the policy kept; --force replaces it.
    RSpaceOptimization again;
    const auto refused = optimize_rspace_policy(
        {.database = path, .size = 5, .defender = "optimal", .max_iterations = 1, .quiet = true},
        {}, again);
    REQUIRE(refused);
    CHECK(refused->message ==
          "policy 'best-optimal' exists; use --force to replace it or another --name");
    CHECK(load_policy(path, "best-optimal", spec_of(DomainId::Krk)).info.episodes ==
          stored.info.episodes);
    REQUIRE_FALSE(optimize_rspace_policy({.database = path,
                                          .size = 5,
                                          .defender = "optimal",
                                          .max_iterations = 1,
                                          .quiet = true,
                                          .force = true},
                                         {}, again));
    CHECK(load_policy(path, "best-optimal", spec_of(DomainId::Krk)).info.episodes == 1);
}

TEST_CASE("the r-space service refuses a board size out of range", "[rspace]") {
    testing::TempDir dir;
    RSpaceReport report;
    const auto survey = survey_rspace_report(17, report);
    REQUIRE(survey);
    CHECK(survey->message == "board size 17 is out of range: 3..16");
    RSpaceOptimization out;
    const auto refusal = optimize_rspace_policy({.database = dir / "x.db", .size = 2}, {}, out);
    REQUIRE(refusal);
    CHECK(refusal->kind == Refusal::Kind::Usage);
    CHECK(refusal->message == "board size 2 is out of range: 3..16");
    CHECK_FALSE(std::filesystem::exists(dir / "x.db"));
}

TEST_CASE("the r-space survey of an n x n board names its examples in its FEN", "[rspace]") {
    RSpaceReport r;
    REQUIRE_FALSE(survey_rspace_report(3, r));
    CHECK(r.survey.positions == 108);
    REQUIRE_FALSE(r.by_raction.empty());
    long violating = 0;
    for (const auto& g : r.by_raction) {
        violating += g.positions;
        CHECK(sized::parse_fen(g.example, 3));
    }
    CHECK(violating == r.violating_positions);
    CHECK(rspace_json(r)["size"] == 3);
}
