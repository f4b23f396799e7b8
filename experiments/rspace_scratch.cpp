#include "experiments/rspace_scratch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "base/parallel.hpp"
#include "base/stopwatch.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/tablebase_source.hpp"
#include "relations/pool.hpp"
#include "store/rookie_db.hpp"
#include "store/scratch_table.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

ScratchFigure scratch_figure(const ExactEvaluation& e) {
    return {.mean = e.forced_draw_starts ? Infinite : e.mean_white_moves,
            .draw_probability = e.draw_probability_mean,
            .forced_draw_starts = long(e.forced_draw_starts)};
}

template <class Graph>
ScratchFigure scratch_exact(const Graph& g, std::span<const std::uint64_t> pool,
                            const krk::ScratchPolicy& learned,
                            Defender defender = Defender::Random) {
    const ExactEvaluation e = evaluate_exact(g, krk::scratch_move_policy(g, pool, learned),
                                             defender, PolicySymmetry::Symmetric);
    ScratchFigure f = scratch_figure(e);
    if (defender == Defender::Optimal) f.mean = e.mean_white_moves;  // over the others
    return f;
}

// One run on board g: the exact figures at each checkpoint; the final policy into `learned`.
template <class P, class Graph>
ScratchRun scratch_run(const Graph& g, std::span<const std::uint64_t> pool, const ScratchOptions& o,
                       std::uint64_t seed, krk::ScratchPolicy& learned) {
    ScratchRun out{.seed = seed};
    krk::ScratchLearner<P> learner(g, pool, o.settings, seed);
    double cpu = 0;
    for (const long mark : o.games) {
        const double begun = thread_cpu_seconds();
        learner.play_until(mark);
        cpu += thread_cpu_seconds() - begun;
        out.cpu_seconds.push_back(cpu);
        learned = learner.policy();  // the last checkpoint's is the final one
        out.exact.push_back(scratch_exact(g, pool, learned));
        out.leaves.push_back(learner.leaves_reached());
        out.splits.push_back(long(learner.tree().splits()));
    }
    out.against_optimal = scratch_exact(g, pool, learned, Defender::Optimal);
    return out;
}

// Every seed's run on board g, side by side.
template <class P, class Graph>
void scratch_runs(const Graph& g, const ScratchOptions& o, ScratchReport& out,
                  std::vector<krk::ScratchPolicy>& learned) {
    const std::vector<std::uint64_t> pool = krk::black_pool_masks(g);
    out.runs.resize(o.seeds.size());
    learned.resize(o.seeds.size());
    parallel_for(o.seeds.size(), o.threads, [&](std::size_t i) {
        out.runs[i] = scratch_run<P>(g, pool, o, o.seeds[i], learned[i]);
    });
}

// The learned policies and the hand-made strategy on board `size`.
void play_scratch_on(int size, const ScratchOptions& o,
                     const std::vector<krk::ScratchPolicy>& learned,
                     std::vector<ScratchFigure>& figures, double& handmade) {
    handmade = on_board(o.database, size, o.quiet, [&](auto, const auto& g, const auto&) {
        const std::vector<std::uint64_t> pool = krk::black_pool_masks(g);
        for (const auto& l : learned) figures.push_back(scratch_exact(g, pool, l));
    });
}

std::optional<Refusal> check_scratch(const ScratchOptions& o) {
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

// The learner's settings, as the JSON output and the stored row give them.
Json scratch_settings_json(const krk::ScratchSettings& s) {
    return {{"epsilon", s.epsilon},
            {"block", s.block},
            {"max_splits", s.max_splits},
            {"min_samples", s.min_samples},
            {"significance", s.significance}};
}

// The first seed's final policy, stored under o.name.
void store_first(store::Database& db, const ScratchOptions& o, const ScratchReport& r) {
    const ScratchRun& run = r.runs.front();
    const Json settings = scratch_settings_json(o.settings);
    store::save_scratch_policy(db, {.name = o.name,
                                    .size = o.size,
                                    .pool_hash = krk::pool_fingerprint(),
                                    .seed = static_cast<long long>(run.seed),
                                    .games = o.games.back(),
                                    .settings = settings.dump(),
                                    .representation = representation_text(r.first),
                                    .mean_white_moves = run.exact.back().mean,
                                    .draw_probability = run.exact.back().draw_probability,
                                    .learning_seconds = run.cpu_seconds.back()});
}

}  // namespace

std::optional<Refusal> learn_from_scratch(const ScratchOptions& o, ScratchReport& out) {
    if (auto refused = check_scratch(o)) return refused;
    std::optional<store::Database> db;
    if (!o.name.empty()) {  // refused files and taken names fail before the long part
        db = store::open_for_writing(o.database);
        if (!o.force && store::load_scratch_policy(*db, o.name))
            return Refusal::data(fmt::format(
                "scratch policy '{}' exists; use --force to replace it or another --name", o.name));
    }
    const auto start = std::chrono::steady_clock::now();
    out.options = o;
    std::vector<krk::ScratchPolicy> learned;
    out.handmade = on_board(o.database, o.size, o.quiet, [&](auto p, const auto& g, const auto&) {
        scratch_runs<decltype(p)>(g, o, out, learned);
    });
    out.first = learned.front();
    for (std::size_t c = 0; c < o.games.size(); ++c) {
        std::vector<double> means;
        for (const auto& r : out.runs) means.push_back(r.exact[c].mean);
        out.summary.push_back(summarize_seeds(means));
    }
    for (const int size : o.play_on) {
        std::vector<ScratchFigure> figures;
        out.handmade_on.push_back(0);
        play_scratch_on(size, o, learned, figures, out.handmade_on.back());
        std::vector<double> means;
        for (std::size_t k = 0; k < figures.size(); ++k) {
            out.runs[k].played_on.push_back(figures[k]);
            means.push_back(figures[k].mean);
        }
        out.played_on_summary.push_back(summarize_seeds(means));
    }
    if (db) store_first(*db, o, out);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::nullopt;
}

std::string representation_text(const krk::ScratchPolicy& p) {
    Json nodes = Json::array(), values = Json::array();
    for (const auto& [node, c] : p.tree.nodes()) nodes.push_back({node, c});
    const std::map<krk::PoolTree::Key, double> sorted(p.value.begin(), p.value.end());
    for (const auto& [leaf, v] : sorted) values.push_back({leaf, v});
    return Json{{"nodes", std::move(nodes)}, {"values", std::move(values)}}.dump();
}

std::optional<krk::ScratchPolicy> parse_representation(const std::string& text) {
    const Json j = Json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("nodes") || !j.contains("values") ||
        !j["nodes"].is_array() || !j["values"].is_array())
        return std::nullopt;
    const auto pair_of = [](const Json& e) {
        return e.is_array() && e.size() == 2 && e[0].is_number_unsigned() &&
               e[0].get<std::uint64_t>() >= 1 && e[1].is_number();
    };
    krk::ScratchPolicy out;
    for (const Json& e : j["nodes"]) {
        if (!pair_of(e) || !e[1].is_number_integer()) return std::nullopt;
        const auto c = e[1].get<long long>();
        const auto key = e[0].get<std::uint64_t>();
        if (c < 0 || c >= static_cast<long long>(krk::predicate_pool().size()) ||
            krk::PoolTree::depth(key) >= krk::PoolTree::MaxDepth)
            return std::nullopt;
        out.tree.split(key, int(c));
    }
    for (const Json& e : j["values"]) {
        if (!pair_of(e)) return std::nullopt;
        const double v = e[1].get<double>();
        if (!(v >= 0 && v <= krk::ScratchDrawMoves)) return std::nullopt;
        out.value[e[0].get<std::uint64_t>()] = v;
    }
    return out;
}

StoredScratch load_scratch(const std::filesystem::path& path, const std::string& name) {
    auto db = store::open_for_reading(path);
    const auto row = db ? store::load_scratch_policy(*db, name) : std::nullopt;
    if (!row)
        throw std::runtime_error(
            name.empty() ? fmt::format("no policy learned from scratch in '{}' (rookie rspace "
                                       "scratch --name NAME stores one)",
                                       path.string())
                         : fmt::format("no policy learned from scratch named '{}' in '{}'", name,
                                       path.string()));
    if (row->pool_hash != krk::pool_fingerprint())
        throw std::runtime_error(fmt::format(
            "scratch policy '{}' was learned over another candidate pool (fingerprint {}, this "
            "rookie's {})",
            row->name, row->pool_hash, krk::pool_fingerprint()));
    auto policy = parse_representation(row->representation);
    if (!policy)
        throw std::runtime_error(
            fmt::format("scratch policy '{}' has a damaged representation", row->name));
    return {row->name, row->size, std::move(*policy)};
}

namespace {

Json finite_scratch(double x) {
    return std::isfinite(x) ? Json(x) : Json(nullptr);
}

Json scratch_checkpoints_json(const ScratchReport& r) {
    Json out = Json::array();
    for (std::size_t c = 0; c < r.options.games.size(); ++c) {
        Json seeds = Json::array(), draws = Json::array(), leaves = Json::array(),
             splits = Json::array(), cpu = Json::array();
        for (const auto& run : r.runs) {
            cpu.push_back(run.cpu_seconds[c]);
            seeds.push_back(finite_scratch(run.exact[c].mean));
            draws.push_back(run.exact[c].draw_probability);
            leaves.push_back(run.leaves[c]);
            splits.push_back(run.splits[c]);
        }
        const SeedSummary& s = r.summary[c];
        out.push_back({{"games", r.options.games[c]},
                       {"mean", finite_scratch(s.mean)},
                       {"lo", finite_scratch(s.lo)},
                       {"hi", finite_scratch(s.hi)},
                       {"seeds", std::move(seeds)},
                       {"draw_probability", std::move(draws)},
                       {"leaves", std::move(leaves)},
                       {"splits", std::move(splits)},
                       {"cpu_seconds", std::move(cpu)}});
    }
    return out;
}

Json scratch_played_on_json(const ScratchReport& r) {
    Json out = Json::array();
    for (std::size_t b = 0; b < r.options.play_on.size(); ++b) {
        Json seeds = Json::array(), draws = Json::array();
        for (const auto& run : r.runs) {
            seeds.push_back(finite_scratch(run.played_on[b].mean));
            draws.push_back(run.played_on[b].draw_probability);
        }
        const SeedSummary& s = r.played_on_summary[b];
        out.push_back({{"size", r.options.play_on[b]},
                       {"mean", finite_scratch(s.mean)},
                       {"lo", finite_scratch(s.lo)},
                       {"hi", finite_scratch(s.hi)},
                       {"seeds", std::move(seeds)},
                       {"draw_probability", std::move(draws)},
                       {"handmade", r.handmade_on[b]}});
    }
    return out;
}

}  // namespace

Json scratch_json(const ScratchReport& r) {
    const auto& o = r.options;
    Json held = Json::array(), held_mean = Json::array();
    for (const auto& run : r.runs) {
        held.push_back(run.against_optimal.forced_draw_starts);
        held_mean.push_back(finite_scratch(run.against_optimal.mean));
    }
    Json j;
    j["size"] = o.size;
    j["play_on"] = o.play_on;
    j["games"] = o.games;
    j["seeds"] = o.seeds;
    j["settings"] = scratch_settings_json(o.settings);
    j["checkpoints"] = scratch_checkpoints_json(r);
    j["against_optimal"] = {{"forced_draw_starts", std::move(held)},
                            {"mean", std::move(held_mean)}};
    j["played_on"] = scratch_played_on_json(r);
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
