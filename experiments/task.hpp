#pragma once
// A task: one learning domain in one environment (KRK against a defender, a grid of a size,
// a taxi variant, relational or flat), ready to learn and to have its greedy policy judged.
// The one type-erased interface every command trains and evaluates through; the registry
// (experiments/registry.hpp) makes them.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/environment.hpp"
#include "learner/model_learning.hpp"
#include "learner/rq_learning.hpp"
#include "learner/train.hpp"
#include "rl/qtable.hpp"

namespace rookie {

/// The greedy policy of a Q-table, judged in a task's environment. For KRK: exactly over all
/// starts against the random king, in white moves; for the grid and the taxi: over the start
/// distribution, in steps, exactly where the state space allows it.
struct Assessment {
    double mean = 0;                // expected steps (white moves) from the start distribution
    double success = 0;             // probability of reaching the goal (mate) within the limit
    std::optional<double> optimal;  // the same mean for an optimal policy, where it is cheap
    double worst = 0;               // the largest expected steps of a start (exact only)
    std::string method;             // "exact" (a Markov chain over every start) or "sampled"
    long starts = 0;                // starts (exact) or episodes played (sampled)
};

/// One greedy episode, for drawing: cells as (row, column), the start first.
struct Path {
    std::vector<std::array<int, 2>> cells;
    std::array<int, 2> goal{};                    // grid: the goal; taxi: the destination
    std::optional<std::array<int, 2>> passenger;  // taxi: where the passenger waited
    int pickup_step = -1;                         // taxi: the step the passenger got in
    std::vector<std::string> actions;             // the primitive actions taken
    bool success = false;
};

class Task {
  public:
    explicit Task(Environment environment) : environment_(std::move(environment)) {}
    virtual ~Task() = default;

    [[nodiscard]] const Environment& environment() const { return environment_; }
    /// The r-space's names (or "flat: ..."), and its version hash (rl/fingerprint.hpp).
    /// The relational hash does not depend on the environment (a policy transfers); the flat
    /// one does (its states do not).
    [[nodiscard]] virtual std::string rspace() const = 0;
    [[nodiscard]] virtual std::string rspace_hash() const = 0;
    /// Whether assess() is cheap enough for every learning-curve point (else: checkpoints).
    [[nodiscard]] virtual bool cheap_assessment() const = 0;

    /// Learns from episode `first` (0, or where a resumed run left off) up to `last`; the
    /// model-based learner learns into `model` (learn::train).
    virtual learn::TrainResult train(learn::QTable& q, const learn::LearnerSettings& set,
                                     learn::Rng& rng, long first, long last,
                                     const learn::TrainHooks& hooks,
                                     std::optional<learn::RModel>* model = nullptr) const = 0;
    /// The greedy policy of `q` (among the pairs it has tried; where it has tried none, the
    /// domain's fallback: the first applicable r-action). Safe to call from several threads.
    [[nodiscard]] virtual Assessment assess(const learn::QTable& q) const = 0;
    /// `n` greedy episodes from random starts (none for KRK).
    [[nodiscard]] virtual std::vector<Path> paths(const learn::QTable& q, int n,
                                                  learn::Rng& rng) const = 0;

  private:
    Environment environment_;
};

}  // namespace rookie
