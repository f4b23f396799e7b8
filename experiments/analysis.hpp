#pragma once
// Experiment analysis shared by `train`, `eval`, `demo` and `report`: learning curves between
// the learner and the database, the generator's state as text, when a run settles near a
// target, curves aggregated over the runs of one experiment, and the split of a policy's
// distance from the optimum into representation and learning loss. Plain structs in and out;
// rendering is the caller's.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/statistics.hpp"
#include "learner/rq_learning.hpp"
#include "learner/train.hpp"
#include "store/policy_table.hpp"

namespace rookie {

/// The stored name of the best r-space policy against the random king (`rookie rspace
/// optimize`), which the loss split measures against.
inline constexpr std::string_view BestRandomPolicy = "best-random";

// ---- curves and the generator, between the learner and the database ----

[[nodiscard]] store::CurveRow to_row(const learn::CurvePoint& c);
[[nodiscard]] std::vector<store::CurveRow> to_rows(const std::vector<learn::CurvePoint>& curve);
[[nodiscard]] learn::CurvePoint to_point(const store::CurveRow& c);

/// The generator's whole state as text (the standard library's stream format), and back;
/// false when the text is not such a state.
[[nodiscard]] std::string rng_state(const learn::Rng& rng);
[[nodiscard]] bool restore_rng(const std::string& text, learn::Rng& rng);

// ---- settling ----

/// The first curve episode from which the greedy policy's mean stays at or below
/// target * (1 + tolerance) for good; nullopt when the last greedy point is above it (or
/// there is none).
[[nodiscard]] std::optional<long> settles_within(const std::vector<store::CurveRow>& curve,
                                                 double target, double tolerance);

/// The games a run needed to reach `mark`: its first curve point whose greedy policy needs at
/// most `mark` white moves and draws from at most paper::MarkMaxDraw of the starts; nullopt
/// when none does.
[[nodiscard]] std::optional<long> games_to_mark(const std::vector<store::CurveRow>& curve,
                                                double mark);

/// The same over a run's curve points as they come (used while a run trains).
class SettleTracker {
  public:
    SettleTracker(double target, double tolerance) : target_(target), tolerance_(tolerance) {}
    void add(long episode, double greedy_mean);
    [[nodiscard]] std::optional<long> first() const { return first_; }

  private:
    double target_, tolerance_;
    std::optional<long> first_;
};

/// Over the runs of an experiment: the median settling episode (base/statistics.hpp's
/// `reaching`: a run that never settled counts as slower than any other), the largest of the
/// runs that settled, and how many never did.
struct SettleSummary {
    std::optional<double> median;
    std::optional<long> max;
    std::size_t never = 0, runs = 0;
};
[[nodiscard]] SettleSummary summarize(const std::vector<std::optional<long>>& firsts);
/// "median 40, at most 260 (1 of 10 runs never)"; "not reached" when no run settled.
[[nodiscard]] std::string to_text(const SettleSummary& s);

// ---- experiments: groups of runs ----

/// The experiment a policy belongs to when none is given: its name without the run's
/// trailing number ("demo-visits-s2" -> "demo-visits", "grid-5x5-s1-17" -> "grid-5x5-s1").
[[nodiscard]] std::string default_experiment(std::string_view policy_name);

struct Experiment {
    std::string name;
    std::vector<store::StoredPolicy> runs;  // by seed
};

/// The policies grouped by their `experiment` column, experiments by name.
[[nodiscard]] std::vector<Experiment> group_by_experiment(
    std::vector<store::StoredPolicy> policies);

/// A curve value over the runs of an experiment, at every episode all runs have it.
struct CurveAcross {
    std::vector<double> x, mean, lo, hi;
};
enum class CurveValue { Exploring, Greedy };  // the episodes' own steps, or the greedy policy's
[[nodiscard]] CurveAcross across(const Experiment& e, CurveValue value);

/// The mean of each run's last greedy point, over the runs of an experiment.
[[nodiscard]] std::optional<double> final_greedy_mean(const Experiment& e);

// ---- loss split ----

/// Where a policy's distance from the optimum comes from: the representation loss (the best
/// policy the r-space allows against the optimum) and the learning loss (the policy against
/// that best).
struct LossSplit {
    double optimum = 0, rspace_best = 0, policy = 0;
    [[nodiscard]] double representation() const { return rspace_best - optimum; }
    [[nodiscard]] double learning() const { return policy - rspace_best; }
};

// mean_of, median, summarize_seeds and reaching: base/statistics.hpp.

/// "5000 (9 of 10 runs)", "not reached (3 of 10 runs)": games to a mark as every report and
/// summary prints it.
[[nodiscard]] std::string to_text(const Reaching& r);

}  // namespace rookie
