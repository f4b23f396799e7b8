#pragma once
// The evaluation service: a KRK strategy exactly over all starts (on 8x8 or an n x n board) or
// by the paper's protocol of played games, or a grid or taxi policy's greedy steps where it
// learned or elsewhere. `rookie eval` and any other caller go through it: they parse, call
// evaluate(), and render the result (experiments/evaluation_json.hpp, evaluation_text.hpp).
//
//   EvaluationOptions o;  o.strategy = "learned";
//   const Evaluation e = evaluate(o, "rookie.db", /*quiet=*/true);
//   if (const auto* r = std::get_if<Refusal>(&e)) ...;          // bad input: nothing computed
//   if (const auto* r = std::get_if<KrkExactResult>(&e)) ...;   // r->e.mean_white_moves
//
// A request is refused (a Refusal of kind Usage or Data) before anything is shown; what fails
// beyond that (a database that cannot be read, say) is thrown, as by the layers below.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "domains/krk/optimize.hpp"
#include "experiments/analysis.hpp"
#include "experiments/refusal.hpp"
#include "experiments/registry.hpp"
#include "experiments/strategies.hpp"
#include "store/policy_table.hpp"
#include "tablebase/play.hpp"

namespace rookie {

/// What a caller asks of the evaluator (`rookie eval`'s options but the output's).
struct EvaluationOptions {
    std::string domain = "krk";  // a name of the registry
    // grid, taxi: where to play (default: where the policy learned); --size, --variant
    EnvironmentOptions environment;
    std::vector<std::string> given;  // the environment options given, as flags
    int paths = 0;                   // grid, taxi: example episodes to show
    std::string strategy = "tablebase";
    std::string policy;  // for strategy learned: a policy name, empty = the newest KRK policy
    std::optional<std::string> shield;  // for strategy learned: progress (default), budget, none
    std::string pgn;                    // the paper's protocol: write the games to this PGN file
    std::string defender = "random";    // random, optimal or policy:NAME (a stored defender)
    int positions = 0;                  // > 0: the paper's protocol; 0: exact over all starts
    int repeat = 3;
    std::uint64_t seed = 1;
};

/// For a learned policy against the random king: where its distance from the optimum comes
/// from, when the best r-space policy is stored (rookie rspace optimize).
struct LossReport {
    std::string policy;
    double optimum = 0;
    std::optional<LossSplit> split;
    std::vector<krk::RStateDifference> differences;  // learned vs best, costliest first
    std::vector<std::string> examples;               // each difference's example start, a FEN
};

/// The shield the learned strategy played under, with what it did.
struct ShieldReport {
    ShieldMode mode = ShieldMode::Progress;
    int bound_max = 0;  // the proof's cap on any game's length
    // Moves where it set the learned choice aside, per start (measured by the shield's own
    // exact pass: on 8x8, and under the budget shield on n x n).
    std::optional<double> overrides_per_game;
};

/// A stored defender played against (`--defender policy:NAME`), beside the optimal defender,
/// which holds every start any defender holds.
struct FixedDefenderReport {
    std::string name;
    std::string opponent;           // the white it learned against, as stored
    std::size_t optimal_holds = 0;  // starts the optimal defender holds against this strategy
};

/// A KRK strategy exactly over all starts of the 8x8 board or of an n x n one.
struct KrkExactResult {
    std::string strategy;
    Defender defender = Defender::Random;
    ExactEvaluation e;
    double seconds = 0;
    std::optional<ShieldReport> shield;
    std::optional<LossReport> losses;
    std::string policy;                        // a learned strategy's stored policy
    int size = 8;                              // the board's
    std::optional<FixedDefenderReport> fixed;  // with defender Policy: which one
};

/// A KRK strategy by the paper's protocol on the 8x8 board or an n x n one: `positions` random
/// starts, each played `repeat` times (the games themselves go to `--pgn`'s file).
struct KrkProtocolResult {
    std::string strategy;
    Defender defender = Defender::Random;
    int positions = 0, repeat = 0;
    std::uint64_t seed = 0;
    PlayedFigures games;
    int size = 8;  // the board's
};

/// A grid or taxi policy's greedy steps, where it learned or in another environment.
struct GreedyResult {
    const DomainSpec* spec = nullptr;
    store::PolicyRow policy;
    Environment learned_on, played_on;
    std::size_t rstates = 0, pairs = 0;
    Assessment a;
    double seconds = 0;
    std::vector<Path> paths;  // the example episodes asked for
};

using Evaluation = std::variant<Refusal, KrkExactResult, KrkProtocolResult, GreedyResult>;

/// The evaluation `o` asks for, with the tablebase and the policies of the database at `db`
/// (a tablebase it lacks is built in memory, saying so on stderr unless `quiet`). With
/// `o.pgn`, the protocol's games are written there too.
[[nodiscard]] Evaluation evaluate(const EvaluationOptions& o, const std::filesystem::path& db,
                                  bool quiet);

}  // namespace rookie
