#include "bench/train_bench.hpp"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "base/statistics.hpp"
#include "base/stopwatch.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/scratch.hpp"
#include "domains/krk/shield.hpp"
#include "experiments/rspace_refine.hpp"
#include "experiments/self_play.hpp"
#include "learner/train.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

// The n x n board's figures: tabulating its tables (6x6 and 10x10), and on 6x6 training games
// per second with them, the same learner and defender as the 8x8 figure.
std::vector<BenchFigure> sized_train_figures(int repeat, long games) {
    std::vector<BenchFigure> out;
    for (const int n : {6, 10}) {
        const sized::SizedTablebase tb = sized::build_sized_tablebase(n);
        const sized::SizedGraph graph(tb);
        const auto start = Clock::now();
        const krk::SizedKrkTables tables(graph, tb);
        out.push_back({fmt::format("tabulate r-states and r-actions of all {}x{} positions", n, n),
                       seconds_since(start) * 1e3, "ms", ""});
        if (n != 6) continue;
        learn::LearnerSettings set;
        set.schedule = learn::AlphaSchedule::Visits;
        std::vector<double> rate;
        for (int r = 0; r < repeat; ++r) {
            krk::SizedKrkTableDomain domain(Defender::Random, tables);
            learn::QTable q;
            learn::Rng rng(static_cast<std::uint64_t>(r + 1));
            const auto begin = Clock::now();
            static_cast<void>(learn::train(domain, q, set, rng, 0, games));
            rate.push_back(double(games) / seconds_since(begin));
        }
        out.push_back(
            {"KRK training games per second on 6x6, tables, one core", median(rate), "/s", ""});
    }
    return out;
}

// The learner that refines the r-space as it plays (`rookie rspace refine`, its default
// settings): the pool's predicates of every start, tabulated once, and a run of 5,000 games.
std::vector<BenchFigure> refined_figures(const krk::KrkTables& tables, int repeat) {
    const auto start = Clock::now();
    const std::vector<std::uint64_t> pool = pool_masks(tables);
    const double tabulate = seconds_since(start);
    RefineOptions o;
    o.games = {5000};
    std::vector<double> cpu;
    for (int r = 0; r < repeat; ++r)
        cpu.push_back(time_refined_learning(tables, pool, o, std::uint64_t(r + 1)).cpu_seconds);
    return {
        {"tabulate the candidate pool's 64 predicates of all positions", tabulate * 1e3, "ms", ""},
        {"a refined run of 5,000 games (rspace refine's defaults), CPU, one core", median(cpu), "s",
         "<= 10 s"}};
}

// The representation learned from scratch (`rookie rspace scratch`, its default settings): the
// pool's predicates of every afterstate, tabulated once, and a run of 5,000 games.
std::vector<BenchFigure> scratch_figures(const PositionGraph& graph, int repeat) {
    const auto start = Clock::now();
    const std::vector<std::uint64_t> pool = krk::black_pool_masks(graph);
    const double tabulate = seconds_since(start);
    std::vector<double> cpu;
    for (int r = 0; r < repeat; ++r) {
        krk::ScratchLearner<Position> learner(graph, pool, {}, std::uint64_t(r + 1));
        const double begun = thread_cpu_seconds();
        learner.play_until(5000);
        cpu.push_back(thread_cpu_seconds() - begun);
    }
    return {
        {"tabulate the pool's predicates of all black-to-move positions", tabulate * 1e3, "ms", ""},
        {"a run of 5,000 games learned from scratch (rspace scratch's defaults), CPU, one "
         "core",
         median(cpu), "s", ""}};
}

// Self-play (`rookie selfplay`, `train --self-play`): games a second with both sides learning
// (white's Q(lambda) and the model-based learner beside the defender over black's relations),
// and selfplay's default run (the repair schedule, 100,000 games), learning CPU.
std::vector<BenchFigure> self_play_figures(const krk::KrkTables& tables, int repeat) {
    const krk::DefenderTables view = krk::defender_tables(tables.graph());
    std::vector<BenchFigure> out;
    for (const learn::Method method : {learn::Method::QLambda, learn::Method::Model}) {
        const long games = method == learn::Method::Model ? 10'000 : 50'000;
        std::vector<double> rate;
        for (int r = 0; r < repeat; ++r) {
            krk::KrkTableDomain domain(Defender::Random, tables);
            krk::LearnedDefender black(view, {});
            domain.set_learned_defender(&black);
            const learn::LearnerSettings set = white_settings(method);
            learn::QTable q(set.q0, learn::ActionOrder(set.order));
            std::optional<learn::RModel> model;
            learn::Rng rng(static_cast<std::uint64_t>(r + 1));
            const double begun = thread_cpu_seconds();
            static_cast<void>(learn::train(domain, q, set, rng, 0, games, {}, &model));
            rate.push_back(double(games) / (thread_cpu_seconds() - begun));
        }
        out.push_back({fmt::format("self-play games per second, both sides learning (white {}, "
                                   "the defender over its relations), CPU, one core",
                                   learn::to_string(method)),
                       median(rate), "/s", method == learn::Method::QLambda ? ">= 50000 /s" : ""});
    }
    SelfPlayOptions o;
    o.database = std::filesystem::temp_directory_path() / "rookie-bench-none.db";
    o.seeds = {1};
    o.games = {100'000};
    o.schedule = SelfPlaySchedule::Repair;
    o.white_games = 10'000;
    o.block = 5'000;
    o.threads = 1;
    o.quiet = true;
    SelfPlayReport report;
    if (!self_play(o, report))
        out.push_back(
            {"selfplay's default run (100,000 games: 10,000 of self-play, then repair), "
             "learning CPU, one core",
             report.runs.front().points.back().cpu_seconds, "s", ""});
    return out;
}

}  // namespace

std::vector<BenchFigure> run_train_bench(int repeat) {
    const Tablebase tb = build_tablebase();
    const PositionGraph graph(tb);
    auto start = Clock::now();
    const krk::KrkTables tables(graph, tb);
    const double tabulate = seconds_since(start);

    learn::LearnerSettings set;
    set.schedule = learn::AlphaSchedule::Visits;
    std::vector<double> fast, against_optimal, ratio, slow, proof, shielded;
    // Seconds for `Games` training games against a defender, with the tables, into q.
    constexpr long Games = 50'000;
    auto time_training = [&](Defender defender, learn::QTable& q, learn::Rng& rng) {
        krk::KrkTableDomain domain(defender, tables);
        const auto begin = Clock::now();
        static_cast<void>(learn::train(domain, q, set, rng, 0, Games));
        return seconds_since(begin);
    };
    for (int r = 0; r < repeat; ++r) {
        learn::QTable q, q_optimal;
        learn::Rng rng(static_cast<std::uint64_t>(r + 1)), rng_optimal(rng);
        const double random_time = time_training(Defender::Random, q, rng);
        fast.push_back(double(Games) / random_time);
        // The same games against the optimal defender (the tablebase's longest resistance,
        // tabulated like the random king's replies, so that a move costs the same).
        const double optimal_time = time_training(Defender::Optimal, q_optimal, rng_optimal);
        against_optimal.push_back(double(Games) / optimal_time);
        ratio.push_back(optimal_time / random_time);

        start = Clock::now();
        const krk::Certificate certificate(tables);
        proof.push_back(seconds_since(start) * 1e3);
        const krk::Shield shield(tables, certificate, krk::learned_choices(q, tables));
        start = Clock::now();
        static_cast<void>(krk::evaluate_shielded(shield, Defender::Optimal));
        shielded.push_back(seconds_since(start) * 1e3);

        constexpr long SlowGames = 1'000;
        krk::KrkDomain direct(Defender::Random, tb);
        learn::QTable q2;
        start = Clock::now();
        static_cast<void>(learn::train(direct, q2, set, rng, 0, SlowGames));
        slow.push_back(double(SlowGames) / seconds_since(start));
    }
    std::vector<BenchFigure> out = {
        {"tabulate r-states and r-actions of all positions", tabulate * 1e3, "ms", ""},
        {"KRK training games per second, tables, one core", median(fast), "/s", ">= 100000 /s"},
        {"the same against the optimal defender", median(against_optimal), "/s", ">= 100000 /s"},
        {"training time, optimal defender / random king", median(ratio), "x", "<= about 2"},
        {"the shield's proof (hand-made bound of every start)", median(proof), "ms", ""},
        {"exact evaluation under the progress shield, optimal defender", median(shielded), "ms",
         ""},
        {"KRK training games per second, relations computed each step", median(slow), "/s", ""}};
    for (BenchFigure& f : refined_figures(tables, repeat)) out.push_back(std::move(f));
    for (BenchFigure& f : scratch_figures(graph, repeat)) out.push_back(std::move(f));
    for (BenchFigure& f : self_play_figures(tables, repeat)) out.push_back(std::move(f));
    for (BenchFigure& f : sized_train_figures(repeat, Games)) out.push_back(std::move(f));
    return out;
}

}  // namespace rookie
