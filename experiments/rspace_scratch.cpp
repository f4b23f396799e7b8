#include "experiments/rspace_scratch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "base/stopwatch.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/tablebase_source.hpp"
#include "relations/pool.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

ScratchFigure figure_of(const ExactEvaluation& e) {
    return {.mean = e.forced_draw_starts ? Infinite : e.mean_white_moves,
            .draw_probability = e.draw_probability_mean,
            .forced_draw_starts = long(e.forced_draw_starts)};
}

template <class Graph>
ScratchFigure exact_on(const Graph& g, std::span<const std::uint64_t> pool,
                       const krk::ScratchPolicy& learned, Defender defender = Defender::Random) {
    const ExactEvaluation e = evaluate_exact(g, krk::scratch_move_policy(g, pool, learned),
                                             defender, PolicySymmetry::Symmetric);
    ScratchFigure f = figure_of(e);
    if (defender == Defender::Optimal) f.mean = e.mean_white_moves;  // over the others
    return f;
}

// One run on board g: the exact figures at each checkpoint; the final policy into `learned`.
template <class P, class Graph>
ScratchRun run(const Graph& g, std::span<const std::uint64_t> pool, const ScratchOptions& o,
               std::uint64_t seed, krk::ScratchPolicy& learned) {
    ScratchRun out{.seed = seed};
    krk::ScratchLearner<P> learner(g, pool, o.settings, seed);
    double cpu = 0;
    for (const long mark : o.games) {
        const double begun = thread_cpu_seconds();
        learner.play_until(mark);
        cpu += thread_cpu_seconds() - begun;
        out.cpu_seconds.push_back(cpu);
        out.exact.push_back(exact_on(g, pool, learner.policy()));
        out.leaves.push_back(learner.leaves_reached());
        out.splits.push_back(long(learner.tree().splits()));
    }
    learned = learner.policy();
    out.against_optimal = exact_on(g, pool, learned, Defender::Optimal);
    return out;
}

// Every seed's run on board g, side by side.
template <class P, class Graph>
void run_all(const Graph& g, const ScratchOptions& o, ScratchReport& out,
             std::vector<krk::ScratchPolicy>& learned) {
    const std::vector<std::uint64_t> pool = krk::black_pool_masks(g);
    out.runs.resize(o.seeds.size());
    learned.resize(o.seeds.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next++) < o.seeds.size();)
            out.runs[i] = run<P>(g, pool, o, o.seeds[i], learned[i]);
    };
    const unsigned n = std::max(1u, o.threads ? o.threads : std::thread::hardware_concurrency());
    std::vector<std::thread> threads;
    for (unsigned t = 1; t < std::min<std::size_t>(n, o.seeds.size()); ++t)
        threads.emplace_back(work);
    work();
    for (auto& t : threads) t.join();
}

// The learned policies and the hand-made strategy on board `size`.
void play_on(int size, const ScratchOptions& o, const std::vector<krk::ScratchPolicy>& learned,
             std::vector<ScratchFigure>& figures, double& handmade) {
    const auto play = [&](const auto& g) {
        const std::vector<std::uint64_t> pool = krk::black_pool_masks(g);
        for (const auto& l : learned) figures.push_back(exact_on(g, pool, l));
    };
    if (size == 8) {
        const Tablebase tb = load_tablebase(o.database, o.quiet);
        const PositionGraph g(tb);
        play(g);
        handmade =
            evaluate_exact(g, krk::manual_policy(), Defender::Random, PolicySymmetry::Symmetric)
                .mean_white_moves;
    } else {
        const sized::SizedTablebase tb = load_sized_tablebase(o.database, size, o.quiet);
        const sized::SizedGraph g(tb);
        play(g);
        handmade = evaluate_exact(g, krk::sized_manual_policy(), Defender::Random,
                                  PolicySymmetry::Symmetric)
                       .mean_white_moves;
    }
}

std::optional<Refusal> check(const ScratchOptions& o) {
    const auto bad_size = [](int n) { return n < 3 || n > 16; };
    if (bad_size(o.size) || std::any_of(o.play_on.begin(), o.play_on.end(), bad_size))
        return Refusal::usage("a board size must be 3..16");
    if (o.seeds.empty()) return Refusal::usage("no seeds to learn on");
    if (o.games.empty() || o.games.front() < 1 ||
        std::adjacent_find(o.games.begin(), o.games.end(), std::greater_equal<>()) != o.games.end())
        return Refusal::usage("the game counts must be positive and strictly ascending");
    const krk::ScratchSettings& s = o.settings;
    if (s.block < 1) return Refusal::usage("--block must be at least 1");
    if (s.max_splits < 1) return Refusal::usage("--max-splits must be at least 1");
    if (!(s.epsilon >= 0 && s.epsilon <= 1)) return Refusal::usage("--epsilon must be in [0, 1]");
    return std::nullopt;
}

}  // namespace

std::optional<Refusal> learn_from_scratch(const ScratchOptions& o, ScratchReport& out) {
    if (auto refused = check(o)) return refused;
    const auto start = std::chrono::steady_clock::now();
    out.options = o;
    std::vector<krk::ScratchPolicy> learned;
    if (o.size == 8) {
        const Tablebase tb = load_tablebase(o.database, o.quiet);
        const PositionGraph g(tb);
        run_all<Position>(g, o, out, learned);
        out.handmade =
            evaluate_exact(g, krk::manual_policy(), Defender::Random, PolicySymmetry::Symmetric)
                .mean_white_moves;
    } else {
        const sized::SizedTablebase tb = load_sized_tablebase(o.database, o.size, o.quiet);
        const sized::SizedGraph g(tb);
        run_all<sized::Position>(g, o, out, learned);
        out.handmade = evaluate_exact(g, krk::sized_manual_policy(), Defender::Random,
                                      PolicySymmetry::Symmetric)
                           .mean_white_moves;
    }
    out.first = learned.front();
    for (std::size_t c = 0; c < o.games.size(); ++c) {
        std::vector<double> means;
        for (const auto& r : out.runs) means.push_back(r.exact[c].mean);
        out.summary.push_back(summarize_seeds(means));
    }
    for (const int size : o.play_on) {
        std::vector<ScratchFigure> figures;
        out.handmade_on.push_back(0);
        play_on(size, o, learned, figures, out.handmade_on.back());
        std::vector<double> means;
        for (std::size_t k = 0; k < figures.size(); ++k) {
            out.runs[k].played_on.push_back(figures[k]);
            means.push_back(figures[k].mean);
        }
        out.played_on_summary.push_back(summarize_seeds(means));
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::nullopt;
}

Json scratch_json(const ScratchReport& r) {
    const auto finite = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
    const auto& o = r.options;
    Json checkpoints = Json::array();
    for (std::size_t c = 0; c < o.games.size(); ++c) {
        Json seeds = Json::array(), draws = Json::array(), leaves = Json::array(),
             splits = Json::array(), cpu = Json::array();
        for (const auto& run : r.runs) {
            cpu.push_back(run.cpu_seconds[c]);
            seeds.push_back(finite(run.exact[c].mean));
            draws.push_back(run.exact[c].draw_probability);
            leaves.push_back(run.leaves[c]);
            splits.push_back(run.splits[c]);
        }
        const SeedSummary& s = r.summary[c];
        checkpoints.push_back({{"games", o.games[c]},
                               {"mean", finite(s.mean)},
                               {"lo", finite(s.lo)},
                               {"hi", finite(s.hi)},
                               {"seeds", std::move(seeds)},
                               {"draw_probability", std::move(draws)},
                               {"leaves", std::move(leaves)},
                               {"splits", std::move(splits)},
                               {"cpu_seconds", std::move(cpu)}});
    }
    Json held = Json::array(), held_mean = Json::array();
    for (const auto& run : r.runs) {
        held.push_back(run.against_optimal.forced_draw_starts);
        held_mean.push_back(finite(run.against_optimal.mean));
    }
    Json played = Json::array();
    for (std::size_t b = 0; b < o.play_on.size(); ++b) {
        Json seeds = Json::array(), draws = Json::array();
        for (const auto& run : r.runs) {
            seeds.push_back(finite(run.played_on[b].mean));
            draws.push_back(run.played_on[b].draw_probability);
        }
        const SeedSummary& s = r.played_on_summary[b];
        played.push_back({{"size", o.play_on[b]},
                          {"mean", finite(s.mean)},
                          {"lo", finite(s.lo)},
                          {"hi", finite(s.hi)},
                          {"seeds", std::move(seeds)},
                          {"draw_probability", std::move(draws)},
                          {"handmade", r.handmade_on[b]}});
    }
    const auto& s = o.settings;
    Json j;
    j["size"] = o.size;
    j["play_on"] = o.play_on;
    j["games"] = o.games;
    j["seeds"] = o.seeds;
    j["settings"] = {{"epsilon", s.epsilon},
                     {"block", s.block},
                     {"max_splits", s.max_splits},
                     {"min_samples", s.min_samples},
                     {"significance", s.significance}};
    j["checkpoints"] = std::move(checkpoints);
    j["against_optimal"] = {{"forced_draw_starts", std::move(held)},
                            {"mean", std::move(held_mean)}};
    j["played_on"] = std::move(played);
    j["handmade"] = r.handmade;
    Json tree = Json::array();
    for (const auto& [node, c] : r.first.tree.nodes())
        tree.push_back(
            {{"node", node}, {"predicate", krk::predicate_pool()[std::size_t(c)].name()}});
    j["tree"] = std::move(tree);
    j["seconds"] = r.seconds;
    return j;
}

}  // namespace rookie
