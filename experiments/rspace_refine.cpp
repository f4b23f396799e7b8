#include "experiments/rspace_refine.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <functional>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "base/stopwatch.hpp"
#include "domains/krk/aliasing_estimate.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/refine.hpp"
#include "experiments/tablebase_source.hpp"
#include "learner/train.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;
constexpr int AnyMove = krk::RActionCount - 1;

// The board, tabulated once for every run: the tables and each start's pool predicates.
struct RefinedBoard {
    const PositionGraph& graph;
    const krk::KrkTables& tables;
    std::vector<std::uint64_t> pool;  // per start
};

// The KRK table domain over the refinement's states.
class RefinedDomain {
  public:
    using State = krk::KrkTableState;
    RefinedDomain(const krk::KrkTableDomain& inner, const RefinedBoard& b, const krk::Refinement& r)
        : inner_(inner), b_(b), r_(r) {}
    [[nodiscard]] int action_count() const { return inner_.action_count(); }
    [[nodiscard]] State start(learn::Rng& rng) const { return inner_.start(rng); }
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return key(s.w); }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const {
        return inner_.applicable(s);
    }
    [[nodiscard]] learn::Step<State> step(const State& s, int a, learn::Rng& rng) const {
        return inner_.step(s, a, rng);
    }
    [[nodiscard]] learn::RStateKey key(std::uint32_t w) const {
        return r_.key(b_.tables.rstate(w), b_.pool[w]);
    }

  private:
    const krk::KrkTableDomain& inner_;
    const RefinedBoard& b_;
    const krk::Refinement& r_;
};

// The model rebuilt from every recorded move under the refinement's states.
learn::RModel rebuilt_model(const krk::PlayedGames& games, const RefinedDomain& d,
                            const krk::KrkTables& t, const learn::LearnerSettings& set,
                            const learn::QTable& q) {
    learn::RModel m(krk::RActionCount, q.order());
    for (const krk::PlayedMove& mv : games.moves) {
        const bool ended = mv.end != krk::PlayedMove::End::None;
        const double reward = mv.end == krk::PlayedMove::End::Mate   ? krk::MateReward
                              : mv.end == krk::PlayedMove::End::Draw ? krk::DrawReward
                                                                     : 0.0;
        m.record(d.key(mv.w), mv.raction, reward, ended, ended ? 0 : d.key(mv.next),
                 ended ? 0 : t.applicable(mv.next));
    }
    for (int k = 0; k < 100; ++k) m.sweep(set.gamma);  // the values it acts on, caught up
    return m;
}

// One round of splits; returns how many it made.
int split_round(const krk::PlayedGames& games, const RefinedDomain& d, const RefinedBoard& b,
                const RefineOptions& o, krk::Refinement& r) {
    const krk::AliasingEstimate e = krk::estimate_splits(
        games, [&](std::uint32_t w) { return d.key(w); },
        [&](std::uint32_t w) { return b.pool[w]; });
    int made = 0;
    for (const auto& s : e.rstates) {  // most promising first
        if (s.aliasing < o.threshold || made == o.max_splits) break;
        if (s.split < 0 || krk::Refinement::depth_of(s.rstate) >= 30) continue;
        r.split(s.rstate, s.split);
        ++made;
    }
    return made;
}

// The greedy policy over the refined states: its r-action among those offered (any_move only
// where nothing else is), ties and untried pairs to the hand-made order.
double exact_mean(const RefinedBoard& b, const RefinedDomain& d, const learn::QTable& q) {
    const MovePolicy policy = [&](const Position& p, MoveDistribution& out) {
        const std::uint32_t w = b.graph.id(p);
        learn::ActionMask offered = b.tables.applicable(w);
        const learn::ActionMask any = learn::ActionMask{1} << AnyMove;
        if (offered & ~any) offered &= ~any;
        const int a = q.greedy(d.key(w), offered);
        const auto moves = b.tables.white_moves(w);
        for (std::uint64_t bits = b.tables.moves(w, a); bits; bits &= bits - 1)
            out.add(moves[std::size_t(std::countr_zero(bits))]);
    };
    const ExactEvaluation e = evaluate_exact(b.graph, policy, Defender::Random);
    return e.forced_draw_starts ? Infinite : e.mean_white_moves;
}

// Policy iteration over the refined r-space (the tables relabelled with its states), from the
// hand-made start and from the learned greedy policy: the better one's exact mean.
double best_found(const RefinedBoard& b, const RefinedDomain& d, const learn::QTable& q) {
    std::unordered_map<learn::RStateKey, krk::RState> ids;
    std::unordered_map<krk::RState, learn::ActionMask> offered;
    const krk::KrkTables t = b.tables.relabelled([&](std::uint32_t w, krk::RState) {
        const auto [it, fresh] = ids.try_emplace(d.key(w), krk::RState(ids.size()));
        return it->second;
    });
    const learn::ActionMask any = learn::ActionMask{1} << AnyMove;
    for (std::uint32_t w = 0; w < b.graph.white_count(); ++w)
        offered[t.rstate(w)] |= t.applicable(w) & ~any;
    krk::RSpacePolicy learned;
    for (const auto& [key, id] : ids)
        if (offered[id]) learned[id] = q.greedy(key, offered[id]);
    double best = Infinite;
    for (const krk::RSpacePolicy& start : {krk::RSpacePolicy{}, learned}) {
        const krk::OptimizeResult r = krk::optimize_rspace(t, Defender::Random, start);
        const ExactEvaluation e =
            evaluate_exact(b.graph, krk::rspace_move_policy(t, r.best), Defender::Random);
        if (!e.forced_draw_starts) best = std::min(best, e.mean_white_moves);
    }
    return best;
}

// One run; `evaluate`: the exact mean, states and splits at each checkpoint (else only the
// learning, for the benchmark).
RefineRun run(const RefinedBoard& b, const RefineOptions& o, std::uint64_t seed, bool refined,
              bool evaluate = true) {
    RefineRun out{.seed = seed, .refined = refined};
    krk::Refinement r;
    krk::PlayedGames games;
    const krk::KrkTableDomain inner(Defender::Random, b.tables);
    const RefinedDomain domain(inner, b, r);
    krk::RecordingDomain recording(domain, games);
    const learn::LearnerSettings set = learn::model_settings();
    learn::QTable q(set.q0, learn::ActionOrder(set.order));
    learn::Rng rng(seed);
    std::optional<learn::RModel> model;
    std::set<long> marks(o.games.begin(), o.games.end());
    for (long g = o.block; g < o.games.back(); g += o.block) marks.insert(g);
    long done = 0;
    double cpu = 0;
    for (const long mark : marks) {
        double begun = thread_cpu_seconds();
        (void)learn::train(recording, q, set, rng, done, mark, {}, &model);
        done = mark;
        cpu += thread_cpu_seconds() - begun;
        if (evaluate && std::binary_search(o.games.begin(), o.games.end(), mark)) {
            out.exact.push_back(exact_mean(b, domain, q));
            std::set<learn::RStateKey> states;
            for (const auto& m : games.moves) states.insert(domain.key(m.w));
            out.states.push_back(long(states.size()));
            out.splits.push_back(long(r.splits()));
        }
        begun = thread_cpu_seconds();
        if (refined && mark % o.block == 0 && mark < o.games.back() &&
            split_round(games, domain, b, o, r) > 0)
            model = rebuilt_model(games, domain, b.tables, set, q);
        cpu += thread_cpu_seconds() - begun;
    }
    out.cpu_seconds = cpu;
    if (!evaluate) out.splits.push_back(long(r.splits()));
    if (o.best_found && refined) out.best_found = best_found(b, domain, q);
    return out;
}

std::optional<Refusal> check(const RefineOptions& o) {
    if (o.seeds.empty()) return Refusal::usage("no seeds to learn on");
    if (o.games.empty() || o.games.front() < 1 ||
        std::adjacent_find(o.games.begin(), o.games.end(), std::greater_equal<>()) != o.games.end())
        return Refusal::usage("the game counts must be positive and strictly ascending");
    if (o.block < 1) return Refusal::usage("--block must be at least 1");
    if (!(o.threshold >= 0)) return Refusal::usage("--threshold must be at least 0");
    if (o.max_splits < 1) return Refusal::usage("--max-splits must be at least 1");
    return std::nullopt;
}

}  // namespace

std::vector<std::uint64_t> pool_masks(const krk::KrkTables& tables) {
    std::vector<std::uint64_t> out(tables.graph().white_count());
    for (std::uint32_t w = 0; w < out.size(); ++w) out[w] = krk::pool_mask(tables, w);
    return out;
}

RefinedLearning time_refined_learning(const krk::KrkTables& tables,
                                      const std::vector<std::uint64_t>& pool,
                                      const RefineOptions& o, std::uint64_t seed) {
    const RefinedBoard b{tables.graph(), tables, pool};
    const RefineRun r = run(b, o, seed, true, false);
    return {.cpu_seconds = r.cpu_seconds, .splits = r.splits.back()};
}

std::optional<Refusal> refine_rspace(const RefineOptions& o, RefineReport& out) {
    if (auto refused = check(o)) return refused;
    const auto start = std::chrono::steady_clock::now();
    const Tablebase tb = load_tablebase(o.database, o.quiet);
    const PositionGraph graph(tb);
    const krk::KrkTables tables(graph, tb);
    const RefinedBoard b{graph, tables, pool_masks(tables)};
    out.options = o;
    out.refined.resize(o.seeds.size());
    out.handmade.resize(o.seeds.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next++) < 2 * o.seeds.size();) {
            const std::size_t k = i / 2;
            (i % 2 ? out.handmade : out.refined)[k] = run(b, o, o.seeds[k], i % 2 == 0);
        }
    };
    const unsigned n = std::max(1u, o.threads ? o.threads : std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < n; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    for (std::size_t c = 0; c < o.games.size(); ++c) {
        std::vector<double> refined, handmade;
        for (const auto& r : out.refined) refined.push_back(r.exact[c]);
        for (const auto& r : out.handmade) handmade.push_back(r.exact[c]);
        out.refined_summary.push_back(summarize_seeds(refined));
        out.handmade_summary.push_back(summarize_seeds(handmade));
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::nullopt;
}

Json refine_json(const RefineReport& r) {
    const auto finite = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
    const auto side = [&](const std::vector<RefineRun>& runs, const std::vector<SeedSummary>& s) {
        Json out = Json::array();
        for (std::size_t c = 0; c < s.size(); ++c) {
            Json seeds = Json::array(), splits = Json::array(), states = Json::array(),
                 cpu = Json::array();
            for (const auto& run : runs) {
                seeds.push_back(finite(run.exact[c]));
                splits.push_back(run.splits[c]);
                states.push_back(run.states[c]);
                cpu.push_back(run.cpu_seconds);
            }
            out.push_back({{"games", r.options.games[c]},
                           {"mean", finite(s[c].mean)},
                           {"lo", finite(s[c].lo)},
                           {"hi", finite(s[c].hi)},
                           {"seeds", std::move(seeds)},
                           {"splits", std::move(splits)},
                           {"states", std::move(states)},
                           {"cpu_seconds", std::move(cpu)}});
        }
        return out;
    };
    Json j;
    j["games"] = r.options.games;
    j["seeds"] = r.options.seeds;
    j["block"] = r.options.block;
    j["threshold"] = r.options.threshold;
    j["max_splits"] = r.options.max_splits;
    j["refined"] = side(r.refined, r.refined_summary);
    j["handmade"] = side(r.handmade, r.handmade_summary);
    j["best_found"] = nullptr;
    if (r.options.best_found) {
        j["best_found"] = Json::array();
        for (const auto& run : r.refined) j["best_found"].push_back(finite(run.best_found));
    }
    j["seconds"] = r.seconds;
    return j;
}

}  // namespace rookie
