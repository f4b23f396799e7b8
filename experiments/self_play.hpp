#pragma once
// Self-play (`rookie selfplay`, `rookie train --self-play`; issue 28): white's rQ-learner over
// the hand-made r-space and a defender that learns (domains/krk/defender.hpp) in the same
// games, on the seeds asked for. At each checkpoint both are evaluated exactly, the tablebase
// and the evaluator judging only afterwards:
//   white, bare:  against the random king (mean, draw probability), against the optimal
//                 defender (the starts it holds) and against the learned defender (the same);
//   black:        the starts it holds against white's policy at that point, beside what the
//                 optimal defender holds against the same policy (its upper bound).
//
// Schedules (which side learns when):
//   simultaneous  both learn in every game;
//   defender      white first learns `white_games` games against the random king, then is
//                 frozen (its greedy policy plays) while the defender learns: a defender
//                 learned against a bare policy;
//   alternating   blocks of `block` games: white learns against the frozen greedy defender,
//                 then the defender learns against frozen greedy white;
//   repair        white and the defender learn together for `white_games` games; then, in
//                 rounds of `block` games, white is frozen and the planning defender
//                 (domains/krk/planning_defender.hpp) plays it, planning on what it saw before
//                 each round; for every cycle a game shows (a start seen twice) or rook lost,
//                 one r-state whose learned choice (not the hand-made strategy's) took part, the
//                 one played most often in it, goes back to the hand-made order (a disclosed
//                 prior: the hand-made strategy mates against every defender). Checkpoints
//                 count every game.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/statistics.hpp"
#include "domains/krk/defender.hpp"
#include "experiments/refusal.hpp"
#include "learner/rq_learning.hpp"

namespace rookie {

enum class SelfPlaySchedule { Simultaneous, Defender, Alternating, Repair };
[[nodiscard]] std::string_view to_string(SelfPlaySchedule s);
[[nodiscard]] std::optional<SelfPlaySchedule> parse_schedule_name(std::string_view name);

struct SelfPlayOptions {
    std::filesystem::path database;
    int size = 8;
    std::vector<std::uint64_t> seeds;  // the command's default: the evaluation seeds 101-110
    std::vector<long> games;           // checkpoints, ascending (games of this schedule's phase)
    SelfPlaySchedule schedule = SelfPlaySchedule::Simultaneous;
    long white_games = 5000;  // `defender`: white's games against the random king first
    long block = 1000;        // `alternating`: games per side per block
    learn::Method method = learn::Method::Model;  // white's learner, with its default settings
    std::optional<learn::LearnerSettings> white;  // or these (train --self-play's)
    // > 0: white's rewards are move costs, -1 a move and -draw_cost more for a draw, instead
    // of the paper's +1 for mate and -1 for a draw.
    double draw_cost = 0;
    std::optional<double> gamma;  // white's discount, where not its settings' (`white`)
    krk::DefenderSettings black;
    unsigned threads = 0;  // runs side by side (0: one per core)
    bool quiet = false;
    std::string name;    // non-empty: the first seed's pair stored as NAME and NAME-black
    bool force = false;  // replace stored policies of those names
};

/// One checkpoint of one run: exact figures over every start.
struct SelfPlayPoint {
    long games = 0;
    double white_random = 0;         // white's mean against the random king (+inf: loops)
    double white_random_draw = 0;    // its draw probability, mean over the starts
    long white_random_forced = 0;    // starts the random king holds
    long optimal_holds = 0;          // starts the optimal defender holds against white
    double white_optimal = 0;        // white's mean against it, over the other starts
    long black_holds = 0;            // starts the learned defender holds against white
    double white_against_black = 0;  // white's mean against it, over the other starts

    double cpu_seconds = 0;  // learning, both sides, up to here
    long reverted = 0;       // `repair`: r-states sent back to the hand-made order
    long planner_holds = 0;  // `repair`: starts the planning defender holds
};

struct SelfPlayRun {
    std::uint64_t seed = 0;
    long white_games = 0;  // the games white learned from, in all
    std::vector<SelfPlayPoint> points;
};

struct SelfPlayReport {
    SelfPlayOptions options;
    std::vector<SelfPlayRun> runs;
    // Per checkpoint, over the seeds: white's mean against the random king, the optimal
    // defender's holds, the learned defender's share of them.
    std::vector<SeedSummary> white_random, optimal_holds, black_share;
    double handmade = 0;          // the hand-made strategy's exact mean against the random king
    double games_per_second = 0;  // the first run's, learning both sides
    double seconds = 0;
    learn::QTable first_white;  // the first seed's, at the last checkpoint
    std::vector<std::pair<std::uint32_t, double>> first_black;
};

/// White's default settings for a method (train's: model_settings() for model).
[[nodiscard]] learn::LearnerSettings white_settings(learn::Method method);

/// Runs the experiment. Refused (Usage) for a board outside 3..16, no seeds, checkpoints not
/// positive and ascending, or settings out of range; refused (Data) for a name already stored
/// without `force`, before anything is learned.
[[nodiscard]] std::optional<Refusal> self_play(const SelfPlayOptions& o, SelfPlayReport& out);

struct TrainingOptions;
/// `train --self-play`'s request from train's options: one run (--seed) of `simultaneous`
/// self-play for --episodes games, white with train's settings, stored as --name (default
/// krk-selfplay[-NxN]-s<seed>) and NAME-black. Refused (Usage) for another domain, --defender,
/// --baseline, --runs above 1 or --resume.
[[nodiscard]] std::optional<Refusal> train_self_play_request(const TrainingOptions& o,
                                                             const std::filesystem::path& db,
                                                             SelfPlayOptions& out);

/// The experiment as text: per checkpoint, white against the random king and the starts the
/// optimal and the learned defender hold (with `repair`, the r-states sent back).
[[nodiscard]] std::string self_play_text(const SelfPlayReport& r);
/// One run as `train --self-play` shows it, with the names it stored.
[[nodiscard]] std::string self_play_run_text(const SelfPlayReport& r);

/// A stored defender with its greedy choice over a board's graph: the named one, refused in one
/// line (std::runtime_error) when there is none, it learned on another board or over another
/// view, or its values are damaged; store::StoreError when the file is refused.
struct StoredDefender {
    std::string name;
    int size = 8;
    krk::DefenderView view = krk::DefenderView::Relations;
    std::vector<std::pair<std::uint32_t, double>> values;
    long long holds = 0, optimal_holds = 0;  // as stored: against the white it learned with
    std::string opponent;
};
[[nodiscard]] StoredDefender load_defender(const std::filesystem::path& db,
                                           const std::string& name);
/// Its greedy choices over graph (8x8 or n x n; the graph's board must be the defender's).
template <class Graph>
[[nodiscard]] DefenderChoice defender_choice(const Graph& graph, const StoredDefender& d);
/// The moves a fixed defender plays in black-to-move position p of graph's board (its king steps
/// in legal-move order, as the graph lists them, and the capture), to draw one uniformly.
template <class Graph, class P>
[[nodiscard]] std::vector<typename BoardTypes<P>::Move> defender_moves(const Graph& graph,
                                                                       const DefenderChoice& d,
                                                                       const P& p);
/// The values as the store keeps them ([[key, value], ...]) and back (nullopt: damaged).
[[nodiscard]] std::string defender_values_text(
    const std::vector<std::pair<std::uint32_t, double>>& values);
[[nodiscard]] std::optional<std::vector<std::pair<std::uint32_t, double>>> parse_defender_values(
    const std::string& text);

/// {"size", "schedule", "method", "white_games", "block", "defender": {"view", "alpha",
/// "epsilon"}, "seeds", "checkpoints": [per checkpoint {"games", "white_random",
/// "optimal_holds_summary", "black_share" (each {"mean", "lo", "hi", "n"} over the seeds), and
/// per seed, in the seeds' order: "white_random_means", "white_random_draw",
/// "white_random_forced", "optimal_holds", "white_optimal", "black_holds",
/// "white_against_black", "planner_holds", "reverted", "cpu_seconds"}], "handmade",
/// "games_per_second", "seconds"}; an infinite figure is null.
[[nodiscard]] nlohmann::ordered_json self_play_json(const SelfPlayReport& r);

}  // namespace rookie
