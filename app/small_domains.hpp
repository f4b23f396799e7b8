#pragma once
// The grid world and the taxi as run-time choices of `train` and `eval`: learning over the
// relational view (rQ-learning) or the flat one (Q-learning, the baseline), the greedy
// policy's evaluation, and example episodes for the paper's path figures.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learner/qtable.hpp"
#include "learner/rq_learning.hpp"
#include "learner/train.hpp"

namespace rookie {

struct SmallEvaluation {
    double mean_steps = 0;     // expected steps of the greedy policy from the start distribution
    double optimal_steps = 0;  // the same for an optimal policy of the flat MDP
    double success_rate = 0;   // probability of reaching the goal within the episode limit
    double worst_steps = 0;    // the largest expected steps of a start (exact method only)
    std::string method;        // "exact" (the Markov chain over every start) or "sampled"
    long starts = 0;           // starts in the distribution (exact) or episodes played (sampled)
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

class SmallDomain {
  public:
    virtual ~SmallDomain() = default;

    /// `domain` "grid" with `environment` "WxH", or "taxi" with a variant name; `flat`: the
    /// primitive view. Throws std::invalid_argument with a one-line reason.
    static std::unique_ptr<SmallDomain> make(const std::string& domain,
                                             const std::string& environment, bool flat);

    [[nodiscard]] virtual std::string domain() const = 0;
    [[nodiscard]] virtual std::string environment() const = 0;
    [[nodiscard]] virtual bool flat() const = 0;
    /// The r-space's names (or "flat: ..."), and its version hash. The relational hash does not
    /// depend on the environment (a policy transfers); the flat one does (its states do not).
    [[nodiscard]] virtual std::string rspace() const = 0;
    [[nodiscard]] virtual std::string rspace_hash() const = 0;
    [[nodiscard]] virtual int max_steps() const = 0;
    [[nodiscard]] virtual long state_count() const = 0;  // primitive states

    virtual learn::TrainResult train(learn::QTable& q, const learn::LearnerSettings& set,
                                     learn::Rng& rng, long first, long last,
                                     const learn::TrainHooks& hooks) const = 0;
    /// The greedy policy of `q` (among the pairs it has tried; where it has tried none, the
    /// first applicable action), exactly over the start distribution where the state space is
    /// small enough, else over `episodes` played episodes.
    [[nodiscard]] virtual SmallEvaluation evaluate(const learn::QTable& q, std::uint64_t seed,
                                                   long episodes = 10'000) const = 0;
    [[nodiscard]] virtual std::vector<Path> paths(const learn::QTable& q, int n,
                                                  learn::Rng& rng) const = 0;
};

/// The flat view's r-space text and hash for a domain and environment.
[[nodiscard]] std::string flat_rspace(const std::string& domain, const std::string& environment);

}  // namespace rookie
