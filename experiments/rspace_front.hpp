#pragma once
// `rookie rspace front`: the trade between the random king and the optimal defender made
// visible (issue 28). The front iteration (domains/krk/front.hpp) runs from every start, at
// each weight of the optimal defender's mean in turn (the next weight starting from the
// policy the last one kept), and every r-space policy it evaluates is a point: its exact mean
// against the random king and against the optimal defender. The front is the points no other
// beats on both, among those no defender holds. Stored learned policies are placed beside it
// by their own exact figures, and each is also played stochastically: a Boltzmann distribution
// over its Q-values, and a mixture with the robust optimum, each evaluated exactly against
// both defenders. Any board, 3 to 16.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "domains/krk/front.hpp"
#include "experiments/refusal.hpp"

namespace rookie {

/// What `rookie rspace front` asks.
struct RSpaceFrontOptions {
    std::filesystem::path database;
    int size = 8;
    /// The optimal defender's weight in the objective, run in this order from every start.
    std::vector<double> weights{1, 0.5, 0.2, 0.1, 0.05, 0.02, 0};
    std::vector<std::string> from;  // stored policies to start from, besides the hand-made one
    int random_starts = 0;          // and random r-space policies, seeds seed, seed + 1, ...
    std::uint64_t seed = 1;
    int max_iterations = 20;           // per start and weight
    int patience = 3;                  // single switches tried after the first fails
    std::vector<std::string> learned;  // stored policies placed beside the front
    // Their stochastic versions: Boltzmann distributions at these temperatures, mixtures with
    // the robust optimum at these shares (none by default: on 8x8 an exact evaluation of one
    // against the optimal defender can take many minutes, docs/learner.md).
    std::vector<double> temperatures, mixtures;
    unsigned threads = 0;  // 0: one per core
    bool quiet = false;    // no word on stderr of a tablebase built in memory
};

/// A policy the iteration evaluated: which start and weight, which iteration, its point.
struct FrontVisit {
    std::string start;
    double weight = 0;
    int iteration = 0;
    krk::FrontPoint point;
};

/// A stochastic version of a learned policy: the temperature or the mixture's share.
struct StochasticRow {
    double parameter = 0;
    krk::FrontPoint point;
};

/// A stored learned policy beside the front: its own figures and its stochastic versions.
struct LearnedFrontRow {
    std::string name;
    krk::FrontPoint point;  // the learned strategy, bare
    std::vector<StochasticRow> boltzmann, mixture;
};

struct RSpaceFrontStart {
    std::string start;
    std::vector<krk::FrontRun> runs;  // by weight, in the options' order
};

struct RSpaceFrontReport {
    int size = 8;
    std::vector<double> weights;
    std::vector<RSpaceFrontStart> starts;
    std::vector<FrontVisit> visited;  // every start's, in order
    std::vector<std::size_t> front;   // indices into visited, by ascending random mean
    krk::FrontPoint robust;           // the robust optimum, the mixtures' partner
    std::vector<LearnedFrontRow> learned;
    double handmade_random = 0;  // the hand-made strategy's mean against the random king
    double seconds = 0;
};

/// Called as each start and weight ends.
using FrontProgress = std::function<void(const std::string& start, const krk::FrontRun&)>;

/// Runs it. Refused (Usage) for a size, weight, temperature, share, iteration count or patience
/// out of range, before the database is opened; (Data) for a policy that is not stored.
[[nodiscard]] std::optional<Refusal> rspace_front(const RSpaceFrontOptions& o,
                                                  const FrontProgress& progress,
                                                  RSpaceFrontReport& out);

/// The table the command prints.
[[nodiscard]] std::string front_text(const RSpaceFrontReport& r);
/// The plot: the optimal defender's mean against the random king's, every visited policy, the
/// front, the learned policies and their stochastic versions (SVG).
[[nodiscard]] std::string front_svg(const RSpaceFrontReport& r);
/// {"size", "weights", "handmade_random", "robust", "starts": [{"start", "runs": [{"weight",
/// "iterations", "ending", "random_mean", "optimal_mean", "held"}]}], "front": [{"start",
/// "weight", "iteration", "random_mean", "optimal_mean", "held"}], "visited" (the same),
/// "learned": [{"name",
/// "random_mean", "optimal_mean", "held", "boltzmann": [{"temperature", ...}], "mixture":
/// [{"epsilon", ...}]}], "seconds"}. A held policy's optimal_mean is null.
[[nodiscard]] nlohmann::ordered_json front_json(const RSpaceFrontReport& r);

}  // namespace rookie
