#pragma once
// Exact evaluation of a white move policy over all 175,168 KRK starts.
//
// The game from a start is a Markov chain (random defender) or a stochastic game (optimal
// defender) on PositionGraph. For each start the evaluator computes, exactly up to the value
// iteration tolerance (1e-10 on every value):
//   - the expected number of white moves until the game ends (mate, or a draw: stalemate or
//     the rook taken);
//   - the probability that it ends in a draw.
// Defenders:
//   random   black picks uniformly among its legal moves, the capture of the rook included
//            (the paper's opponent);
//   optimal  black draws when it can (takes the rook, or is stalemated), and otherwise picks
//            the reply that maximises white's expected number of moves under this very policy.
//   policy   a fixed defender (DefenderChoice: a learned one, say): in each black position it
//            plays uniformly among the moves it chooses. White and black both fixed, the game
//            is a Markov chain again; as against the optimal defender, a start it "holds" is
//            one whose game does not surely end in mate (a draw or a loop with positive
//            probability), so the optimal defender holds every start any fixed one holds.
// Starts from which the game may never end (random defender: a cycle the chain can stay in;
// optimal and fixed defenders: mate is not sure, by a draw or by looping) are found exactly, by a
// graph fixpoint before any arithmetic, and reported as forced-draw starts: their expected
// length is infinite and they are left out of the means.

#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "tablebase/graph.hpp"
#include "tablebase/policy.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie {

/// Random and Optimal are the defenders of training and evaluation; Policy marks an
/// evaluation against a fixed defender (DefenderChoice), which is no training defender.
enum class Defender { Random, Optimal, Policy };

/// A fixed defender over a graph's black positions: for each (by id), the moves it plays,
/// uniformly: bit j for the j-th king step of black_targets(b), Capture for taking the rook.
/// Every black position that is neither mated nor stalemated needs at least one.
struct DefenderChoice {
    static constexpr std::uint16_t Capture = 1u << 15;
    std::vector<std::uint16_t> chosen;  // by black position id
};

[[nodiscard]] std::string_view to_string(Defender d);

struct ExactEvaluation {
    Defender defender = Defender::Random;
    std::vector<double> expected_moves;    // per start (graph id); +inf for forced-draw starts
    std::vector<double> draw_probability;  // per start
    std::size_t starts = 0;
    std::size_t mates = 0;               // starts that end in mate with probability 1
    std::size_t forced_draw_starts = 0;  // starts whose game may never end in mate
    double mean_white_moves = 0;         // over the starts that are not forced draws
    double sd_white_moves = 0;           // spread of the per-start expectations
    double max_white_moves = 0;
    double draw_probability_mean = 0;  // over all starts
    int sweeps = 0;
    bool converged = false;
};

inline constexpr double Infinite = std::numeric_limits<double>::infinity();

/// Whether a policy commutes with the 8 board symmetries: `Symmetric` when its moves in the
/// image of a position are the images of its moves there, with the same weights (the hand-made
/// strategy's, whose relations and r-actions are invariant; the tablebase's; the random one's).
/// The evaluator then asks it at one start of each class and maps the answer to the others;
/// a policy that is not symmetric would be evaluated wrongly, so `None` is the default.
enum class PolicySymmetry { None, Symmetric };

/// Evaluates `policy` exactly against `defender`. Throws std::invalid_argument if the policy
/// returns an empty distribution or an illegal move.
[[nodiscard]] ExactEvaluation evaluate_exact(const PositionGraph& graph, const MovePolicy& policy,
                                             Defender defender,
                                             PolicySymmetry symmetry = PolicySymmetry::None);

/// The same on the n x n board. The policy is tabulated on `threads` threads (0: one per
/// core), so it must be safe to call from several threads at once (the built-in n x n
/// policies are).
[[nodiscard]] ExactEvaluation evaluate_exact(const sized::SizedGraph& graph,
                                             const SizedMovePolicy& policy, Defender defender,
                                             PolicySymmetry symmetry = PolicySymmetry::None,
                                             unsigned threads = 0);
/// The same against a fixed defender (its `chosen` must cover graph.black_count() positions,
/// else std::invalid_argument); the result's defender is Defender::Policy.
[[nodiscard]] ExactEvaluation evaluate_exact(const PositionGraph& graph, const MovePolicy& policy,
                                             const DefenderChoice& defender,
                                             PolicySymmetry symmetry = PolicySymmetry::None);
[[nodiscard]] ExactEvaluation evaluate_exact(const sized::SizedGraph& graph,
                                             const SizedMovePolicy& policy,
                                             const DefenderChoice& defender,
                                             PolicySymmetry symmetry = PolicySymmetry::None,
                                             unsigned threads = 0);
[[nodiscard]] SizedMovePolicy sized_random_policy();
[[nodiscard]] SizedMovePolicy sized_tablebase_policy(const sized::SizedTablebase& tb);
/// Expectimax's values on the n x n board (the optimal expected white moves against the random
/// king from each start, by graph id), by the value iteration of Expectimax over every white
/// move (held for the iteration: some 30 per start, 1.7 GB on 16 x 16).
[[nodiscard]] std::vector<double> sized_expectimax_values(const sized::SizedGraph& graph,
                                                          int* sweeps = nullptr);
/// Expectimax's policy on the n x n board from those values: uniform over the moves whose
/// expected white moves to the end are the least (never a move that allows a draw). `graph`
/// and `values` must outlive it.
[[nodiscard]] SizedMovePolicy sized_expectimax_policy(const sized::SizedGraph& graph,
                                                      const std::vector<double>& values);

// ---- Built-in policies ----------------------------------------------------------------------

/// Uniformly random over the legal moves.
[[nodiscard]] MovePolicy random_policy();

/// Uniform over the DTM-optimal moves.
[[nodiscard]] MovePolicy tablebase_policy(const Tablebase& tb);

/// The policy that minimises the expected number of white moves against the random defender
/// (value iteration over the MDP; never allows a draw), uniform over tied moves.
class Expectimax {
  public:
    explicit Expectimax(const PositionGraph& graph);
    /// Optimal expected white moves from each start.
    [[nodiscard]] const std::vector<double>& values() const { return value_; }
    [[nodiscard]] MovePolicy policy() const;
    [[nodiscard]] int sweeps() const { return sweeps_; }

  private:
    const PositionGraph* graph_;
    std::vector<double> value_;        // per start
    std::vector<double> black_value_;  // per black position
    int sweeps_ = 0;
};

}  // namespace rookie
