#pragma once
// The r-space service: the KRK r-space surveyed over every white-to-move position of a board
// (how many r-states, which r-actions apply, where one is not well defined), the best
// r-space policy found by policy iteration from several starts, stored as a policy, and the
// diagnosis of where a policy over the r-space loses against the optimum, on the 8x8
// board (its bitboard tables) or any n x n one (3 <= n <= 16; the same algorithm over the n x n
// tables). `rookie rspace`,
// `rookie rspace optimize` and `rookie rspace diagnose` parse, call one of these and render the
// result; the JSON forms are here for every caller.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "domains/krk/aliasing_estimate.hpp"
#include "domains/krk/diagnose.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/refusal.hpp"  // Refusal
#include "ractions/ractions.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie {

using krk::raction_name;  // the k-th r-action's name (ractions/ractions.hpp)

// ---- the survey ----

/// The violations of one r-action: the r-states where it applies but some position has no move.
struct ViolationGroup {
    int raction = 0;
    long rstates = 0, positions = 0;
    std::string example;  // the FEN of a position of its first r-state
};

/// The survey, and its violations counted over positions and grouped by r-action.
struct RSpaceReport {
    krk::RSpaceSurvey survey;
    long violating_positions = 0;
    std::vector<ViolationGroup> by_raction;  // r-actions with violations, in the hand-made order
};

/// The board sizes the r-space service takes.
inline constexpr int MinRSpaceSize = 3, MaxRSpaceSize = 16;

/// Surveys every white-to-move position of the n x n board (a few seconds on 8x8, where the
/// 8x8 board's own positions are surveyed). Refused (Usage) for a size out of range.
[[nodiscard]] std::optional<Refusal> survey_rspace_report(int size, RSpaceReport& out);
/// The 8x8 board's.
[[nodiscard]] RSpaceReport survey_rspace_report();

/// {"size", "positions", "relations", "ractions", "rstates", "mean_applicable_ractions", "pairs",
/// "violation_pairs", "violating_positions", "violations": [{"rstate", "relations", "raction",
/// "positions", "of", "example"}]}.
[[nodiscard]] nlohmann::ordered_json rspace_json(const RSpaceReport& r);
/// The survey as `rookie rspace` prints it.
[[nodiscard]] std::string rspace_text(const RSpaceReport& r);

// ---- the optimisation ----

/// What `rookie rspace optimize` asks: the starts, the defender, where to store the best.
struct RSpaceOptimizeOptions {
    std::filesystem::path database;
    int size = 8;  // the n x n board (8: the 8x8 board's tables)
    std::string defender = "random";
    std::string name;  // default best-<defender>
    int max_iterations = 40;
    std::vector<std::string> from;  // stored policies to start from (the hand-made start always)
    int random_starts = 0;
    std::uint64_t seed = 1;  // the first random start's; the next ones count up
    bool quiet = false;      // no word on stderr of a tablebase built in memory
    bool force = false;      // replace a stored policy of that name
};

/// The starts of a policy iteration: the hand-made strategy (an empty policy), each stored KRK
/// policy of `from` (its r-space choices) and `random_starts` random r-space policies (seeds
/// seed, seed + 1, ...), labelled "hand-made", "policy NAME" and "random seed S". Throws
/// std::runtime_error with a one-line reason for a policy that is not stored.
template <class Tables>
[[nodiscard]] std::vector<std::pair<std::string, krk::RSpacePolicy>> rspace_starts(
    const std::filesystem::path& database, const std::vector<std::string>& from, int random_starts,
    std::uint64_t seed, const Tables& tables);

/// One start of the policy iteration and where it ended.
struct RSpaceStart {
    std::string start;  // "hand-made", "random seed S" or "policy NAME"
    krk::OptimizeResult result;
};

/// A finished policy iteration from every start: the best policy's exact figures, and where
/// it is stored.
struct RSpaceOptimization {
    std::string name;
    int size = 8;
    Defender defender = Defender::Random;
    std::vector<RSpaceStart> starts;
    krk::OptimizeResult result;  // the start that found the best
    ExactEvaluation best;        // the best policy, evaluated afresh
    double seconds = 0;
    std::string database;

    /// Whether a start ended at the best mean found.
    [[nodiscard]] bool reached_best(const RSpaceStart& s) const;
    /// How many starts did.
    [[nodiscard]] int starts_reaching_best() const;
};

/// Called as the policy iteration goes: each start as it begins, each iteration as it ends.
struct RSpaceProgress {
    std::function<void(const std::string& start)> on_start;
    std::function<void(const krk::OptimizeStep&)> on_step;
};

/// Runs the policy iteration from every start and stores the best policy as a Q-table: Q = 1
/// for the chosen r-action of each r-state, which the learned strategy plays greedily (falling
/// back to the hand-made choice as the optimiser did), its environment saying the board size.
/// Refused (Usage) for an unknown defender or a size out of range, before the database is
/// opened, and for a name already stored unless `force`; throws store::StoreError when the
/// database is refused (before the long part).
[[nodiscard]] std::optional<Refusal> optimize_rspace_policy(const RSpaceOptimizeOptions& o,
                                                            const RSpaceProgress& progress,
                                                            RSpaceOptimization& out);

/// "converged", "cycle" or "iteration limit".
[[nodiscard]] std::string_view ending_name(krk::OptimizeResult::Ending e);

/// {"name", "size", "defender", "ending", "iterations": [...], "starts": [...],
/// "starts_reaching_best", "best_mean_white_moves", "forced_draw_starts", "r_states", "seconds"}.
[[nodiscard]] nlohmann::ordered_json optimization_json(const RSpaceOptimization& r);
/// The result as `rookie rspace optimize` prints it.
[[nodiscard]] std::string optimization_text(const RSpaceOptimization& r);

// ---- the diagnosis ----

/// What `rookie rspace diagnose` asks: the board, the policy diagnosed, how many pictures.
struct RSpaceDiagnoseOptions {
    std::filesystem::path database;
    int size = 8;        // the n x n board (8: the 8x8 board's tables)
    std::string policy;  // a stored KRK policy, "manual" (the hand-made strategy), or empty:
                         // the best r-space policy found afresh from the hand-made start
    int pictures = 3;    // the most aliased r-states drawn, two starts each
    bool quiet = false;  // no word on stderr of a tablebase built in memory
    /// The estimate from played games: the default learner's own first `estimate_games`
    /// games from seed `estimate_seed` (0 games: no estimate).
    long estimate_games = 0;
    std::uint64_t estimate_seed = 1;
};

inline constexpr int MaxDiagnosisPictures = 20;

/// Two starts of one aliased r-state that need different r-actions, and their picture.
struct AliasedPair {
    std::size_t index = 0;  // the r-state's place in RSpaceDiagnosisReport::diagnosis.rstates
    std::string served_fen, unserved_fen;
    // Q* of the r-state's single best r-action and of the one the unserved start needs, at
    // each start, and the optimal values there.
    double served_single = 0, served_needed = 0, served_optimum = 0;
    double unserved_single = 0, unserved_needed = 0, unserved_optimum = 0;
    std::string svg;  // both boards, the two r-actions' moves drawn as arrows
};

/// The aliasing estimated from played games (domains/krk/aliasing_estimate.hpp) beside the
/// exact one.
struct AliasingComparison {
    long games = 0;
    std::uint64_t seed = 0;
    krk::AliasingEstimate estimate;
    /// Spearman's correlation of the estimated and the exact aliasing over every r-state (0
    /// estimated where the games never played), and how many of the exact 10 most aliased are
    /// among the estimate's 10.
    double rank_correlation = 0;
    int top10_overlap = 0;
    double learning_seconds = 0;  // the games and the estimate, CPU

    /// The estimate of an r-state (nullptr where the games never played in it).
    [[nodiscard]] const krk::EstimatedAliasing* of(krk::RState s) const;
};

/// A finished diagnosis: what was diagnosed, its exact figures, every r-state's share.
struct RSpaceDiagnosisReport {
    int size = 8;
    std::string subject;    // "the hand-made strategy", "policy 'NAME'", ...
    double exact_mean = 0;  // the subject's exact mean against the random king
    std::size_t forced_draw_starts = 0;
    double optimum = 0;              // the optimum's (expectimax)
    krk::RSpaceDiagnosis diagnosis;  // its q is empty: the tables are gone
    /// Per r-state, in diagnosis order: an unserved start's FEN and a served one's ("" when
    /// the r-state has none).
    std::vector<std::pair<std::string, std::string>> examples;
    std::vector<AliasedPair> pairs;  // the most aliased r-states, most aliased first
    std::optional<AliasingComparison> estimate;
    double seconds = 0;

    /// The exact gap, mean minus optimum, and how far the diagnosis's costs are from it.
    [[nodiscard]] double gap() const { return exact_mean - optimum; }
    [[nodiscard]] double residual() const { return diagnosis.cost - gap(); }
};

/// Diagnoses the policy `choose` over the tables (one board's) against the optimal values,
/// with pictures of the `pictures` most aliased r-states; the subject's exact figures are the
/// caller's to fill. For the report and for diagnose_rspace_policy.
template <class Tables>
[[nodiscard]] RSpaceDiagnosisReport diagnose_on(const Tables& tables,
                                                const std::function<int(std::uint32_t)>& choose,
                                                const std::vector<double>& optimum, int pictures);

/// Runs the diagnosis the options ask for. Refused (Usage) for a size, picture count or
/// estimate's games out of range, (Data) for a policy that is not stored or not over the r-space;
/// throws store::StoreError when the database is refused.
[[nodiscard]] std::optional<Refusal> diagnose_rspace_policy(const RSpaceDiagnoseOptions& o,
                                                            RSpaceDiagnosisReport& out);

/// {"size", "subject", "exact_mean", "forced_draw_starts", "optimum", "gap", "cost",
/// "residual", "vocabulary", "coverage", "instantiation", "aliasing", "choice",
/// "rstates_aliased", "unserved_starts", "rstates": [{"rstate", "relations", "positions",
/// "visit_share", "raction", "best_single", "cost", "vocabulary", "coverage", "instantiation",
/// "aliasing", "choice", "unserved", "unserved_share", "needed_by",
/// "unserved_example", "served_example", "estimated_aliasing", "estimated_split"}], "pairs":
/// [...], "estimate": {"games", "seed", "moves", "aliasing", "rank_correlation",
/// "top10_overlap", "seconds"} or null, "seconds"}.
[[nodiscard]] nlohmann::ordered_json diagnosis_json(const RSpaceDiagnosisReport& r);

}  // namespace rookie
