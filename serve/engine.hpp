#pragma once
// The engine replies of `rookie serve` (GET /api/move) and the stored policies' choices that
// /api/explain shows: a thin layer over the strategies of experiments/strategies.hpp, on the
// 8x8 board and on n x n ones, with the stored KRK policies held in memory.
//
// The rook's side is played by any named strategy (learned: a stored policy under the shield
// asked for); the lone king only by the tablebase (its longest resistance) until a learned
// defender exists. Strategy contexts build their tables on first use (about a second on 8x8)
// and keep the shield's memory, so every call is serialised by one lock: the probes of
// /standard never take it.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "board/position.hpp"
#include "board/sized.hpp"
#include "experiments/strategies.hpp"
#include "rl/qtable.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie::serve {

/// What /api/move asks: a position, a strategy and (for `learned`) a policy and shield.
struct MoveRequest {
    std::string fen;
    int size = 8;
    std::string strategy;               // empty: learned when a policy is stored, else manual
    std::string policy;                 // empty: the newest stored policy
    std::optional<std::string> shield;  // progress (default), budget (8x8), none
};

/// A reply, or a one-line reason it is refused (the caller's mistake: a 400).
struct MoveReply {
    nlohmann::ordered_json body;
    std::optional<std::string> error;
};

class Engine {
  public:
    /// Loads every stored KRK policy of the current r-space from the database (read-only).
    Engine(std::filesystem::path db, const Tablebase& tb);
    ~Engine();
    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    /// The stored KRK policies this engine plays, newest first.
    [[nodiscard]] const std::vector<std::string>& policy_names() const { return names_; }

    /// The engine's move in `r.fen` on the given table (8x8 or n x n) with its "why".
    [[nodiscard]] MoveReply move(const MoveRequest& r);
    [[nodiscard]] MoveReply move(const MoveRequest& r, const sized::SizedTablebase& tb);

    /// Each stored policy's r-action in the position (rook side to move, legal moves) and the
    /// progress shield's verdict on it: [{"policy", "choice", "shield": {"allows", "plays"}}].
    [[nodiscard]] nlohmann::ordered_json choices(const Position& p);
    [[nodiscard]] nlohmann::ordered_json choices(const sized::Position& p,
                                                 const sized::SizedTablebase& tb);

  private:
    struct Policy;
    struct Sized;
    /// The strategy, policy and shield a request resolves to.
    struct Plan {
        std::string strategy;
        Policy* policy = nullptr;  // for `learned`
        ShieldMode shield = ShieldMode::Progress;
    };
    /// A rook-side move as the reply gives it: notation, and the position after with its DTM.
    struct Said {
        std::string uci, san, fen_after;
        std::optional<int> dtm_after;
    };
    template <class P, class M>
    static nlohmann::ordered_json rook_reply(const Plan& how, const P& p, M m, const Said& said);
    /// The request's plan on the board of `size`, or why it is refused.
    std::optional<std::string> plan(const MoveRequest& r, int size, Plan& out);
    Policy* find(const std::string& name);
    Sized& board_of(const sized::SizedTablebase& tb);
    const krk::Shield& shield_of(Policy& policy);
    krk::ShieldedGame& game_of(Policy& policy, ShieldMode mode);

    std::filesystem::path db_;
    std::mutex mutex_;  // every member below
    StrategyContext ctx_;
    std::vector<std::string> names_;
    std::map<std::string, std::unique_ptr<Policy>> policies_;
    std::map<int, std::unique_ptr<Sized>> sized_;
    std::mt19937_64 rng_{20261220};
};

}  // namespace rookie::serve
