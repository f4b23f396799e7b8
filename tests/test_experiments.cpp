// experiments/: the registry's parsing and stored environments, and the analysis the commands
// share (settling, summaries, curves across runs, experiments), checked on small hand-made
// inputs.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "base/number_list.hpp"
#include "experiments/analysis.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/rspace_scratch.hpp"
#include "ractions/ractions.hpp"
#include "store/database.hpp"
#include "store/schema.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;

namespace {

store::CurveRow point(long episode, std::optional<double> greedy, double steps = 10) {
    return {episode, steps, 0, 1, 20, 1, greedy, greedy ? std::optional(1.0) : std::nullopt};
}

store::StoredPolicy run(std::string name, std::string experiment, std::uint64_t seed,
                        std::vector<store::CurveRow> curve) {
    store::StoredPolicy p;
    p.info.name = std::move(name);
    p.info.experiment = std::move(experiment);
    p.info.seed = seed;
    p.curve = std::move(curve);
    return p;
}

}  // namespace

TEST_CASE("a run settles at the first point from which it stays within the tolerance",
          "[experiments]") {
    const std::vector<store::CurveRow> curve = {point(10, 20.0), point(20, 10.1),
                                                point(30, 11.0), point(40, std::nullopt),
                                                point(50, 10.0), point(60, 10.19)};
    REQUIRE(settles_within(curve, 10.0, 0.02) == 50);  // 11.0 at 30 breaks the first stretch
    REQUIRE(settles_within(curve, 10.0, 0.0) == std::nullopt);  // 10.19 at the end is above
    REQUIRE(settles_within(curve, 20.0, 0.0) == 10);            // every point is at or below 20
    REQUIRE(settles_within({}, 10.0, 0.02) == std::nullopt);
}

TEST_CASE("the settling summary gives the median, the largest and the runs that never did",
          "[experiments]") {
    const SettleSummary s = summarize({40, std::nullopt, 20, 70, 30});
    REQUIRE(s.median == 40);
    REQUIRE(s.max == 70);
    REQUIRE(s.never == 1);
    REQUIRE(s.runs == 5);
    REQUIRE(to_text(s) == "median 40, at most 70 (1 of 5 runs never)");
    REQUIRE(to_text(summarize({5})) == "median 5, at most 5");
    REQUIRE(to_text(summarize({std::nullopt, std::nullopt})) == "not reached");
    // One median in the tree: an even count takes the mean of the middle pair, and a run that
    // never settled is the slowest, so the median is "not reached" once half of them never did.
    REQUIRE(summarize({10, 20}).median == 15);
    REQUIRE(to_text(summarize({10, std::nullopt})) == "not reached");
    REQUIRE(summarize({10, 30, std::nullopt}).median == 30);
}

TEST_CASE(
    "the default experiment is the name without its seed or run number, in C++ and in "
    "the SQL of migration 3 to 4",
    "[experiments]") {
    const std::pair<const char*, const char*> names[] = {
        {"demo-visits-s2", "demo-visits"},
        {"demo-grid-17", "demo-grid"},
        {"grid-5x5-s1-3", "grid-5x5-s1"},
        {"best-random", "best-random"},
        {"12", "12"},
        {"run-S2", "run-S2"},  // only a lower-case s marks a seed
        {"x2", "x2"},
        {"-s3", ""},
        {"", ""},
    };
    rookie::testing::TempDir dir;
    store::Database db(dir / "e.db", store::OpenMode::ReadWriteCreate);
    db.exec("CREATE TABLE policy (name TEXT)");
    for (const auto& [name, want] : names) {
        INFO(name);
        REQUIRE(default_experiment(name) == want);
        db.exec("DELETE FROM policy");
        auto insert = db.prepare("INSERT INTO policy (name) VALUES (?)");
        insert.bind(1, std::string_view(name)).run();
        auto s =
            db.prepare(std::string("SELECT ") + store::detail::ExperimentFromV3 + " FROM policy");
        REQUIRE(s.step());
        REQUIRE(s.column_text(0) == want);
    }
}

TEST_CASE("runs are grouped by their experiment column, and curves taken across them",
          "[experiments]") {
    std::vector<store::StoredPolicy> policies = {
        run("b-2", "b", 2, {point(10, 4.0), point(20, 2.0)}),
        run("other", "b", 1, {point(10, 6.0), point(20, 4.0), point(30, 3.0)}),
        run("a-s1", "", 1, {point(10, 1.0)}),
    };
    const auto experiments = group_by_experiment(policies);
    REQUIRE(experiments.size() == 2);
    REQUIRE(experiments[0].name == "a");  // no column: the default from the name
    REQUIRE(experiments[1].name == "b");
    REQUIRE(experiments[1].runs[0].info.name == "other");  // by seed
    const CurveAcross g = across(experiments[1], CurveValue::Greedy);
    REQUIRE(g.x == std::vector<double>{10, 20});  // 30: only one run has it
    REQUIRE(g.mean == std::vector<double>{5.0, 3.0});
    REQUIRE(g.lo == std::vector<double>{4.0, 2.0});
    REQUIRE(g.hi == std::vector<double>{6.0, 4.0});
    REQUIRE(across(experiments[1], CurveValue::Exploring).mean == std::vector<double>{10, 10});
    REQUIRE(final_greedy_mean(experiments[1]) == Approx(2.5));  // (2 + 3) / 2
}

TEST_CASE("the generator's state round-trips as text", "[experiments]") {
    learn::Rng rng(7);
    for (int i = 0; i < 100; ++i) static_cast<void>(rng());
    learn::Rng back;
    REQUIRE(restore_rng(rng_state(rng), back));
    REQUIRE(back() == rng());
    REQUIRE_FALSE(restore_rng("not a state", back));
    REQUIRE_FALSE(restore_rng("", back));
}

TEST_CASE(
    "environments parse with defaults, refuse bad options, and round-trip through a "
    "policy row",
    "[experiments]") {
    const DomainSpec& krk = spec_of(DomainId::Krk);
    const DomainSpec& grid = spec_of(DomainId::Grid);
    const DomainSpec& taxi = spec_of(DomainId::Taxi);
    REQUIRE(find_domain("krk") == &krk);
    REQUIRE(find_domain("chess") == nullptr);
    REQUIRE(krk.parse_environment({})->defender == Defender::Random);
    REQUIRE(grid.parse_environment({})->label() == "5x5");
    REQUIRE(taxi.parse_environment({})->label() == "classic");
    REQUIRE(krk.parse_environment({.defender = "optimal"})->defender == Defender::Optimal);
    REQUIRE_THAT(krk.parse_environment({.defender = "strong"}).error(),
                 Catch::Contains("unknown defender 'strong'"));
    REQUIRE_THAT(grid.parse_environment({.size = "0x5"}).error(), Catch::Contains("0x5"));
    REQUIRE_THAT(grid.parse_environment({.size = "1000x1000", .flat = true}).error(),
                 Catch::Contains("keeps a table over every state"));
    REQUIRE_THAT(taxi.parse_environment({.variant = "huge"}).error(), Catch::Contains("huge"));

    // KRK's --size is the board: N or NxN.
    const Environment twelve = *krk.parse_environment({.size = "12"});
    REQUIRE(twelve.board_size == 12);
    REQUIRE(twelve.label() == "random-12x12");
    REQUIRE(krk.parse_environment({.size = "5x5"})->board_size == 5);
    REQUIRE(krk.parse_environment({})->board_size == 8);
    for (const char* bad : {"17", "2", "5x6", "x", "12x", "1e1"})
        REQUIRE_THAT(krk.parse_environment({.size = bad}).error(),
                     Catch::Contains("is not N or NxN with N from 3 to 16"));
    store::PolicyRow on_twelve;
    on_twelve.name = "p";
    set_environment(on_twelve, twelve);
    REQUIRE(on_twelve.environment == R"({"defender":"random","size":"12"})");
    REQUIRE(*environment_of(on_twelve) == twelve);
    REQUIRE(default_policy_name(twelve, 4) == "krk-random-12x12-s4");

    REQUIRE(misplaced_option(grid, {"--size"}) == std::nullopt);
    REQUIRE(misplaced_option(taxi, {"--size"}) == "--size applies to --domain krk or grid");
    REQUIRE(misplaced_option(grid, {"--baseline"}) == std::nullopt);
    REQUIRE(misplaced_option(grid, {"--defender"}) == "--defender applies to --domain krk");
    REQUIRE(misplaced_option(krk, {"--variant"}) == "--variant applies to --domain taxi");

    for (const EnvironmentOptions& o :
         {EnvironmentOptions{.defender = "optimal"}, EnvironmentOptions{.size = "7x3"},
          EnvironmentOptions{.size = "7x3", .flat = true},
          EnvironmentOptions{.variant = "modified"}}) {
        const DomainSpec& spec = o.defender ? krk : o.size ? grid : taxi;
        const Environment env = *spec.parse_environment(o);
        INFO(env.label());
        TaskContext none("", true);
        store::PolicyRow row;
        if (env.domain == DomainId::Krk) {
            row = krk_policy_row({"p", "", 1, 0}, env.defender, {});
        } else {
            const auto task = spec.make_task(env, none);
            row = policy_row({"p", "", 1, 0}, env, task->rspace(), task->rspace_hash(), {});
            REQUIRE(task->rspace_hash() == spec.rspace_hash(env));
        }
        REQUIRE(row.domain == spec.name);
        REQUIRE(*environment_of(row) == env);
        REQUIRE(current_rspace_hash(row) == row.rspace_hash);
        REQUIRE(current_rspace(row));
        // An earlier text of the same r-space is current for KRK only; another hash is not.
        store::PolicyRow earlier = row;
        earlier.rspace_hash = "ebf6b1904fb2dbd1";
        REQUIRE(current_rspace(earlier) == (env.domain == DomainId::Krk));
        earlier.rspace_hash = "feedfacefeedface";
        REQUIRE_FALSE(current_rspace(earlier));
    }
    store::PolicyRow unknown;
    unknown.name = "u";
    unknown.domain = "chess";
    REQUIRE_THAT(environment_of(unknown).error(), Catch::Contains("'chess'"));
    REQUIRE(current_rspace_hash(unknown).empty());
    REQUIRE_FALSE(current_rspace(unknown));
}

TEST_CASE("the r-spaces keep their version hashes, which stored policies carry", "[experiments]") {
    // A changed relation or r-action changes its hash on purpose (stored policies are then
    // refused); a refactor must not.
    REQUIRE(spec_of(DomainId::Krk).rspace_hash({}) == krk::rspace_hash());
    Environment grid;
    grid.domain = DomainId::Grid;
    grid.width = grid.height = 5;
    REQUIRE(spec_of(DomainId::Grid).rspace_hash(grid) == "5b9a3287854890a7");
    Environment taxi;
    taxi.domain = DomainId::Taxi;
    taxi.variant = "classic";
    REQUIRE(spec_of(DomainId::Taxi).rspace_hash(taxi) == "c525f8f0ca993911");
    // The relational hash does not depend on the environment (a policy transfers); the flat
    // one does.
    taxi.variant = "modified";
    REQUIRE(spec_of(DomainId::Taxi).rspace_hash(taxi) == "c525f8f0ca993911");
    taxi.flat = true;
    const std::string modified_flat = spec_of(DomainId::Taxi).rspace_hash(taxi);
    taxi.variant = "classic";
    REQUIRE(spec_of(DomainId::Taxi).rspace_hash(taxi) != modified_flat);
}

TEST_CASE("seeds are summarised by the mean, a bootstrap interval, the IQM and the worst",
          "[experiments]") {
    const SeedSummary same = summarize_seeds({3, 3, 3});
    REQUIRE(same.mean == 3);
    REQUIRE(same.lo == 3);
    REQUIRE(same.hi == 3);
    REQUIRE(same.iqm == 3);
    const SeedSummary s = summarize_seeds({1, 2, 3, 4, 5, 6, 7, 100});
    REQUIRE(s.n == 8);
    REQUIRE(s.mean == Approx(128.0 / 8));
    REQUIRE(s.worst == 100);
    REQUIRE(s.iqm == Approx((3 + 4 + 5 + 6) / 4.0));  // the middle half, the outlier left out
    REQUIRE(s.lo < s.mean);
    REQUIRE(s.hi > s.mean);
    REQUIRE(s.lo >= 1);
    REQUIRE(s.hi <= 100);
    // Ten seeds of a normal spread: the interval is about the mean +- 1.96 sd / sqrt(10).
    std::vector<double> v;
    for (int k = 0; k < 10; ++k) v.push_back(10 + (k - 4.5) * 0.2);
    const SeedSummary t = summarize_seeds(v);
    REQUIRE(t.mean == Approx(10));
    REQUIRE(t.hi - t.lo == Approx(2 * 1.96 * 0.575 / std::sqrt(10.0)).epsilon(0.25));
    REQUIRE(summarize_seeds({}).n == 0);
}

TEST_CASE("the IQM weighs the quartiles' shares in, and a drawing run counts as the worst",
          "[experiments]") {
    // n = 6: the middle half is 3 values, the 2nd and 5th weighted 1/2.
    REQUIRE(interquartile_mean({1, 2, 3, 4, 5, 60}) == Approx((0.5 * 2 + 3 + 4 + 0.5 * 5) / 3));
    REQUIRE(interquartile_mean({}) == 0);
    const double inf = std::numeric_limits<double>::infinity();
    REQUIRE(interquartile_mean({1, 2, 3, inf}) == Approx(2.5));  // the worst run is cut off
    REQUIRE(std::isinf(interquartile_mean({1, inf, inf, inf})));
    const Estimate e = iqm_interval({8.1, 8.3, 8.2, 8.6, 8.4, 8.0, 8.5, 8.2, 8.3, 8.4});
    REQUIRE(e.n == 10);
    REQUIRE(e.lo <= e.value);
    REQUIRE(e.value <= e.hi);
    REQUIRE(e.lo >= 8.0);
    REQUIRE(e.hi <= 8.6);
    REQUIRE(e.hi - e.lo > 0);
}

TEST_CASE("the probability of improvement is the share of pairs the first sample wins",
          "[experiments]") {
    const Estimate all = probability_of_improvement({1, 2}, {3, 4, 5});
    REQUIRE(all.value == 1.0);
    REQUIRE(all.lo == 1.0);  // every resample: still every pair won
    REQUIRE(probability_of_improvement({3, 4, 5}, {1, 2}).value == 0.0);
    // 2 < 3 (won), 2 == 2 (half), 4 > 3 and 4 > 2 (lost): 1.5 of 4 pairs.
    REQUIRE(probability_of_improvement({2, 4}, {3, 2}).value == Approx(1.5 / 4));
    const double inf = std::numeric_limits<double>::infinity();
    REQUIRE(probability_of_improvement({9, 9}, {inf, 8}).value == Approx(0.5));
    const Estimate mixed = probability_of_improvement({1, 3, 5, 7}, {2, 4, 6, 8});
    REQUIRE(mixed.value == Approx(10.0 / 16));
    REQUIRE(mixed.lo < mixed.value);
    REQUIRE(mixed.hi > mixed.value);
    REQUIRE(std::isnan(probability_of_improvement({}, {1}).value));
}

TEST_CASE("a prior round-trips through its text, and bad text is refused", "[experiments]") {
    REQUIRE(prior_text({}) == "handmade");
    REQUIRE(parse_prior("handmade") == std::vector<int>{});
    REQUIRE(parse_prior("") == std::vector<int>{});  // a schema-4 row: the r-actions' order
    const auto order = shuffled_order(27, 101);
    REQUIRE(order.size() == 27);
    REQUIRE(order != shuffled_order(27, 102));
    REQUIRE(order == shuffled_order(27, 101));
    REQUIRE(parse_prior(prior_text(order)) == order);
    for (const char* bad : {"shuffled:", "shuffled:1,1", "shuffled:1,x", "shuffled:64", "random"})
        REQUIRE_FALSE(parse_prior(bad).has_value());
}

TEST_CASE("lists of numbers are ranges, lists or both, within their bounds", "[experiments]") {
    using V = std::vector<std::uint64_t>;
    REQUIRE(parse_number_list("101-104", 0, 1000) == V{101, 102, 103, 104});
    REQUIRE(parse_number_list("4,8,12", 3, 16) == V{4, 8, 12});
    REQUIRE(parse_number_list("1-3,7", 0, 10) == V{1, 2, 3, 7});
    REQUIRE(parse_number_list("5-5", 0, 10) == V{5});
    for (const char* bad : {"", ",", "3,", "-3", "3-", "4-2", "a", "3-x", "1.5", "17", "2", "4,17",
                            " 4", "4 ", "1-3-5"})
        REQUIRE_FALSE(parse_number_list(bad, 3, 16));
    REQUIRE(parse_number_list("0-99999", 0, 1'000'000)->size() == 100'000);
    REQUIRE_FALSE(parse_number_list("0-100000", 0, 1'000'000));  // more than 100,000 numbers
    REQUIRE_FALSE(parse_number_list("0-60000,0-60000", 0, 1'000'000));
    REQUIRE_FALSE(parse_number_list("99999999999999999999", 0, ~std::uint64_t{0}));
}

TEST_CASE("the rank correlation is Spearman's, ties at their mean rank", "[experiments]") {
    CHECK(rank_correlation({1, 2, 3, 4}, {10, 20, 30, 400}) == Approx(1.0));
    CHECK(rank_correlation({1, 2, 3, 4}, {4, 3, 2, 1}) == Approx(-1.0));
    // Ranks (1.5, 1.5, 3) against (1, 2, 3): 1.5 / sqrt(1.5 * 2).
    CHECK(rank_correlation({1, 1, 2}, {1, 2, 3}) == Approx(1.5 / std::sqrt(3.0)));
    CHECK(std::isnan(rank_correlation({1, 1, 1}, {1, 2, 3})));  // one distinct value
    CHECK(std::isnan(rank_correlation({1}, {2})));
    CHECK(std::isnan(rank_correlation({1, 2}, {1, 2, 3})));  // sizes differ
}

TEST_CASE("a representation learned from scratch round-trips as text, and damaged text is refused",
          "[learner]") {
    krk::ScratchPolicy p;
    p.tree.split(1, 5);
    p.tree.split(3, 63);
    p.value = {{2, 4.5}, {6, 0.0}, {7, 50.0}};
    const std::string text = representation_text(p);
    const auto back = parse_representation(text);
    REQUIRE(back);
    CHECK(back->tree.nodes() == p.tree.nodes());
    CHECK(back->value == p.value);
    for (const char* bad :
         {"", "[]", "{\"nodes\":[]}", "{\"nodes\":[[1,64]],\"values\":[]}",
          "{\"nodes\":[[0,1]],\"values\":[]}", "{\"nodes\":[[1,-1]],\"values\":[]}",
          "{\"nodes\":[],\"values\":[[2,51]]}", "{\"nodes\":[],\"values\":[[2,\"x\"]]}",
          "{\"nodes\":[[1,2.5]],\"values\":[]}", "{\"nodes\":[[1099511627776,2]],\"values\":[]}"}) {
        INFO(bad);
        CHECK_FALSE(parse_representation(bad));
    }
}
