#include "serve/engine.hpp"

#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/shield.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "ractions/ractions.hpp"
#include "serve/lichess.hpp"
#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"

namespace rookie::serve {

namespace {

using Json = nlohmann::ordered_json;
using krk::raction_name;

MoveReply refused(std::string why) {
    return {{}, std::move(why)};
}

std::string strategy_list() {
    std::string out;
    for (const auto& s : strategies()) out += fmt::format("{}{}", out.empty() ? "" : ", ", s.name);
    return out;
}

// A move drawn from the policy's distribution (weights are relative).
template <class Dist>
auto draw(const Dist& d, std::mt19937_64& rng) {
    double x = std::uniform_real_distribution<double>(0, d.total_weight())(rng);
    for (const auto& w : d) {
        if (x < w.weight) return w.move;
        x -= w.weight;
    }
    return (d.end() - 1)->move;
}

// The r-action of state s that move m stands for: `prefer` if its moves include m, else the
// first offered r-action whose moves do (-1: none, a random move).
template <class P, class A, class M>
int raction_of(const P& p, const A& a, krk::RState s, M m, int prefer) {
    const auto& table = krk::raction_table();
    if (prefer >= 0 && table[static_cast<std::size_t>(prefer)].moves_of(p, a).contains(m))
        return prefer;
    for (std::size_t k = 0; k < table.size(); ++k)
        if (krk::applicable(table[k], s) && table[k].moves_of(p, a).contains(m))
            return static_cast<int>(k);
    return -1;
}

// The lone king's reply on either board: the tablebase's longest resistance, uniformly among
// the moves tied first in the Lichess answer.
template <class Table>
MoveReply defender_reply(const Table& tb, const MoveRequest& r, std::mt19937_64& rng) {
    if (!r.strategy.empty() && r.strategy != "tablebase")
        return refused(
            fmt::format("strategy '{}' plays the rook's side; the lone king is played "
                        "by the tablebase only (no learned defender yet)",
                        r.strategy));
    const Json moves = lichess_probe(tb, r.fen).body["moves"];
    std::size_t tied = 1;
    while (tied < moves.size() && moves[tied]["category"] == moves[0]["category"] &&
           moves[tied]["dtm"] == moves[0]["dtm"])
        ++tied;
    const Json& m = moves[std::uniform_int_distribution<std::size_t>(0, tied - 1)(rng)];
    const std::string why = m["insufficient_material"] ? "the tablebase: take the rook, a draw"
                            : m["category"] == "win"
                                ? fmt::format(
                                      "the tablebase's longest resistance: mated in {} "
                                      "moves",
                                      (m["dtm"].get<int>() + 1) / 2)
                                : "the tablebase: a draw";
    return {{{"uci", m["uci"]}, {"san", m["san"]}, {"strategy", "tablebase"}, {"why", why}},
            std::nullopt};
}

// The "why" of a rook-side move: the strategy's reason, the r-action it plays (`played`) and,
// for the learned policy, its own choice and whether the shield set it aside.
template <class P, class A, class M>
Json rook_why(std::string_view strategy, const P& p, const A& a, M m, int learned) {
    const krk::RState s = krk::rstate(p, a);
    const int manual = krk::manual_choice(p, a, s);
    const int played = raction_of(p, a, s, m, strategy == "learned" ? learned : manual);
    Json j;
    if (played >= 0) j["raction"] = raction_name(played);
    if (strategy == "manual") {
        j["why"] = fmt::format("the hand-made strategy: {}, the first offered r-action with a move",
                               raction_name(manual));
    } else if (strategy == "learned") {
        const bool kept = played == learned;
        j["choice"] = raction_name(learned);
        j["overridden"] = !kept;
        j["why"] =
            kept ? fmt::format("the policy's choice, {}", raction_name(learned))
                 : fmt::format("the shield set the policy's {} aside for {}", raction_name(learned),
                               played >= 0 ? raction_name(played) : "another move");
    } else if (strategy == "tablebase") {
        j["why"] = "a DTM-optimal move (the tablebase)";
    } else {
        j["why"] = std::string(find_strategy(strategy)->description);
    }
    return j;
}

}  // namespace

// A stored policy, its Q-table and (on 8x8, built on first use) its shield and the shielded
// games in play: one per memory, continued while positions follow each other.
struct Engine::Policy {
    std::string name;
    learn::QTable q;
    std::unique_ptr<krk::Shield> shield;
    std::unique_ptr<krk::ShieldedGame> progress, budget;
};

struct Engine::Sized {
    explicit Sized(const sized::SizedTablebase& tb) : ctx(tb) {}
    SizedStrategyContext ctx;
};

Engine::Engine(std::filesystem::path db, const Tablebase& tb) : db_(std::move(db)), ctx_(tb) {
    auto file = store::open_for_reading(db_);
    if (!file) return;
    for (const auto& row : store::list_policies(*file)) {
        if (row.domain != "krk" || !current_rspace(row) || is_flat(row)) continue;
        try {
            auto policy = std::make_unique<Policy>();
            policy->name = row.name;
            policy->q = from_policy(load_krk_policy(db_, row.name));
            names_.push_back(row.name);
            policies_.emplace(row.name, std::move(policy));
        } catch (const std::runtime_error&) {
            // A row the learned strategy refuses (unknown environment): not served.
        }
    }
}

Engine::~Engine() = default;

Engine::Policy* Engine::find(const std::string& name) {
    const std::string& key = name.empty() && !names_.empty() ? names_.front() : name;
    const auto it = policies_.find(key);
    return it == policies_.end() ? nullptr : it->second.get();
}

Engine::Sized& Engine::board_of(const sized::SizedTablebase& tb) {
    auto& s = sized_[tb.size()];
    if (!s) s = std::make_unique<Sized>(tb);
    return *s;
}

}  // namespace rookie::serve

namespace rookie::serve {

namespace {

std::string no_move(bool checkmate) {
    return fmt::format("the side to move has no legal move ({})",
                       checkmate ? "checkmate" : "stalemate");
}

}  // namespace

std::optional<std::string> Engine::plan(const MoveRequest& r, int size, Plan& out) {
    out.strategy = !r.strategy.empty() ? r.strategy : names_.empty() ? "manual" : "learned";
    if (!find_strategy(out.strategy))
        return fmt::format("unknown strategy '{}' (expected one of {})", out.strategy,
                           strategy_list());
    if (out.strategy == "scratch")
        return "strategy 'scratch' is not served yet (rookie eval, play and uci play it)";
    if (size != 8 && out.strategy == "expectimax")
        return "strategy 'expectimax' is served on 8x8 only (its n x n values take minutes)";
    if (out.strategy != "learned") return std::nullopt;
    out.policy = find(r.policy);
    if (!out.policy)
        return r.policy.empty() ? fmt::format("no stored KRK policy in '{}'", db_.string())
                                : fmt::format("unknown policy '{}'", r.policy);
    if (size != 8) {
        const auto mode = sized_shield(r.shield);
        if (!mode) return mode.error();
        // The budget's memory on n x n would mean tabulating the board's tables (minutes and
        // gigabytes on 16 x 16) for a per-game state that clients share: not served there.
        if (*mode == ShieldMode::Budget)
            return fmt::format("shield 'budget' is served on 8x8 only; on {}x{}: progress or none",
                               size, size);
        out.shield = *mode;
        return std::nullopt;
    }
    const auto mode = r.shield ? parse_shield(*r.shield) : ShieldMode::Progress;
    if (!mode) return fmt::format("unknown shield '{}' (progress, budget or none)", *r.shield);
    out.shield = *mode;
    return std::nullopt;
}

const krk::Shield& Engine::shield_of(Policy& policy) {
    if (!policy.shield)
        policy.shield = std::make_unique<krk::Shield>(
            ctx_.tables(), ctx_.certificate(), krk::learned_choices(policy.q, ctx_.tables()));
    return *policy.shield;
}

krk::ShieldedGame& Engine::game_of(Policy& policy, ShieldMode mode) {
    const bool budget = mode == ShieldMode::Budget;
    auto& game = budget ? policy.budget : policy.progress;
    if (!game)
        game = std::make_unique<krk::ShieldedGame>(
            shield_of(policy), budget ? krk::ShieldMemory::Budget : krk::ShieldMemory::None);
    return *game;
}

// The reply's body for the rook side's move m in p, on either board: its notation and the
// position after it (`said`), the strategy, and the why (with the learned policy's own choice).
template <class P, class M>
Json Engine::rook_reply(const Plan& how, const P& p, M m, const Said& said) {
    const auto a = krk::analyse(p);
    const int learned =
        how.policy ? krk::learned_choice(how.policy->q, p, a, krk::rstate(p, a)) : -1;
    Json body{{"uci", said.uci}, {"san", said.san}, {"strategy", how.strategy}};
    if (how.policy) body.update({{"policy", how.policy->name}, {"shield", to_string(how.shield)}});
    body.update(rook_why(how.strategy, p, a, m, learned));
    body["fen_after"] = said.fen_after;
    body["dtm_after"] = said.dtm_after ? Json(*said.dtm_after) : Json(nullptr);
    return body;
}

MoveReply Engine::move(const MoveRequest& r) {
    const auto parsed = parse_fen_oriented(r.fen);
    if (!parsed) return refused("bad FEN: " + parsed.error());
    const Position& p = parsed->position;
    if (count_moves(p) == 0) return refused(no_move(is_checkmate(p)));
    const std::lock_guard lock(mutex_);
    if (!p.has_rook() || p.side_to_move != Color::White)
        return defender_reply(ctx_.tablebase(), r, rng_);
    Plan how;
    if (auto why = plan(r, 8, how)) return refused(std::move(*why));
    MovePolicy policy;
    if (how.strategy == "learned" && how.shield == ShieldMode::None) {
        policy = krk::learned_policy(how.policy->q, ctx_.tables());
    } else if (how.strategy == "learned") {
        krk::ShieldedGame* game = &game_of(*how.policy, how.shield);
        policy = [game](const Position& q, MoveDistribution& out) { game->moves(q, out); };
    } else {
        policy = *make_strategy(how.strategy, ctx_);
    }
    MoveDistribution dist;
    policy(p, dist);
    const Move m = draw(dist, rng_);
    const Position after = make_move(p, m);
    return {rook_reply(how, p, m,
                       {to_uci(parsed->to_original(m)), to_san(*parsed, m),
                        to_fen(after, parsed->flipped), ctx_.tablebase().probe(after).dtm}),
            std::nullopt};
}

MoveReply Engine::move(const MoveRequest& r, const sized::SizedTablebase& tb) {
    const auto parsed = sized::parse_fen(r.fen, tb.size());
    if (!parsed) return refused("bad FEN: " + parsed.error());
    const sized::Position& p = *parsed;
    if (sized::count_moves(p) == 0) return refused(no_move(sized::is_checkmate(p)));
    const std::lock_guard lock(mutex_);
    if (!p.has_rook() || p.side_to_move != Color::White) return defender_reply(tb, r, rng_);
    Plan how;
    if (auto why = plan(r, tb.size(), how)) return refused(std::move(*why));
    Sized& board = board_of(tb);
    SizedMovePolicy policy;
    if (how.strategy == "learned" && how.shield == ShieldMode::None)
        policy = krk::sized_learned_policy(how.policy->q);
    else if (how.strategy == "learned")
        policy = board.ctx.progress_shield().policy(how.policy->q);
    else
        policy = *make_strategy(how.strategy, board.ctx);
    SizedMoveDistribution dist;
    policy(p, dist);
    const sized::Move m = draw(dist, rng_);
    const sized::Position after = sized::make_move(p, m);
    return {rook_reply(
                how, p, m,
                {sized::to_uci(m), sized::to_san(p, m), sized::to_fen(after), tb.probe(after).dtm}),
            std::nullopt};
}

Json Engine::choices(const Position& p) {
    const std::lock_guard lock(mutex_);
    const krk::Analysis a = krk::analyse(p);
    const krk::RState s = krk::rstate(p, a);
    Json out = Json::array();
    for (const auto& name : names_) {
        Policy& policy = *policies_.at(name);
        const int choice = krk::learned_choice(policy.q, p, a, s);
        const std::uint32_t w = ctx_.graph().id(p);
        MoveDistribution allowed;
        const krk::ShieldChoice c =
            shield_of(policy).moves(w, ctx_.certificate().bound(w), allowed);
        out.push_back({{"policy", name},
                       {"choice", raction_name(choice)},
                       {"shield",
                        {{"mode", "progress"},
                         {"allows", !c.overridden},
                         {"plays", raction_name(c.action)}}}});
    }
    return out;
}

Json Engine::choices(const sized::Position& p, const sized::SizedTablebase& tb) {
    const std::lock_guard lock(mutex_);
    const krk::SizedAnalysis a = krk::analyse(p);
    const krk::RState s = krk::rstate(p, a);
    Json out = Json::array();
    for (const auto& name : names_) {
        const Policy& policy = *policies_.at(name);
        const int choice = krk::learned_choice(policy.q, p, a, s);
        SizedMoveDistribution allowed;
        board_of(tb).ctx.progress_shield().policy(policy.q)(p, allowed);
        const int plays = raction_of(p, a, s, allowed.begin()->move, choice);
        out.push_back({{"policy", name},
                       {"choice", raction_name(choice)},
                       {"shield",
                        {{"mode", "progress"},
                         {"allows", plays == choice},
                         {"plays", plays >= 0 ? Json(raction_name(plays)) : Json(nullptr)}}}});
    }
    return out;
}

}  // namespace rookie::serve
