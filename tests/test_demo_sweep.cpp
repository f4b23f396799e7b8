// The demo and sweep services (experiments/demo.hpp, experiments/sweep.hpp) called as a server
// or the Python module would, without the command line: the sweep's plan, survey and runner,
// the deep-RL baseline's JSON, the demo's report list and summary. The commands themselves are
// run end to end in test_cli and test_robustness.

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include <fmt/format.h>

#include "experiments/demo.hpp"
#include "experiments/sweep.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;

namespace {

SweepPlan plan_of(const SweepRequest& r) {
    SweepPlan plan;
    const auto refused = plan_sweep(r, plan);
    INFO((refused ? refused->message : ""));
    REQUIRE_FALSE(refused);
    return plan;
}

// The value after `flag` in a job's command line ("" when the flag is not there).
std::string flag_value(const SweepJob& j, std::string_view flag) {
    const auto at = std::find(j.argv.begin(), j.argv.end(), flag);
    return at == j.argv.end() || at + 1 == j.argv.end() ? "" : *(at + 1);
}

}  // namespace

TEST_CASE("a sweep's plan is the product of methods, priors, parameters and seeds",
          "[demo_sweep]") {
    const SweepPlan plan = plan_of({.domain = "grid",
                                    .methods = {"q", "qlambda"},
                                    .priors = {"handmade", "shuffled"},
                                    .params = {"epsilon=0.1,0.2"},
                                    .seeds = "3-5",
                                    .episodes = 20,
                                    .db_dir = "runs"});
    REQUIRE(plan.jobs.size() == 2 * 2 * 2 * 3);
    REQUIRE(plan.episodes == 20);
    // Method, then prior, then the parameter's values, then the seed.
    REQUIRE(plan.jobs.front().name == "grid-q-handmade-epsilon0.1-s3");
    REQUIRE(plan.jobs[1].name == "grid-q-handmade-epsilon0.1-s4");
    REQUIRE(plan.jobs[3].name == "grid-q-handmade-epsilon0.2-s3");
    const SweepJob& last = plan.jobs.back();
    REQUIRE(last.name == "grid-qlambda-shuffled-epsilon0.2-s5");
    REQUIRE(last.experiment == "grid-qlambda-shuffled-epsilon0.2");
    REQUIRE(last.db == std::filesystem::path("runs") / (last.name + ".db"));
    REQUIRE(last.log == std::filesystem::path("runs") / (last.name + ".log"));
    REQUIRE(last.argv[1] == "train");
    REQUIRE(flag_value(last, "--seed") == "5");
    REQUIRE(flag_value(last, "--epsilon") == "0.2");
    REQUIRE(flag_value(last, "--episodes") == "20");
    REQUIRE_THAT(shell_command(last), Catch::Contains(" train --no-progress --db runs/" +
                                                      last.name + ".db --domain grid"));
}

TEST_CASE("a sweep's default method is train's, one-step for the flat baseline", "[demo_sweep]") {
    const SweepPlan krk = plan_of({.seeds = "1"});
    REQUIRE(krk.jobs.size() == 1);
    REQUIRE(flag_value(krk.jobs[0], "--method") ==
            learn::to_string(spec_of(DomainId::Krk).train.method));
    REQUIRE(krk.episodes == spec_of(DomainId::Krk).train.episodes);
    const SweepPlan flat = plan_of({.domain = "taxi", .seeds = "1,4", .baseline = "flat"});
    REQUIRE(flat.jobs.size() == 2);
    REQUIRE(flat.jobs[1].name == "taxi-q-handmade-flat-s4");
    REQUIRE(flag_value(flat.jobs[1], "--baseline") == "flat");
}

TEST_CASE("a sweep refuses a bad grid with a one-line reason", "[demo_sweep]") {
    const std::pair<SweepRequest, std::string> bad[] = {
        {{.domain = "chess"}, "unknown domain 'chess'"},
        {{.seeds = "5-3"}, "--seeds '5-3'"},
        {{.params = {"tau=1"}}, "NAME one of epsilon, gamma"},
        {{.params = {"epsilon=0.1,"}}, "--param epsilon: '' is not a number in [0, 1]"},
        {{.domain = "grid", .defender = "optimal"}, "--defender applies to --domain krk"},
        {{.baseline = "flat"}, "--baseline flat is for the grid and taxi domains, not krk"},
    };
    for (const auto& [request, message] : bad) {
        SweepPlan plan;
        const auto refused = plan_sweep(request, plan);
        REQUIRE(refused);
        CAPTURE(refused->message);
        REQUIRE(refused->kind == Refusal::Kind::Usage);
        REQUIRE_THAT(refused->message, Catch::Contains(message));
        REQUIRE(refused->message.find('\n') == std::string::npos);
    }
}

TEST_CASE("a sweep's survey makes the directory and leaves a foreign file alone", "[demo_sweep]") {
    rookie::testing::TempDir dir;
    const SweepPlan plan =
        plan_of({.domain = "grid", .seeds = "1-3", .db_dir = (dir / "runs").string()});
    SweepSurvey survey;
    REQUIRE_FALSE(survey_sweep(plan, survey));
    REQUIRE(std::filesystem::is_directory(dir / "runs"));
    REQUIRE(survey.todo.size() == 3);
    std::ofstream(plan.jobs[1].db) << "not a database";
    REQUIRE_FALSE(survey_sweep(plan, survey));
    REQUIRE(survey.todo.size() == 2);
    REQUIRE(survey.finished == 0);
    REQUIRE(survey.unfinished.size() == 1);
    REQUIRE(survey.unfinished[0].job == &plan.jobs[1]);
    REQUIRE_FALSE(survey.unfinished[0].episodes);  // it holds no such run
    REQUIRE(rookie::testing::read_file(plan.jobs[1].db) == "not a database");

    std::ofstream(dir / "file") << "x";
    const SweepPlan blocked = plan_of({.domain = "grid", .db_dir = (dir / "file").string()});
    const auto refused = survey_sweep(blocked, survey);
    REQUIRE(refused);
    REQUIRE(refused->kind == Refusal::Kind::Data);
    REQUIRE_THAT(refused->message, Catch::Contains("cannot create the directory"));
}

TEST_CASE("a sweep's runner runs its jobs and removes a failed run's database", "[demo_sweep]") {
    rookie::testing::TempDir dir;
    SweepPlan plan{.jobs = {}, .db_dir = dir.path(), .parallel = 2};
    for (const char* status : {"0", "3", "0"}) {
        SweepJob j;
        j.name = fmt::format("run{}", plan.jobs.size());
        j.db = dir / (j.name + ".db");
        j.log = dir / (j.name + ".log");
        j.argv = {"/bin/sh", "-c",
                  fmt::format("echo {} > '{}'; exit {}", j.name, j.db.string(), status)};
        plan.jobs.push_back(std::move(j));
    }
    std::vector<const SweepJob*> todo;
    for (const auto& j : plan.jobs) todo.push_back(&j);
    std::vector<std::string> ended;
    const int failed = run_sweep_jobs(
        plan, todo, [] { return false; },
        [&](const FinishedJob& f) {
            REQUIRE(f.total == 3);
            REQUIRE(f.finished == ended.size() + 1);
            REQUIRE_FALSE(f.stopped);
            ended.push_back(f.job->name);
        });
    REQUIRE(failed == 1);
    REQUIRE(ended.size() == 3);
    REQUIRE(std::filesystem::exists(dir / "run0.db"));
    REQUIRE_FALSE(std::filesystem::exists(dir / "run1.db"));  // failed: no half-written result
    REQUIRE(std::filesystem::exists(dir / "run2.db"));
}

TEST_CASE("a stopped sweep's runner starts nothing", "[demo_sweep]") {
    rookie::testing::TempDir dir;
    const SweepPlan plan =
        plan_of({.domain = "grid", .seeds = "1-2", .db_dir = dir.path().string()});
    std::vector<const SweepJob*> todo;
    for (const auto& j : plan.jobs) todo.push_back(&j);
    int ended = 0;
    REQUIRE(run_sweep_jobs(
                plan, todo, [] { return true; }, [&](const FinishedJob&) { ++ended; }) == 0);
    REQUIRE(ended == 0);
    REQUIRE(std::filesystem::is_empty(dir.path()));
}

TEST_CASE("the deep-RL baseline's figures are read from a run's JSON line", "[demo_sweep]") {
    const auto run =
        read_dqn_run(7, R"({"exact_mean_white_moves": 11.5, "draw_probability": 0.0, "seconds": 2.5,
              "curve": [{"games": 500, "exact_mean_white_moves": null, "draw_probability": 1.0,
                         "forced_draw_starts": 9, "mates": 0},
                        {"games": 1000, "exact_mean_white_moves": 9.5,
                         "draw_probability": 0.0005, "forced_draw_starts": 2, "mates": 7}]})");
    REQUIRE(run);
    REQUIRE(run->seed == 7);
    REQUIRE(run->mean == 11.5);
    REQUIRE(run->seconds == 2.5);
    REQUIRE(run->looping == 2);  // the last checkpoint's
    REQUIRE(run->mates == 7);
    // 9.5 moves reaches 12.07 and 10 at 1,000 games, not 9 or 8.
    REQUIRE(run->reached == std::array<std::optional<long>, 4>{1000, 1000, {}, {}});

    const auto bad = read_dqn_run(7, "{not json");
    REQUIRE_FALSE(bad);
    REQUIRE_THAT(bad.error(), Catch::StartsWith("python3 -m rookie.dqn --seed 7: unreadable JSON"));
}

TEST_CASE("the demo's report compares its KRK runs, the best r-space policy and a 6x6 run",
          "[demo_sweep]") {
    const auto policies = demo_report_policies();
    REQUIRE(policies.size() == 3 * 20 + 2);
    REQUIRE(policies.front() == "demo-constant-s101");
    REQUIRE(policies[19] == "demo-constant-s120");
    REQUIRE(policies[59] == "demo-model-s120");
    REQUIRE(policies[60] == "best-random");
    REQUIRE(policies.back() == "demo-6x6-s101");
}

TEST_CASE("the demo's summary prints every section beside the paper's figures", "[demo_sweep]") {
    DemoSummary s;
    s.db = "somewhere.db";
    s.krk[learn::AlphaSchedule::Constant] = {.mean = 12.5};
    s.krk[learn::AlphaSchedule::Visits] = {.mean = 10.75};
    s.best_rspace = 7.75;
    s.scratch = {.mean = 6.25};
    s.scratch_draw = 0.0005;
    s.selfplay = {.mean = 10.5};
    s.selfplay_optimal = 27.25;
    s.dqn.skipped = "not asked for";
    s.transfer = {Assessment{.mean = 13.5, .success = 0.75}};
    const std::string text = render_demo_summary(s);
    for (const char* part :
         {"\nrookie demo: the paper's experiments, exact figures (KRK: all 175,168 starts)\n\n",
          "    hand-made strategy ", " 14.646\n", "12.500 [0.000, 0.000]    12.07\n",
          "  learning loss: Q(lambda) (1/n) - best r-space found", " 3.0000        -\n",
          "  learned from scratch (pool, afterstates), 5,000 games", "6.250 [0.000, 0.000]",
          "0.00050 / 0.00 s", "  self-play, repaired, 100,000 games, bare: most looping starts",
          "10.500 [0.000, 0.000]", "(mean of the seeds' means)", "27.25        -\n",
          "    not run: not asked for", "  Grid, 35 runs on 5 x 5:", " 0.7500        -\n",
          "reports/demo/report.md. The policies are in 'somewhere.db'",
          "--policy best-random, rookie eval --domain taxi"})
        REQUIRE_THAT(text, Catch::Contains(part));
    // Every line of the table is aligned: what (58), rookie (24) and the paper's (8).
    REQUIRE_THAT(text,
                 Catch::Contains(fmt::format("  {:<58} {:>24} {:>8}\n", "", "rookie", "paper")));
}
