// The ablation ladder (experiments/ladder.hpp, domains/krk/ladder.hpp): its views step as the
// table domain does, a Q-table over positions plays as the r-space's where its rows agree, and
// the service stores every run bare and shielded, skips what it has, refuses bad requests, and
// its default-learner rung is what `rookie train` learns.

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "board/movegen.hpp"
#include "domains/krk/ladder.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/shield.hpp"
#include "experiments/ladder.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "experiments/training.hpp"
#include "learner/train.hpp"
#include "store/baseline_table.hpp"
#include "store/rookie_db.hpp"
#include "tablebase/retrograde.hpp"
#include "tests/krk_world.hpp"
#include "tests/sanitized.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;

namespace {

using rookie::testing::world;

bool same(const learn::Step<krk::KrkTableState>& a, const learn::Step<krk::KrkTableState>& b) {
    return a.next.w == b.next.w && a.next.moves == b.next.moves && a.done == b.done &&
           a.success == b.success && a.reward == b.reward && a.truncated == b.truncated;
}

}  // namespace

TEST_CASE("the ladder's views step as the table domain: by r-action, or by legal move",
          "[ladder]") {
    const auto& t = world().tables;
    const krk::KrkTableDomain domain(Defender::Random, t);
    const krk::PositionMoves moves(domain, world().graph);
    const krk::PositionRActions ractions(domain);
    REQUIRE(moves.action_count() == 22);  // 8 king moves and 14 rook moves at most
    REQUIRE(ractions.action_count() == krk::RActionCount);
    const std::uint32_t stride = rookie::testing::Sanitized ? 997 : 97;
    for (std::uint32_t w = 0; w < world().graph.white_count(); w += stride) {
        const krk::KrkTableState s{w, 3};
        const auto legal = legal_moves(world().graph.white_position(w));
        REQUIRE(std::popcount(moves.applicable(s)) == int(legal.size()));
        REQUIRE(moves.rstate(s) == w);
        REQUIRE(ractions.rstate(s) == w);
        REQUIRE(ractions.applicable(s) == t.applicable(w));
        for (int k = 0; k < int(legal.size()); ++k) {
            learn::Rng a(w + 7u * std::uint64_t(k)), b = a;
            REQUIRE(same(moves.step(s, k, a), domain.play_move(s, k, b)));
        }
        for (learn::ActionMask m = t.applicable(w); m; m &= m - 1) {
            learn::Rng a(w), b = a;
            const int r = std::countr_zero(m);
            REQUIRE(same(ractions.step(s, r, a), domain.step(s, r, b)));
        }
    }
}

TEST_CASE("a Q-table over positions plays as the r-space's where each row is its r-state's",
          "[ladder]") {
    const auto& t = world().tables;
    krk::KrkTableDomain domain(Defender::Random, t);
    learn::QTable q;
    learn::LearnerSettings set;
    set.method = learn::Method::Model;
    set.epsilon = learn::ModelEpsilon;
    learn::Rng rng(5);
    learn::train(domain, q, set, rng, 0, 300);
    // A table keyed by position, each sampled start given its r-state's row.
    learn::QTable by_position;
    std::vector<std::uint32_t> sample;
    for (std::uint32_t w = 0; w < world().graph.white_count(); w += 13) {
        sample.push_back(w);
        for (int a = 0; a < krk::RActionCount; ++a)
            if (const auto e = q.entry(t.rstate(w), a); e.visits) by_position.set(w, a, e);
    }
    const krk::Choices a = krk::learned_choices(q, t);
    const krk::Choices b = krk::learned_choices(by_position, t, krk::QRows::Positions);
    std::size_t differs = 0;
    for (const std::uint32_t w : sample) {
        REQUIRE(krk::learned_choice(by_position, t, w, krk::QRows::Positions) ==
                krk::learned_choice(q, t, w));
        REQUIRE(a[w] == b[w]);
        // The same table read by r-state would be another policy: the rows are not r-states.
        differs += krk::learned_choice(by_position, t, w) != krk::learned_choice(q, t, w);
    }
    REQUIRE(differs > 0);

    // Over moves: the largest Q among the legal moves, the first legal move where unvisited.
    learn::QTable flat;
    const std::uint32_t w = sample[5];
    const Position p = world().graph.white_position(w);
    const auto legal = legal_moves(p);
    flat.set(w, 3, {0.5, 1});
    flat.set(w, 1, {-0.5, 1});
    const MovePolicy policy = krk::position_move_policy(flat, world().graph);
    MoveDistribution d;
    policy(p, d);
    REQUIRE(d.size() == 1);
    REQUIRE(d.begin()->move == legal[3]);
    const Position other = world().graph.white_position(sample[6]);
    MoveDistribution e;
    policy(other, e);
    REQUIRE(e.begin()->move == legal_moves(other)[0]);
}

TEST_CASE(
    "the shield over moves plays only moves that lower the proof's bound, and mates from "
    "every start",
    "[ladder]") {
    const auto& t = world().tables;
    const krk::Certificate& certificate = world().certificate;
    // A table that likes the first legal moves, in order, everywhere it was seen: a policy that
    // shuffles its pieces about, which the shield must keep making progress.
    learn::QTable q;
    for (std::uint32_t w = 0; w < world().graph.white_count(); w += 3) {
        q.set(w, 0, {0.9, 1});
        q.set(w, 1, {0.5, 1});
        q.set(w, 2, {0.1, 1});
    }
    const MovePolicy shielded = krk::shielded_move_policy(q, t, certificate);
    std::size_t own = 0, second = 0, checked = 0;
    for (std::uint32_t w = 0; w < world().graph.white_count(); w += 11, ++checked) {
        const Position p = world().graph.white_position(w);
        MoveDistribution d;
        shielded(p, d);
        REQUIRE_FALSE(d.empty());
        for (const auto& m : d)
            REQUIRE(certificate.after(world().graph.id(make_move(p, m.move))) <
                    certificate.bound(w));
        own += d.size() == 1 && d.begin()->move == legal_moves(p)[0];
        // Its second or third choice where the first does not progress and they do.
        second += w % 3 == 0 && d.size() == 1 &&
                  (d.begin()->move == legal_moves(p)[1] || d.begin()->move == legal_moves(p)[2]);
    }
    REQUIRE(own > checked / 10);  // the policy's own move where it progresses
    REQUIRE(second > checked / 100);
    const ExactEvaluation e = evaluate_exact(world().graph, shielded, Defender::Random);
    REQUIRE(e.forced_draw_starts == 0);
    REQUIRE(e.draw_probability_mean < 1e-9);
    REQUIRE(e.max_white_moves <= certificate.max_bound());
    // Bare, the same table draws: the shield is what mates.
    const ExactEvaluation bare = evaluate_exact(
        world().graph, krk::position_move_policy(q, world().graph), Defender::Random);
    REQUIRE(bare.draw_probability_mean > 0.01);
}

TEST_CASE("the ladder's checkpoints are 1, 2 and 5 times the powers of ten, and its last games",
          "[ladder]") {
    REQUIRE(ladder_checkpoints(100'000) ==
            std::vector<long>{1000, 2000, 5000, 10'000, 20'000, 50'000, 100'000});
    REQUIRE(ladder_checkpoints(1500) == std::vector<long>{1000, 1500});
    REQUIRE(ladder_checkpoints(1000) == std::vector<long>{1000});
}

TEST_CASE(
    "the ladder stores each run bare and shielded, skips what it has, and its default "
    "learner's rung is rookie train's",
    "[ladder]") {
    rookie::testing::TempDir dir;
    LadderRequest r{.seeds = "3",
                    .games = 1000,
                    .db = dir / "ladder.db",
                    .tablebase_db = dir / "none.db",
                    .quiet = true};
    LadderSummary s;
    auto never = [] { return false; };
    std::vector<std::string> done;
    auto note = [&](const LadderRunDone& d) { done.push_back(d.name); };

    r.games = 999;
    REQUIRE(run_ladder(r, never, note, s)->message ==
            "--episodes 999: the ladder's first checkpoint is 1000 games");
    r.games = 1000;
    r.seeds = "3-x";
    REQUIRE(run_ladder(r, never, note, s));
    r.seeds = "3";
    r.rungs = {"rstate-ractions", "attic"};
    REQUIRE(run_ladder(r, never, note, s)->message == "unknown rung 'attic'");
    REQUIRE_FALSE(std::filesystem::exists(r.db));  // refused before anything is written

    r.rungs = {"rstate-ractions", "rstate-full"};
    REQUIRE_FALSE(run_ladder(r, never, note, s));
    REQUIRE(s.runs == 4);
    REQUIRE(s.trained == 4);
    REQUIRE(done.size() == 4);
    std::vector<store::BaselineRun> stored;
    {
        auto db = store::open_for_reading(r.db);
        REQUIRE(db);
        stored = store::read_baselines(*db);
    }
    REQUIRE(stored.size() == 8);
    const store::BaselineRun* full = nullptr;
    for (const auto& b : stored) {
        REQUIRE(b.games == 1000);
        REQUIRE(b.curve.size() == 1);
        REQUIRE(b.curve[0].draw_probability >= 0);
        REQUIRE(b.curve[0].draw_probability <= 1);
        if (b.method == "ladder/rstate-full/handmade/bare") full = &b;
    }
    REQUIRE(full);
    REQUIRE(full->name == "ladder-rstate-full-handmade-s3");

    // rookie train's run of the same seed and games: the same exact figure.
    TrainingOptions o;
    o.episodes = 1000;
    o.seed = 3;
    o.name = "train-s3";
    store::Database db = store::open_for_writing(dir / "train.db");
    std::unique_ptr<Training> training;
    REQUIRE_FALSE(prepare_training(o, db, training));
    TaskContext context(dir / "train.db", true);
    training->make_task(context);
    training->run(never);
    const auto results = training->results();
    REQUIRE(results.at(0).greedy.mean == Approx(full->curve[0].mean_white_moves).margin(1e-9));

    // Again: nothing to do.
    done.clear();
    REQUIRE_FALSE(run_ladder(r, never, note, s));
    REQUIRE(s.skipped == 4);
    REQUIRE(s.trained == 0);
    REQUIRE(done.empty());
    // More games replace a run, two at a time, through the same first checkpoint; fewer games
    // then find it there.
    r.rungs = {"rstate-ractions"};
    r.games = 2000;
    r.jobs = 2;
    REQUIRE_FALSE(run_ladder(r, never, note, s));
    REQUIRE(s.trained == 2);
    r.games = 1000;
    REQUIRE_FALSE(run_ladder(r, never, note, s));
    REQUIRE(s.skipped == 2);
    REQUIRE(s.trained == 0);
    {
        auto again = store::open_for_reading(r.db);
        for (const auto& b : store::read_baselines(*again))
            if (b.method.starts_with("ladder/rstate-ractions/")) {
                REQUIRE(b.games == 2000);
                REQUIRE(b.curve.size() == 2);
                for (const auto& old : stored)
                    if (old.name == b.name)
                        REQUIRE(old.curve[0].mean_white_moves == b.curve[0].mean_white_moves);
            }
    }

    // The report's section from it.
    ReportInput in{.db = r.db, .dbs = {r.db}};
    ReportOutput out;
    ladder_report(in, out);
    REQUIRE_THAT(out.md, Catch::Contains("## The ablation ladder"));
    REQUIRE_THAT(out.md, Catch::Contains("| r-states x r-actions, hand-made order | 1 |"));
    REQUIRE_THAT(out.md, Catch::Contains("| the hand-made order (r-states x r-actions) |"));
    REQUIRE_THAT(out.md, !Catch::Contains("| positions x moves, no order |"));
    bool csv = false;
    for (const auto& f : out.files) csv |= f.name == "ladder.csv";
    REQUIRE(csv);
}

TEST_CASE("learners are compared by IQM and the probability of improvement, a draw the worst",
          "[ladder]") {
    rookie::testing::TempDir dir;
    const auto path = dir / "compare.db";
    auto run = [](std::string method, long long seed, double mean, double draw) {
        store::BaselineRun r;
        r.name = fmt::format("{}-s{}", method, seed);
        r.method = std::move(method);
        r.defender = "random";
        r.seed = seed;
        r.games = 1000;
        r.settings = "{}";
        r.curve.push_back(
            {.games = 1000, .mean_white_moves = mean, .draw_probability = draw, .seconds = 0.5});
        return r;
    };
    {
        auto db = store::open_for_writing(path);
        const double rookie[] = {9.0, 9.2, 9.4, 9.6};
        for (long long s = 1; s <= 4; ++s)
            store::save_baseline(db, run("ladder/rstate-full/handmade/bare", s, rookie[s - 1], 0));
        // rookie's own learner over positions x moves is no other learner.
        store::save_baseline(db, run("ladder/position-moves/none/bare", 1, 30.0, 0));
    }
    ReportInput in{.db = path, .dbs = {path}};
    ReportOutput alone;
    compare_report(in, alone);
    REQUIRE(alone.md.empty());  // nothing to compare it with
    {
        auto db = store::open_for_writing(path);
        // Seed 3 mates in 2.5 moves from the few starts it does not draw from: the worst run.
        const double ppo[] = {10.0, 10.5, 2.5, 11.0}, draws[] = {0, 0, 0.5, 0};
        for (long long s = 1; s <= 4; ++s)
            store::save_baseline(db, run("maskable-ppo/relational", s, ppo[s - 1], draws[s - 1]));
        store::save_baseline(db, run("dqn-tuned/relational", 7, 8.5, 0));
    }
    ReportOutput out;
    compare_report(in, out);
    REQUIRE_THAT(out.md, Catch::Contains("## Learners compared"));
    // The middle halves: 9.2 and 9.4; 10.5 and 11 (the drawing run sorts last).
    REQUIRE_THAT(out.md, Catch::Contains(
                             "| rookie's learner (model-based), hand-made order | 1-4 | 9.300 ["));
    REQUIRE_THAT(out.md, Catch::Contains("| MaskablePPO, relational view | 1-4 | 10.750 ["));
    REQUIRE_THAT(out.md, Catch::Contains("| MaskablePPO, relational view | 1.00 [1.00, 1.00] |"));
    REQUIRE_THAT(out.md, !Catch::Contains("| MaskablePPO, board view |"));
    REQUIRE_THAT(out.md, Catch::Contains("| DQN tuned, relational view | 7 | 8.500 ["));
    REQUIRE_THAT(out.md, Catch::Contains("| model-based over positions x moves | 1 | 30.000 ["));
    std::set<std::string> files;
    for (const auto& f : out.files) files.insert(f.name);
    REQUIRE(files.count("compare_iqm.svg"));
    REQUIRE(files.count("compare_profile_10000.svg"));
    REQUIRE(files.count("compare.csv"));
}
