// `rookie rspace diagnose`'s service: the policy to diagnose resolved, the tables and optimal
// values of the board built, the diagnosis (domains/krk/diagnose.hpp) run, and the most
// aliased r-states drawn as pairs of boards.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "base/statistics.hpp"
#include "base/stopwatch.hpp"
#include "board/fen.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "experiments/policies.hpp"
#include "experiments/rspace.hpp"
#include "experiments/tablebase_source.hpp"
#include "learner/train.hpp"
#include "plot/svg.hpp"
#include "relations/pool.hpp"
#include "relations/relations.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* SingleColour = "#1f77b4";  // the r-state's one best r-action's moves
constexpr const char* NeededColour = "#2ca02c";  // the r-action the other start needs

// The r-action that plays a in start w: a where it is offered, else the hand-made choice.
template <class Tables>
int played(const Tables& t, std::uint32_t w, int a) {
    return krk::rspace_choice(t, {{t.rstate(w), a}}, w);
}

// "NAME", or "NAME (not offered: FALLBACK)" where start w falls back.
template <class Tables>
std::string action_label(const Tables& t, std::uint32_t w, int a) {
    const int p = played(t, w, a);
    return p == a ? std::string(krk::raction_name(a))
                  : fmt::format("{} (no move: {})", krk::raction_name(a), krk::raction_name(p));
}

// One start as a board: its pieces, the moves of two r-actions as arrows, and a caption.
template <class Tables>
plot::BoardPicture::Board board_of(const Tables& t, std::uint32_t w, int single, int needed,
                                   std::string title, std::vector<std::string> caption) {
    const auto p = t.graph().white_position(w);
    plot::BoardPicture::Board b{.title = std::move(title), .size = board_size(p)};
    auto piece = [&](auto sq, const char* glyph) {
        b.pieces.push_back({.file = file_of(sq), .rank = rank_of(sq), .glyph = glyph});
    };
    piece(p.white_king, "\u2654");
    piece(p.white_rook, "\u2656");
    piece(p.black_king, "\u265a");
    const auto moves = t.white_moves(w);
    for (const auto& [a, colour, offset] :
         {std::tuple{single, SingleColour, -0.12}, {needed, NeededColour, 0.12}})
        for (std::uint64_t bits = t.moves(w, played(t, w, a)); bits; bits &= bits - 1) {
            const auto m = moves[std::size_t(std::countr_zero(bits))];
            b.arrows.push_back({.from_file = file_of(m.from()),
                                .from_rank = rank_of(m.from()),
                                .to_file = file_of(m.to()),
                                .to_rank = rank_of(m.to()),
                                .color = colour,
                                .offset = offset});
        }
    b.caption = std::move(caption);
    return b;
}

template <class Tables>
AliasedPair pair_of(const Tables& t, const krk::RSpaceDiagnosis& d, std::size_t index,
                    const std::vector<double>& optimum) {
    const krk::RStateDiagnosis& r = d.rstates[index];
    const int a = r.best_single, b = r.needed;
    const std::uint32_t served = r.served_example, unserved = r.unserved_example;
    AliasedPair out{.index = index,
                    .served_fen = to_fen(t.graph().white_position(served)),
                    .unserved_fen = to_fen(t.graph().white_position(unserved)),
                    .served_single = d.q(served, a),
                    .served_needed = d.q(served, b),
                    .served_optimum = optimum[served],
                    .unserved_single = d.q(unserved, a),
                    .unserved_needed = d.q(unserved, b),
                    .unserved_optimum = optimum[unserved]};
    const auto caption = [&](std::uint32_t w, double single, double needed, double best) {
        return std::vector<std::string>{
            fmt::format("blue {}: {:.3f} moves", action_label(t, w, a), single),
            fmt::format("green {}: {:.3f} moves", action_label(t, w, b), needed),
            fmt::format("optimum: {:.3f} moves", best)};
    };
    const plot::BoardPicture picture{
        .title = fmt::format("r-state {}: one r-action for both costs {:.4f} moves per start",
                             r.rstate, r.aliasing),
        .boards = {
            board_of(t, served, a, b,
                     r.served_by_single
                         ? fmt::format("{} serves this one", krk::raction_name(a))
                         : fmt::format("{} does not serve this one", krk::raction_name(b)),
                     caption(served, out.served_single, out.served_needed, out.served_optimum)),
            board_of(t, unserved, a, b, fmt::format("this one needs {}", krk::raction_name(b)),
                     caption(unserved, out.unserved_single, out.unserved_needed,
                             out.unserved_optimum))}};
    out.svg = plot::render(picture);
    return out;
}

constexpr long MaxEstimateGames = 10'000'000;

// The default learner's own games on the tables, recorded, and the aliasing estimated from
// them, beside the exact figures.
template <class Tables>
AliasingComparison estimate_from_games(const Tables& tables, const RSpaceDiagnoseOptions& o,
                                       const krk::RSpaceDiagnosis& exact) {
    const double begun = thread_cpu_seconds();
    AliasingComparison out{.games = o.estimate_games, .seed = o.estimate_seed};
    krk::PlayedGames games;
    const krk::BasicKrkTableDomain<typename Tables::Position> inner(Defender::Random, tables);
    krk::RecordingDomain recording(inner, games);
    const learn::LearnerSettings set = learn::model_settings();
    learn::QTable q(set.q0, learn::ActionOrder(set.order));
    learn::Rng rng(o.estimate_seed);
    (void)learn::train(recording, q, set, rng, 0, o.estimate_games);
    out.estimate = krk::estimate_aliasing(tables, games);
    std::vector<double> x, y;
    for (const auto& r : exact.rstates) {
        x.push_back(r.aliasing);
        const krk::EstimatedAliasing* e = out.of(r.rstate);
        y.push_back(e ? e->aliasing : 0);
    }
    out.rank_correlation = rookie::rank_correlation(x, y);
    std::vector<const krk::RStateDiagnosis*> by_aliasing;
    for (const auto& r : exact.rstates) by_aliasing.push_back(&r);
    std::stable_sort(by_aliasing.begin(), by_aliasing.end(),
                     [](const auto* a, const auto* b) { return a->aliasing > b->aliasing; });
    for (std::size_t i = 0; i < std::min<std::size_t>(10, by_aliasing.size()); ++i)
        for (std::size_t j = 0; j < std::min<std::size_t>(10, out.estimate.rstates.size()); ++j)
            out.top10_overlap += by_aliasing[i]->rstate == out.estimate.rstates[j].rstate;
    out.learning_seconds = thread_cpu_seconds() - begun;
    return out;
}

std::optional<Refusal> check(const RSpaceDiagnoseOptions& o) {
    if (o.size < MinRSpaceSize || o.size > MaxRSpaceSize)
        return Refusal::usage(fmt::format("board size {} is out of range: {}..{}", o.size,
                                          MinRSpaceSize, MaxRSpaceSize));
    if (o.estimate_games < 0 || o.estimate_games > MaxEstimateGames)
        return Refusal::usage(fmt::format("--estimate {} is out of range: 0..{}", o.estimate_games,
                                          MaxEstimateGames));
    if (o.pictures < 0 || o.pictures > MaxDiagnosisPictures)
        return Refusal::usage(
            fmt::format("--pictures {} is out of range: 0..{}", o.pictures, MaxDiagnosisPictures));
    return std::nullopt;
}

// The subject on one board: its choice per start, its exact evaluation, its description.
template <class Graph, class Tables>
void diagnose_subject(const Graph& graph, const Tables& tables, const std::vector<double>& optimum,
                      const RSpaceDiagnoseOptions& o,
                      const std::optional<store::StoredPolicy>& stored,
                      RSpaceDiagnosisReport& out) {
    std::function<int(std::uint32_t)> choose;
    ExactEvaluation eval;
    std::optional<learn::QTable> q;
    krk::RSpacePolicy rspace;
    if (stored) {
        q = from_policy(*stored);
        choose = [&](std::uint32_t w) { return krk::learned_choice(*q, tables, w); };
        eval = evaluate_exact(graph, krk::learned_policy(*q, tables), Defender::Random);
        out.subject = fmt::format("policy '{}'", stored->info.name);
    } else {
        if (o.policy.empty()) {
            const krk::OptimizeResult found = krk::optimize_rspace(tables, Defender::Random);
            rspace = found.best;
            out.subject = fmt::format(
                "the best r-space policy found from the hand-made start (policy iteration, {} "
                "iterations; not stored)",
                found.steps.size());
        } else {
            out.subject = "the hand-made strategy";
        }
        choose = [&](std::uint32_t w) { return krk::rspace_choice(tables, rspace, w); };
        eval = evaluate_exact(graph, krk::rspace_move_policy(tables, rspace), Defender::Random);
    }
    const std::string subject = out.subject;
    out = diagnose_on(tables, choose, optimum, o.pictures);
    out.subject = subject;
    if (o.estimate_games > 0) out.estimate = estimate_from_games(tables, o, out.diagnosis);
    out.size = o.size;
    out.exact_mean = eval.mean_white_moves;
    out.forced_draw_starts = eval.forced_draw_starts;
}

}  // namespace

template <class Tables>
RSpaceDiagnosisReport diagnose_on(const Tables& tables,
                                  const std::function<int(std::uint32_t)>& choose,
                                  const std::vector<double>& optimum, int pictures) {
    RSpaceDiagnosisReport out;
    out.diagnosis = krk::diagnose_rspace(tables, choose, optimum);
    out.optimum = out.diagnosis.optimum_mean;
    const auto& d = out.diagnosis;
    const auto fen = [&](std::uint32_t w) {
        return w == krk::RStateDiagnosis::NoStart ? std::string()
                                                  : to_fen(tables.graph().white_position(w));
    };
    for (const auto& r : d.rstates)
        out.examples.emplace_back(fen(r.unserved_example), fen(r.served_example));
    std::vector<std::size_t> aliased;
    for (std::size_t i = 0; i < d.rstates.size(); ++i)
        if (d.rstates[i].served_example != krk::RStateDiagnosis::NoStart) aliased.push_back(i);
    std::stable_sort(aliased.begin(), aliased.end(), [&](std::size_t a, std::size_t b) {
        return d.rstates[a].aliasing > d.rstates[b].aliasing;
    });
    aliased.resize(std::min(aliased.size(), std::size_t(std::max(pictures, 0))));
    for (std::size_t i : aliased) out.pairs.push_back(pair_of(tables, d, i, optimum));
    out.diagnosis.q = {};  // it reads the tables, which the caller may drop
    return out;
}

template RSpaceDiagnosisReport diagnose_on(const krk::KrkTables&,
                                           const std::function<int(std::uint32_t)>&,
                                           const std::vector<double>&, int);
template RSpaceDiagnosisReport diagnose_on(const krk::SizedKrkTables&,
                                           const std::function<int(std::uint32_t)>&,
                                           const std::vector<double>&, int);

std::optional<Refusal> diagnose_rspace_policy(const RSpaceDiagnoseOptions& o,
                                              RSpaceDiagnosisReport& out) {
    if (auto refused = check(o)) return refused;
    std::optional<store::StoredPolicy> stored;
    if (!o.policy.empty() && o.policy != "manual") {
        try {
            stored = load_krk_policy(o.database, o.policy);
        } catch (const std::runtime_error& e) {
            return Refusal::data(e.what());
        }
        if (is_flat(stored->info))
            return Refusal::data(fmt::format(
                "policy '{}' is a flat policy over positions, not over the r-space", o.policy));
    }
    const auto start = std::chrono::steady_clock::now();
    if (o.size == 8) {
        const Tablebase tb = load_tablebase(o.database, o.quiet);
        const PositionGraph graph(tb);
        const krk::KrkTables tables(graph, tb);
        const Expectimax best(graph);
        diagnose_subject(graph, tables, best.values(), o, stored, out);
    } else {
        const sized::SizedTablebase tb = load_sized_tablebase(o.database, o.size, o.quiet);
        const sized::SizedGraph graph(tb);
        const krk::SizedKrkTables tables(graph, tb);
        diagnose_subject(graph, tables, sized_expectimax_values(graph), o, stored, out);
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::nullopt;
}

namespace {

// Every r-state's figures, in diagnosis order.
Json rstates_json(const RSpaceDiagnosisReport& r) {
    const auto& d = r.diagnosis;
    Json states = Json::array();
    for (std::size_t i = 0; i < d.rstates.size(); ++i) {
        const auto& s = d.rstates[i];
        Json needed = Json::object();
        for (int a = 0; a < krk::RActionCount; ++a)
            if (const long n = s.needed_by[std::size_t(a)]) needed[krk::raction_name(a)] = n;
        states.push_back({{"rstate", s.rstate},
                          {"relations", krk::describe_rstate(s.rstate)},
                          {"positions", s.positions},
                          {"visit_share", s.visit_share},
                          {"raction", krk::raction_name(s.raction)},
                          {"best_single", krk::raction_name(s.best_single)},
                          {"cost", s.cost},
                          {"vocabulary", s.vocabulary},
                          {"coverage", s.coverage},
                          {"instantiation", s.instantiation},
                          {"aliasing", s.aliasing},
                          {"choice", s.choice},
                          {"unserved", s.unserved},
                          {"unserved_share", s.unserved_share},
                          {"needed_by", std::move(needed)},
                          {"unserved_example", r.examples[i].first},
                          {"served_example", r.examples[i].second}});
        const krk::EstimatedAliasing* e = r.estimate ? r.estimate->of(s.rstate) : nullptr;
        states.back()["estimated_aliasing"] = e ? Json(e->aliasing) : Json(nullptr);
        states.back()["estimated_split"] =
            e && e->split >= 0 ? Json(krk::predicate_pool()[std::size_t(e->split)].name())
                               : Json(nullptr);
    }
    return states;
}

}  // namespace

const krk::EstimatedAliasing* AliasingComparison::of(krk::RState s) const {
    for (const auto& e : estimate.rstates)
        if (e.rstate == s) return &e;
    return nullptr;
}

Json diagnosis_json(const RSpaceDiagnosisReport& r) {
    const auto& d = r.diagnosis;
    Json states = rstates_json(r);
    Json pairs = Json::array();
    for (const auto& p : r.pairs) {
        const auto& s = d.rstates[p.index];
        pairs.push_back({{"rstate", s.rstate},
                         {"aliasing", s.aliasing},
                         {"single", krk::raction_name(s.best_single)},
                         {"needed", krk::raction_name(s.needed)},
                         {"served",
                          {{"fen", p.served_fen},
                           {"single", p.served_single},
                           {"needed", p.served_needed},
                           {"optimum", p.served_optimum}}},
                         {"unserved",
                          {{"fen", p.unserved_fen},
                           {"single", p.unserved_single},
                           {"needed", p.unserved_needed},
                           {"optimum", p.unserved_optimum}}}});
    }
    Json j;
    j["size"] = r.size;
    j["subject"] = r.subject;
    j["exact_mean"] = std::isfinite(r.exact_mean) ? Json(r.exact_mean) : Json(nullptr);
    j["forced_draw_starts"] = r.forced_draw_starts;
    j["optimum"] = r.optimum;
    j["gap"] = r.gap();
    j["cost"] = d.cost;
    j["residual"] = r.residual();
    j["vocabulary"] = d.vocabulary;
    j["coverage"] = d.coverage;
    j["instantiation"] = d.instantiation;
    j["aliasing"] = d.aliasing;
    j["choice"] = d.choice;
    j["rstates_aliased"] = d.rstates_aliased;
    j["unserved_starts"] = d.unserved_starts;
    j["rstates"] = std::move(states);
    j["pairs"] = std::move(pairs);
    j["estimate"] = nullptr;
    if (const auto& e = r.estimate)
        j["estimate"] = {
            {"games", e->games},
            {"seed", e->seed},
            {"moves", e->estimate.moves},
            {"aliasing", e->estimate.aliasing},
            {"rank_correlation",
             std::isfinite(e->rank_correlation) ? Json(e->rank_correlation) : Json(nullptr)},
            {"top10_overlap", e->top10_overlap},
            {"seconds", e->learning_seconds}};
    j["seconds"] = r.seconds;
    return j;
}

}  // namespace rookie
